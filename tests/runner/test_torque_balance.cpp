// The torque-controlled biped under `torque_balance` (sim/scenarios/biped_stand_passivity.yaml:
// ODE, Dantzig, explicit joint torques, IMU noise and bias) stands and survives the scenario's
// push, and its update allocates nothing.
//
// Bounds, from the physics rather than from a recorded run:
//  - standing 3 s: the CoM reference is the centre of the support polygon at the initial
//    height, and the nominal posture puts the CoM within a few millimetres of it; the estimate
//    the springs act on drifts with the base-velocity error of the estimator (at most 2 mm/s
//    standing, DESIGN.md section 3: 6 mm over 3 s). The CoM must stay within 1 cm of its start.
//  - the push (60 N for 0.1 s, an impulse of 6 N s on 41.21 kg: a CoM velocity jump v0 of
//    0.146 m/s) is inside the ankle strategy's reach, M d w = 41.21 kg x 0.095 m x 3.5 1/s =
//    13.7 N s for the sole's front half-length d (DESIGN.md section 9). The least excursion
//    any ankle strategy achieves (ZMP at the toe at once; LIPM energy v^2 - w^2 (x - d)^2
//    conserved) is d - sqrt(d^2 - (v0/w)^2) = 9.6 mm; the bound is three times that, 3 cm,
//    well inside the sole (a CoM that is not stopped leaves it at d = 9.5 cm), with the base
//    tilt below 0.1 rad and the CoM back within 1 cm of its start at the end.
#include "support/allocation_counter.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "sim/sim_test_support.hpp"
#include "walk/runner/controllers.hpp"
#include "walk/runner/torque_balance_controller.hpp"
#include "walk/sim/scenario.hpp"
#include "walk/sim/simulation.hpp"

namespace {

walk::sim::Scenario scenario(const std::vector<std::string>& overrides = {}) {
  const auto path =
      std::filesystem::path(WALK_SOURCE_DIR) / "sim" / "scenarios" / "biped_stand_passivity.yaml";
  return walk::sim::loadScenario(path.string(), walk::runner::controllerRegistry(),
                                 &walk::sim::test::shippedPosture, overrides);
}

TEST(TorqueBalance, ScenarioUsesTorqueActuationAndTheExactSolver) {
  const auto s = scenario();
  EXPECT_EQ(s.controller_type, "torque_balance");
  EXPECT_EQ(s.setup.robot.actuation, walk::sim::ActuatorMode::Torque);
  EXPECT_EQ(s.setup.world.method, walk::sim::StepMethod::Dantzig);
  ASSERT_EQ(s.setup.pushes.size(), 1u);
  EXPECT_DOUBLE_EQ(s.setup.pushes[0].start, 1.0);
}

TEST(TorqueBalance, TorqueBipedStandsThreeSeconds) {
  auto s = scenario();
  s.setup.pushes.clear();
  walk::sim::Simulation sim(s.setup, std::move(s.controller));
  const auto r = sim.run();
  ASSERT_EQ(r.status, walk::sim::RunStatus::Completed) << r.message;
  EXPECT_FALSE(r.fell);
  EXPECT_LT(r.max_com_displacement, 0.01);
  EXPECT_LT(r.max_base_tilt, 0.05);
  // It carries its weight on the soles at the end (summed normal forces = M g to 2 %).
  const auto& feet = sim.sensors().feet;
  double fz = 0.0;
  for (const auto& f : feet) fz += f.force.z();
  const double weight = sim.robot().totalMass() * 9.81;
  EXPECT_NEAR(fz, weight, 0.02 * weight);
}

TEST(TorqueBalance, TorqueBipedSurvivesTheScenarioPush) {
  auto s = scenario();
  walk::sim::Simulation sim(s.setup, std::move(s.controller));
  ASSERT_TRUE(sim.step());
  const Eigen::Vector3d start = sim.groundTruth().com;
  const auto r = sim.run();
  ASSERT_EQ(r.status, walk::sim::RunStatus::Completed) << r.message;
  EXPECT_FALSE(r.fell);
  EXPECT_LT(r.max_com_displacement, 0.03);
  EXPECT_LT(r.max_base_tilt, 0.1);
  EXPECT_LT((r.final_com.head<2>() - start.head<2>()).norm(), 0.01);
}

TEST(TorqueBalance, ControllerUpdateAllocatesNothing) {
  auto s = scenario();
  walk::sim::Simulation sim(s.setup, std::move(s.controller));
  for (int k = 0; k < 200; ++k) ASSERT_TRUE(sim.step());  // warm-up: contacts settle
  auto& controller = dynamic_cast<walk::runner::TorqueBalanceController&>(sim.controller());
  walk::sim::JointCommand command = walk::sim::JointCommand::zero(sim.sensors().q);
  long allocations = 0;
  {
    walk::test::AllocationCounter counter;
    // The whole loop (controller at every step, through the push at 1 s), then direct calls.
    for (int k = 0; k < 1000; ++k) sim.step();
    for (int k = 0; k < 100; ++k) controller.update(sim.sensors(), command);
    allocations = counter.count();
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_EQ(sim.status(), walk::sim::RunStatus::Completed);
  EXPECT_TRUE(command.tau.allFinite());
}

}  // namespace
