// The `walking` controller on the shipped biped in ODE, scored from the simulator's ground truth
// against the footstep plan anchored on the robot's true initial soles (walking_score.hpp):
// 4 steps of 0.2 m with each pattern generator and each position stabilizer, every footprint
// within 1 cm and 2 degrees of the plan and the final CoM within 2 cm of the final feet's midpoint (issue 12's flat-ground goals);
// update() allocates nothing; a NaN sensor value fails safely; a bad plan is an error naming it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <cstdio>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "runner/walking_test_support.hpp"
#include "sim/sim_test_support.hpp"
#include "support/allocation_counter.hpp"
#include "support/error_of.hpp"
#include "walk/core/error.hpp"
#include "walk/runner/controllers.hpp"
#include "walk/runner/walking_controller.hpp"
#include "walk/runner/walking_score.hpp"
#include "walk/sim/scenario.hpp"
#include "walk/sim/simulation.hpp"

namespace walk::runner {
namespace {

const std::string kScenario = std::string(WALK_SOURCE_DIR) + "/sim/scenarios/biped_walk.yaml";

// 4 steps: 1.6 s initial double support, 4 x (0.8 + 0.2) s, 2 s final double support.
constexpr double kFourStepDuration = 1.6 + 4 * 1.0 + 2.0;

sim::Scenario scenario(std::vector<std::string> overrides) {
  return sim::loadScenario(kScenario, controllerRegistry(), &sim::test::shippedPosture, overrides);
}

// (generator, stabilizer): the scenario's zmp_admittance gains, or dcm_feedback's defaults.
using Combination = std::pair<std::string, std::string>;

class EveryCombination : public ::testing::TestWithParam<Combination> {};

// The overrides with `stabilizer` in place of the scenario's zmp_admittance.
std::vector<std::string> withStabilizer(std::vector<std::string> overrides,
                                        const std::string& stabilizer) {
  if (stabilizer != "zmp_admittance") {
    overrides.push_back("controller.config.stabilizer={type: " + stabilizer + "}");
  }
  return overrides;
}

TEST_P(EveryCombination, WalksFourStepsOntoThePlan) {
  const std::string name = GetParam().first + "-" + GetParam().second;
  sim::Scenario sc = scenario(withStabilizer(
      {"controller.config.steps=4", "controller.config.generator=" + GetParam().first,
       "duration=" + std::to_string(kFourStepDuration), "log.rate=100"},
      GetParam().second));
  sim::Simulation sim(sc.setup, std::move(sc.controller));
  const auto& walker = dynamic_cast<const WalkingController&>(sim.controller());
  const auto scored = walk::test::walkScored(sim);
  const WalkingScore& score = *scored;
  ASSERT_TRUE(walk::test::walkedAllSteps(sim, score, 4u));
  walk::test::expectLandingsWithinGoals(score, name);
  const Eigen::Vector3d com = sim.groundTruth().com;  // the run's last step
  const double com_error = score.finalComError(com);
  std::printf("%s: final CoM %.2f mm from the final feet's midpoint\n", name.c_str(),
              1e3 * com_error);
  EXPECT_LT(com_error, 0.02);
  // It walked: the CoM travelled about the plan's 0.7 m (4 steps of 0.2 m, feet ending 0.2 m
  // apart along x: midpoint at 0.7 m).
  EXPECT_GT(com.x(), 0.6);
}

INSTANTIATE_TEST_SUITE_P(Biped, EveryCombination,
                         ::testing::Values(Combination{"preview", "zmp_admittance"},
                                           Combination{"dcm", "zmp_admittance"},
                                           Combination{"preview", "dcm_feedback"},
                                           Combination{"dcm", "dcm_feedback"}),
                         [](const auto& info) {
                           return info.param.first + "_" + info.param.second;
                         });

TEST(Walking, WalkSimSummaryScoresTheWalk) {
  // walk-sim's JSON summary carries the same ground-truth score of the walk.
  namespace fs = std::filesystem;
  const fs::path out = fs::path(WALK_BINARY_DIR) / "test_walking_summary";
  fs::remove_all(out);
  const std::string command = std::string(WALK_BINARY_DIR) + "/bin/walk-sim run " + kScenario +
                              " --no-log --out " + out.string() +
                              " --set controller.config.steps=4 --set duration=" +
                              std::to_string(kFourStepDuration) + " > /dev/null";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  std::ifstream in(out / "biped_walk.json");
  const auto j = nlohmann::json::parse(in);
  const auto& w = j.at("walking");
  EXPECT_EQ(w.at("steps_planned").get<int>(), 4);
  ASSERT_EQ(w.at("footprints").size(), 4u);
  double largest = 0.0;
  for (const auto& f : w.at("footprints")) largest = std::max(largest, f.at("position_error").get<double>());
  EXPECT_EQ(w.at("max_landing_error").get<double>(), largest);
  EXPECT_LT(largest, 0.01);
  EXPECT_LT(w.at("final_com_error").get<double>(), 0.02);
  EXPECT_GT(largest, 0.0);
  // The measured ZMP against the pattern's: sampled, positive, rms below max, and within a sole
  // length (0.19 m) of the reference at worst.
  const double rms = w.at("zmp_error_rms").get<double>(), max = w.at("zmp_error_max").get<double>();
  EXPECT_GT(rms, 0.0);
  EXPECT_LE(rms, max);
  EXPECT_LT(max, 0.19);
}

class EveryStabilizer : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryStabilizer, UpdateAllocatesNothingWhileWalking) {
  sim::Scenario sc =
      scenario(withStabilizer({"controller.config.steps=4", "duration=4"}, GetParam()));
  sim::Simulation sim(sc.setup, std::move(sc.controller));
  // Into the first single support (1.6 s initial double support, then the right foot swings).
  while (sim.sensors().time < 2.0) ASSERT_TRUE(sim.step());
  long allocations = 0;
  {
    walk::test::AllocationCounter counter;
    for (int i = 0; i < 300; ++i) ASSERT_TRUE(sim.step());
    allocations = counter.count();
  }
  EXPECT_EQ(allocations, 0);
}

INSTANTIATE_TEST_SUITE_P(Biped, EveryStabilizer,
                         ::testing::Values("zmp_admittance", "dcm_feedback", "hip_strategy"));

TEST(Walking, NonFiniteSensorValueFailsWithTheLastCommand) {
  sim::Scenario sc = scenario({"controller.config.steps=4", "duration=4"});
  sim::Simulation sim(sc.setup, std::move(sc.controller));
  while (sim.sensors().time < 2.0) ASSERT_TRUE(sim.step());
  sim::JointCommand before = sim::JointCommand::zero(sim.sensors().q);
  ASSERT_EQ(sim.controller().update(sim.sensors(), before), sim::ControlStatus::Ok);
  sim::SensorData bad = sim.sensors();
  bad.imu.accel.z() = std::numeric_limits<double>::quiet_NaN();
  sim::JointCommand command = before;
  EXPECT_EQ(sim.controller().update(bad, command), sim::ControlStatus::Failed);
  EXPECT_EQ(command.q, before.q);
  EXPECT_TRUE(command.tau.allFinite() && command.qd.allFinite());
}

// The scenario with `overrides`, loaded and its controller reset in a simulation.
void build(std::vector<std::string> overrides) {
  sim::Scenario sc = scenario(std::move(overrides));
  sim::Simulation sim(sc.setup, std::move(sc.controller));
}

TEST(Walking, BadPlanIsAnErrorNamingIt) {
  const std::string missing =
      walk::test::errorOf([] { build({"controller.config.plan=no_such_plan.yaml"}); });
  EXPECT_CONTAINS(missing, "no_such_plan.yaml");
  EXPECT_CONTAINS(missing, "controller.config.plan");
  EXPECT_CONTAINS(walk::test::errorOf([] { scenario({"controller.config.generator=spline"}); }),
                  "generator");
}

TEST(Walking, ZmpTrackingConfigIsStrict) {
  EXPECT_CONTAINS(
      walk::test::errorOf([] { scenario({"controller.config.zmp_tracking={k_z: 1.0}"}); }),
      "k_z");
  EXPECT_CONTAINS(
      walk::test::errorOf([] { scenario({"controller.config.zmp_tracking={type: spring}"}); }),
      "spring");
  // Choi's condition K_X > w > K_P (w = 3.5 1/s here) is checked when the controller is built.
  const std::string choi = walk::test::errorOf([] {
    build({"controller.config.stabilizer={type: dcm_feedback}",
           "controller.config.zmp_tracking={k_x: 2.0}"});
  });
  EXPECT_CONTAINS(choi, "controller.config.zmp_tracking");
  EXPECT_CONTAINS(choi, "k_x");
}

}  // namespace
}  // namespace walk::runner
