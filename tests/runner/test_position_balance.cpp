// The `balance` controller (state observer + stabilizer + whole-body IK, position-controlled)
// on the shipped biped in ODE, scored from the simulator's ground truth: every position
// stabilizer stands still and survives a push of half its measured limit; a bad gain, an unknown
// key and a NaN sensor value are handled; update() allocates nothing.
//
// Push limits measured with sim/scenarios/biped_stand_balance.yaml (0.1 s at the pelvis,
// forward, bisection to 5 N): zmp_admittance 156 N, dcm_feedback 152 N, hip_strategy 160 N.
// Half of the smallest, 75 N (7.5 N s, a CoM velocity jump of about 0.18 m/s), is used here.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "sim/sim_test_support.hpp"
#include "support/allocation_counter.hpp"
#include "walk/core/error.hpp"
#include "walk/runner/controllers.hpp"
#include "walk/runner/position_balance_controller.hpp"
#include "walk/sim/scenario.hpp"
#include "walk/sim/simulation.hpp"

namespace walk::runner {
namespace {

const std::string kScenario = std::string(WALK_SOURCE_DIR) + "/sim/scenarios/biped_stand_balance.yaml";

std::vector<std::string> stabilizerOverrides(const std::string& type) {
  // The shipped scenario carries zmp_admittance gains; other stabilizers take their defaults.
  if (type == "zmp_admittance") return {};
  return {"controller.config.stabilizer={type: " + type + "}"};
}

sim::Scenario scenario(const std::string& type, std::vector<std::string> overrides) {
  for (const auto& o : stabilizerOverrides(type)) overrides.push_back(o);
  return sim::loadScenario(kScenario, controllerRegistry(), &sim::test::shippedPosture, overrides);
}

struct Score {
  sim::RunResult result;
  double final_com_drift = 0.0;  // horizontal |c(T) - c(0)| [m], ground truth
};

Score runScenario(sim::Scenario s) {
  sim::Simulation sim(s.setup, std::move(s.controller));
  const Eigen::Vector3d c0 = sim.groundTruth().com;
  Score score;
  score.result = sim.run();
  score.final_com_drift = (score.result.final_com - c0).head<2>().norm();
  return score;
}

class EveryPositionStabilizer : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryPositionStabilizer, StandsStillThreeSeconds) {
  const Score s = runScenario(scenario(GetParam(), {"disturbances=[]"}));
  EXPECT_EQ(s.result.status, sim::RunStatus::Completed) << s.result.message;
  EXPECT_FALSE(s.result.fell);
  // Standing still under sensor noise and bias: the CoM stays within 1 cm and the trunk upright.
  EXPECT_LT(s.result.max_com_displacement, 0.01);
  EXPECT_LT(s.result.max_base_tilt, 0.02);
  std::printf("%s standing: max CoM displacement %.4f m, final drift %.4f m, max tilt %.4f rad\n",
              GetParam().c_str(), s.result.max_com_displacement, s.final_com_drift,
              s.result.max_base_tilt);
}

TEST_P(EveryPositionStabilizer, SurvivesHalfItsMeasuredPushLimit) {
  const Score s = runScenario(scenario(GetParam(), {"duration=4", "disturbances=[{type: push, "
                                                    "link: pelvis, direction: [1, 0, 0], "
                                                    "magnitude: 75, start: 1.0, duration: 0.1}]"}));
  EXPECT_EQ(s.result.status, sim::RunStatus::Completed) << s.result.message;
  EXPECT_FALSE(s.result.fell);
  // The push moved the robot, and it came back to within 2 cm of where it stood.
  EXPECT_GT(s.result.max_com_displacement, 0.005);
  EXPECT_LT(s.final_com_drift, 0.02);
  std::printf("%s pushed (75 N, 0.1 s): max CoM displacement %.4f m, final drift %.4f m\n",
              GetParam().c_str(), s.result.max_com_displacement, s.final_com_drift);
}

TEST_P(EveryPositionStabilizer, UpdateAllocatesNothing) {
  sim::Scenario sc = scenario(GetParam(), {"duration=2"});
  sim::Simulation sim(sc.setup, std::move(sc.controller));
  for (int i = 0; i < 200; ++i) ASSERT_TRUE(sim.step());  // warm up: contacts loaded
  sim::JointCommand command = sim::JointCommand::zero(sim.sensors().q);
  const sim::SensorData sensors = sim.sensors();
  long allocations = 0;
  {
    walk::test::AllocationCounter counter;
    for (int i = 0; i < 100; ++i) {
      ASSERT_EQ(sim.controller().update(sensors, command), sim::ControlStatus::Ok);
    }
    allocations = counter.count();
  }
  EXPECT_EQ(allocations, 0);
}

TEST_P(EveryPositionStabilizer, NonFiniteSensorValueFailsWithTheLastCommand) {
  for (const int which : {0, 1, 2}) {
    // A fresh controller each time (a failed controller stays failed).
    sim::Scenario sc = scenario(GetParam(), {"duration=2"});
    sim::Simulation sim(sc.setup, std::move(sc.controller));
    for (int i = 0; i < 200; ++i) ASSERT_TRUE(sim.step());
    sim::JointCommand before = sim::JointCommand::zero(sim.sensors().q);
    ASSERT_EQ(sim.controller().update(sim.sensors(), before), sim::ControlStatus::Ok);
    sim::SensorData bad = sim.sensors();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    if (which == 0) bad.q(3) = nan;
    if (which == 1) bad.imu.gyro.y() = nan;
    if (which == 2) bad.feet[1].force.z() = nan;
    sim::JointCommand command = before;
    EXPECT_EQ(sim.controller().update(bad, command), sim::ControlStatus::Failed) << which;
    EXPECT_TRUE(command.q.allFinite() && command.tau.allFinite() && command.kp.allFinite());
    EXPECT_EQ(command.q, before.q) << which;  // the last good command is held
    EXPECT_FALSE(sim.controller().failureMessage().empty());
  }
}

INSTANTIATE_TEST_SUITE_P(Biped, EveryPositionStabilizer,
                         ::testing::Values("zmp_admittance", "dcm_feedback", "hip_strategy"));

TEST(PositionBalance, GainsBreakingChoisConditionAreRejectedNamingTheKey) {
  // omega = sqrt(9.81 / 0.80) = 3.5 1/s for the shipped biped: K_X = 2 breaks K_X > omega.
  sim::Scenario s = scenario("zmp_admittance", {"controller.config.stabilizer.k_x=2.0"});
  try {
    sim::Simulation sim(s.setup, std::move(s.controller));
    FAIL() << "accepted k_x = 2";
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("controller.config.stabilizer"), std::string::npos) << msg;
    EXPECT_NE(msg.find("k_x"), std::string::npos) << msg;
  }
}

TEST(PositionBalance, UnknownKeysAreRejectedNamingThem) {
  for (const auto& [override_text, key] : std::vector<std::pair<std::string, std::string>>{
           {"controller.config.stabiliser={type: dcm_feedback}", "stabiliser"},
           {"controller.config.stabilizer.k_d=1", "k_d"},
           {"controller.config.servo.ki=1", "ki"},
           {"controller.config.stabilizer.type=passivity_typo", "type"}}) {
    try {
      scenario("zmp_admittance", {override_text});
      ADD_FAILURE() << "accepted " << override_text;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace walk::runner
