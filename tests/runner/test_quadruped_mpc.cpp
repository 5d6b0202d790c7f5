// The torque-controlled quadruped under `quadruped_mpc` (sim/scenarios/quadruped_trot.yaml:
// ODE, Dantzig, IMU noise and bias): it trots at the commanded speed, its estimator stays close
// to the ground truth, its update allocates nothing, and bad input stops it safely.
//
// Bounds:
//  - velocity: the goal, the mean true CoM velocity over the last second of a 2 s trot
//    within 10 % of the 0.5 m/s command (QuadrupedScore, from the simulator's ground truth);
//  - estimator (measured over 1000 trotting ticks: velocity error rms 0.020 m/s, tilt error max
//    0.004 rad, CoM height error max 1.2 mm): the bounds are what a loop tracking 0.5 m/s to 10 %
//    can afford, a velocity error rms of 0.05 m/s (10 % of the command), a tilt error of 0.02
//    rad (its gravity leak g * 0.02 = 0.2 m/s^2 into the velocity estimate is then corrected
//    within the filter's time constant) and a height error of 1 cm (a tenth of the swing apex).
#include "support/allocation_counter.hpp"
#include "support/error_of.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "runner/quadruped_test_support.hpp"
#include "sim/sim_test_support.hpp"
#include "walk/runner/controllers.hpp"
#include "walk/runner/quadruped_mpc_controller.hpp"
#include "walk/runner/quadruped_score.hpp"
#include "walk/sim/scenario.hpp"
#include "walk/sim/simulation.hpp"

namespace {

walk::sim::Scenario scenario(std::vector<std::string> overrides = {}) {
  const auto path =
      std::filesystem::path(WALK_SOURCE_DIR) / "sim" / "scenarios" / "quadruped_trot.yaml";
  return walk::sim::loadScenario(path.string(), walk::runner::controllerRegistry(),
                                 &walk::sim::test::shippedPosture, overrides);
}

walk::runner::QuadrupedMpcController& controllerOf(walk::sim::Simulation& sim) {
  return dynamic_cast<walk::runner::QuadrupedMpcController&>(sim.controller());
}

TEST(QuadrupedMpc, TwoSecondTrotReachesHalfAMetrePerSecondWithinTenPercent) {
  auto s = scenario({"duration=2.5"});
  walk::sim::Simulation sim(s.setup, std::move(s.controller));
  const auto& config = controllerOf(sim).config();
  ASSERT_EQ(config.commands.commands().size(), 2u);
  ASSERT_EQ(config.commands.commands()[1].time, 0.5);
  walk::runner::QuadrupedScore score(config.commands, s.setup.run.duration, 1.0);
  const double h = s.setup.world.time_step;
  sim.setStepObserver([&score, h](walk::sim::Simulation& x) {
    score.observe(x.world().time(), h, x.robot());
  });
  const auto r = sim.run();
  ASSERT_EQ(r.status, walk::sim::RunStatus::Completed) << r.message;
  EXPECT_FALSE(r.fell);
  const auto segments = score.segments();
  ASSERT_EQ(segments.size(), 1u);  // the stand segment is shorter than the settle time
  EXPECT_NEAR(segments[0].measured.x(), 0.5, 0.05);
  EXPECT_LT(segments[0].velocity_error, 0.1);
  EXPECT_LT(score.maxTilt(), 0.3);
  EXPECT_GT(score.stances(), 20);  // it did trot: 2 s at 0.3 s per cycle, 4 stances per cycle
  EXPECT_GE(controllerOf(sim).mpcSolves(), 2500 / 30);
  EXPECT_EQ(controllerOf(sim).mpcFailures(), 0);
}

TEST(QuadrupedMpc, EstimatorStaysNearTheGroundTruthWhileTrotting) {
  auto s = scenario({"duration=3"});
  walk::sim::Simulation sim(s.setup, std::move(s.controller));
  while (sim.world().time() < 1.5) ASSERT_TRUE(sim.step());
  const auto& c = controllerOf(sim);
  double velocity_sq = 0.0, tilt_max = 0.0, height_max = 0.0;
  int n = 0;
  for (int k = 0; k < 1000; ++k) {
    ASSERT_TRUE(sim.step());
    const auto& truth = sim.groundTruth();  // of this control tick, as the estimate
    const auto& est = c.observer().state();
    velocity_sq += (est.com_velocity.head<2>() - truth.com_velocity.head<2>()).squaredNorm();
    const Eigen::Vector3d z_est = est.base.linear().col(2);
    const Eigen::Vector3d z_true = truth.base_pose.linear().col(2);
    tilt_max = std::max(tilt_max, std::acos(std::clamp(z_est.dot(z_true), -1.0, 1.0)));
    height_max = std::max(height_max, std::abs(est.com.z() - truth.com.z()));
    ++n;
  }
  EXPECT_LT(std::sqrt(velocity_sq / n), 0.05);
  EXPECT_LT(tilt_max, 0.02);
  EXPECT_LT(height_max, 0.01);
}

TEST(QuadrupedMpc, ControlTickAllocatesNothing) {
  auto s = scenario({"duration=3"});
  walk::sim::Simulation sim(s.setup, std::move(s.controller));
  for (int k = 0; k < 400; ++k) ASSERT_TRUE(sim.step());  // standing, then the trot starts
  auto& controller = controllerOf(sim);
  walk::sim::JointCommand command = walk::sim::JointCommand::zero(sim.sensors().q);
  long allocations = 0;
  {
    walk::test::AllocationCounter counter;
    // The loop through the gait change at 0.5 s and about 40 MPC solves, then direct calls.
    for (int k = 0; k < 1200; ++k) sim.step();
    for (int k = 0; k < 60; ++k) controller.update(sim.sensors(), command);
    allocations = counter.count();
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_EQ(sim.status(), walk::sim::RunStatus::Completed);
  EXPECT_EQ(controller.scheduler().gait().name, "trot");
  EXPECT_TRUE(command.tau.allFinite());
}

TEST(QuadrupedMpc, NaNSensorValueStopsWithADampingCommand) {
  for (const char* what : {"encoder", "gyro", "force"}) {
    auto s = scenario({"duration=2"});
    walk::sim::Simulation sim(s.setup, std::move(s.controller));
    for (int k = 0; k < 700; ++k) ASSERT_TRUE(sim.step());
    walk::test::expectNaNStopsWithDamping(controllerOf(sim), sim.sensors(), what);
  }
}

TEST(QuadrupedMpc, ConfigIsLoadedStrictly) {
  const auto error = [](const std::string& set) {
    return walk::test::errorOf([&] { scenario({set}); });
  };
  EXPECT_CONTAINS(error("controller.config.swing.apex=0.1"), "apex");
  EXPECT_CONTAINS(error("controller.config.commands=[{time: 0, gait: trott}]"), "trott");
  EXPECT_CONTAINS(error("controller.config.commands=[{time: 0.2, gait: trot}]"), "time");
  EXPECT_CONTAINS(error("controller.config.commands=[{time: 0}, {time: 0}]"), "commands[1]");
  EXPECT_CONTAINS(error("controller.config.mpc.f_max=-1"), "f_max");
  EXPECT_CONTAINS(error("controller.config.mpc.inertia=heavy"), "inertia");
  EXPECT_CONTAINS(error("controller.config.trust_window=0.7"), "trust_window");
  // mpc.dt must be a whole number of control periods: found at reset, naming the key.
  auto s = scenario({"controller.config.mpc.dt=0.0305"});
  EXPECT_CONTAINS(walk::test::errorOf([&] {
                    walk::sim::Simulation sim(s.setup, std::move(s.controller));
                  }),
                  "controller.config.mpc.dt");
}

}  // namespace
