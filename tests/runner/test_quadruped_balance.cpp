// The torque-controlled quadruped under `quadruped_balance` (sim/scenarios/
// quadruped_stand_balance.yaml and quadruped_push_balance.yaml: ODE, Dantzig, IMU noise and
// bias): it stands, holds a commanded lean, survives a push, its update allocates nothing, bad
// input stops it safely and its configuration is loaded strictly. Every pose figure is the
// simulator's ground truth.
//
// Bounds:
//  - standing: the true CoM stays within 5 mm of where it started over 1 s (the run summary's
//    settle tolerance, scoring.settle_tolerance; measured 0.9 mm) and the base within 0.02 rad
//    of level (a tenth of the lean command below; measured 0.003 rad); the QP's normal forces
//    sum to the weight m g within 1 %;
//  - lean: the pose goal, pitch 0.2 rad; over the last 0.3 s of a 1 s hold the true
//    pitch within 0.02 rad (10 % of the command) of it and roll within 0.02 rad of level
//    (measured here 0.003 and 0.002 rad; on quadruped_stand_balance.yaml over every +-0.2 rad
//    roll and pitch command at most 0.008 rad);
//  - push: half of the largest lateral push survived, 3.3 N s of 6.56 N s (a 0.1 s push at the
//    base, bisected with `walk-sim compare` to 2 N on quadruped_push_balance.yaml), without a
//    fall, the CoM settled (within 5 mm of its final place) before the end and the base within
//    0.05 rad of level at the end (measured: CoM displaced 10 mm, settled 0.29 s after the push,
//    largest tilt 0.007 rad);
//  - failed QP: one active-set change per solve is too few once the push loads one side (the
//    other side's feet reach f_min), so the controller must stop there with a damping command.
#include "support/allocation_counter.hpp"
#include "support/error_of.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "runner/quadruped_test_support.hpp"
#include "sim/sim_test_support.hpp"
#include "walk/core/math/rpy.hpp"
#include "walk/runner/controllers.hpp"
#include "walk/runner/quadruped_balance_controller.hpp"
#include "walk/sim/scenario.hpp"
#include "walk/sim/simulation.hpp"

namespace {

walk::sim::Scenario scenario(const char* file, std::vector<std::string> overrides = {}) {
  const auto path = std::filesystem::path(WALK_SOURCE_DIR) / "sim" / "scenarios" / file;
  return walk::sim::loadScenario(path.string(), walk::runner::controllerRegistry(),
                                 &walk::sim::test::shippedPosture, overrides);
}

walk::sim::Scenario standing(std::vector<std::string> overrides = {}) {
  return scenario("quadruped_stand_balance.yaml", std::move(overrides));
}

walk::runner::QuadrupedBalanceController& controllerOf(walk::sim::Simulation& sim) {
  return dynamic_cast<walk::runner::QuadrupedBalanceController&>(sim.controller());
}

Eigen::Vector3d trueRpy(const walk::sim::Simulation& sim) {
  return walk::rotationToRpy(sim.groundTruth().base_pose.linear());
}

TEST(QuadrupedBalance, StandsStill) {
  auto s = standing({"duration=1", "controller.config.commands=[{time: 0}]"});
  walk::sim::Simulation sim(s.setup, std::move(s.controller));
  ASSERT_TRUE(sim.step());
  const Eigen::Vector3d start = sim.groundTruth().com;
  double drift = 0.0, tilt = 0.0;
  while (sim.step()) {
    drift = std::max(drift, (sim.groundTruth().com - start).norm());
    tilt = std::max(tilt, trueRpy(sim).head<2>().cwiseAbs().maxCoeff());
  }
  EXPECT_EQ(sim.status(), walk::sim::RunStatus::Completed);
  EXPECT_LT(drift, 0.005);
  EXPECT_LT(tilt, 0.02);
  // It carries its weight on the QP's forces: their sum is m g within 1 %.
  const auto& forces = controllerOf(sim).forces().point_forces;
  EXPECT_NEAR(forces.row(2).sum(), controllerOf(sim).mass() * 9.81,
              0.01 * controllerOf(sim).mass() * 9.81);
}

TEST(QuadrupedBalance, HoldsACommandedPitchOfTwoTenthsOfARadian) {
  auto s = standing({"duration=1", "controller.config.commands=[{time: 0, rpy: [0, 0.2, 0]}]"});
  walk::sim::Simulation sim(s.setup, std::move(s.controller));
  double pitch_error = 0.0, roll_error = 0.0;
  int samples = 0;
  while (sim.step()) {
    if (sim.world().time() < 0.7) continue;
    const Eigen::Vector3d rpy = trueRpy(sim);
    pitch_error = std::max(pitch_error, std::abs(rpy.y() - 0.2));
    roll_error = std::max(roll_error, std::abs(rpy.x()));
    ++samples;
  }
  EXPECT_EQ(sim.status(), walk::sim::RunStatus::Completed);
  EXPECT_GT(samples, 250);
  EXPECT_LT(pitch_error, 0.02);
  EXPECT_LT(roll_error, 0.02);
  EXPECT_NEAR(controllerOf(sim).rpyReference().y(), 0.2, 1e-3);  // the reference arrived
}

TEST(QuadrupedBalance, SurvivesHalfTheLargestLateralPush) {
  auto s = scenario("quadruped_push_balance.yaml",
                    {"duration=1.3", "disturbances[0].start=0.3", "disturbances[0].magnitude=33"});
  walk::sim::Simulation sim(s.setup, std::move(s.controller));
  const auto r = sim.run();
  ASSERT_EQ(r.status, walk::sim::RunStatus::Completed) << r.message;
  EXPECT_FALSE(r.fell);
  ASSERT_EQ(r.disturbances.size(), 1u);
  EXPECT_GT(r.disturbances[0].max_com_offset, 0.005);  // it was pushed
  EXPECT_GE(r.disturbances[0].settle_time, 0.0);       // and settled before the end
  EXPECT_LT(trueRpy(sim).head<2>().cwiseAbs().maxCoeff(), 0.05);
}

TEST(QuadrupedBalance, ControlTickAllocatesNothing) {
  auto s = standing({"duration=2"});
  walk::sim::Simulation sim(s.setup, std::move(s.controller));
  for (int k = 0; k < 400; ++k) ASSERT_TRUE(sim.step());
  auto& controller = controllerOf(sim);
  walk::sim::JointCommand command = walk::sim::JointCommand::zero(sim.sensors().q);
  long allocations = 0;
  {
    walk::test::AllocationCounter counter;
    // The loop through the roll command at 0.5 s, then direct calls.
    for (int k = 0; k < 300; ++k) sim.step();
    for (int k = 0; k < 60; ++k) controller.update(sim.sensors(), command);
    allocations = counter.count();
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_EQ(sim.status(), walk::sim::RunStatus::Completed);
  EXPECT_GT(controller.rpyReference().x(), 0.05);  // the roll command was on its way
  EXPECT_TRUE(command.tau.allFinite());
}

TEST(QuadrupedBalance, NaNSensorValueStopsWithADampingCommand) {
  for (const char* what : {"encoder", "gyro", "force"}) {
    auto s = standing({"duration=1"});
    walk::sim::Simulation sim(s.setup, std::move(s.controller));
    for (int k = 0; k < 200; ++k) ASSERT_TRUE(sim.step());
    walk::test::expectNaNStopsWithDamping(controllerOf(sim), sim.sensors(), what);
  }
}

TEST(QuadrupedBalance, FailedQpStopsWithADampingCommand) {
  // One active-set change per solve: enough while standing (the weight's solution has no
  // bound active), not once the push loads one side and the other side's feet reach f_min.
  auto s = scenario("quadruped_push_balance.yaml",
                    {"duration=1.3", "disturbances[0].start=0.3", "disturbances[0].magnitude=33",
                     "controller.config.qp.max_iterations=1"});
  walk::sim::Simulation sim(s.setup, std::move(s.controller));
  while (sim.step()) {
  }
  EXPECT_EQ(sim.status(), walk::sim::RunStatus::ControllerFailed);
  EXPECT_GT(sim.world().time(), 0.3);  // it stood until the push
  auto& controller = controllerOf(sim);
  EXPECT_NE(controller.failureMessage().find("balance QP"), std::string::npos)
      << controller.failureMessage();
  walk::sim::JointCommand command = walk::sim::JointCommand::zero(sim.sensors().q);
  EXPECT_EQ(controller.update(sim.sensors(), command), walk::sim::ControlStatus::Failed);
  EXPECT_EQ(command.tau.norm(), 0.0);
  EXPECT_EQ(command.kp.norm(), 0.0);
  EXPECT_GT(command.kd.minCoeff(), 0.0);
}

TEST(QuadrupedBalance, ConfigIsLoadedStrictly) {
  const auto error = [](const std::string& set) {
    return walk::test::errorOf([&] { standing({set}); });
  };
  EXPECT_CONTAINS(error("controller.config.gain.kp=[1, 1, 1]"), "gain");
  EXPECT_CONTAINS(error("controller.config.gains.kp=[1, 1]"), "gains.kp");
  EXPECT_CONTAINS(error("controller.config.gains.ki=[1, 1, 1]"), "ki");
  EXPECT_CONTAINS(error("controller.config.qp.f_max=1"), "f_max");  // below f_min = 2
  EXPECT_CONTAINS(error("controller.config.qp.S=[1, 1, 1]"), "qp.S");
  EXPECT_CONTAINS(error("controller.config.qp.max_iterations=0"), "max_iterations");
  EXPECT_CONTAINS(error("controller.config.qp={alpha: 0, beta: 0}"), "alpha");
  EXPECT_CONTAINS(error("controller.config.inertia=heavy"), "inertia");
  EXPECT_CONTAINS(error("controller.config.reference.bandwidth=0"), "bandwidth");
  EXPECT_CONTAINS(error("controller.config.commands=[{time: 0, gait: trot}]"), "commands[0].gait");
  EXPECT_CONTAINS(error("controller.config.commands=[{time: 0}, {time: 1, velocity: [0.5, 0]}]"),
                  "commands[1].velocity");
  EXPECT_CONTAINS(error("controller.config.commands=[{time: 0, rpy: [0, 2, 0]}]"), "rpy");
}

}  // namespace
