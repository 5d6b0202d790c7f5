// The `walking` controller up 5 cm stairs in ODE (sim/scenarios/biped_stairs.yaml), from a plan
// with per-step sole heights (planners/plans/stairs_up.yaml, the first 4 steps: two treads,
// 10 cm up), scored from the simulator's ground truth (walking_score.hpp): no fall, every
// footprint within 1 cm horizontally and 2 degrees of the plan and within 5 mm of its planned
// height (a foot that caught a riser edge or was planned flat lands 5 cm off), the final CoM
// within 2 cm of the final feet's midpoint and 10 cm higher than at the start (within 1 cm).
// And up a true 5 degree ramp (sim/scenarios/biped_ramp_up.yaml, planners/plans/ramp_up.yaml,
// the first 4 steps): every footprint within 1 cm and 2 degrees of the plan, within 5 mm of its
// height and 1 degree of its planned sole pitch (a level sole on the incline would be 5 degrees
// off). The same steps planned with level soles do not walk with the landing compliance off,
// and walk with it on (the landing soles settle onto the incline).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "runner/walking_test_support.hpp"
#include "sim/sim_test_support.hpp"
#include "walk/runner/controllers.hpp"
#include "walk/runner/walking_controller.hpp"
#include "walk/runner/walking_score.hpp"
#include "walk/sim/scenario.hpp"
#include "walk/sim/simulation.hpp"

namespace walk::runner {
namespace {

const std::string kScenario = std::string(WALK_SOURCE_DIR) + "/sim/scenarios/biped_stairs.yaml";

// 4 steps: 1.6 s initial double support, 4 x (0.8 + 0.2) s, 0.2 s final transfer, 1 s standing.
constexpr double kFourStepDuration = 1.6 + 4 * 1.0 + 0.2 + 1.0;

// The first 4 steps of a scenario's plan, with `extra` overrides.
sim::Scenario fourSteps(const std::string& path, std::vector<std::string> extra = {"log.rate=100"}) {
  extra.push_back("controller.config.steps=4");
  extra.push_back("duration=" + std::to_string(kFourStepDuration));
  return sim::loadScenario(path, controllerRegistry(), &sim::test::shippedPosture, extra);
}

TEST(WalkingStairs, ClimbsTwoTreadsOfFiveCentimetres) {
  sim::Scenario sc = fourSteps(kScenario);
  sim::Simulation sim(sc.setup, std::move(sc.controller));
  const auto& walker = dynamic_cast<const WalkingController&>(sim.controller());
  // The plan carries the heights: 5 cm per tread, two feet per tread.
  ASSERT_EQ(walker.plan().steps.size(), 4u);
  EXPECT_NEAR(walker.plan().steps[3].z, 0.10, 1e-12);
  const auto scored = walk::test::walkScored(sim);
  const WalkingScore& score = *scored;
  ASSERT_TRUE(walk::test::walkedAllSteps(sim, score, 4u));
  for (const FootprintError& f : score.footprints()) {
    std::printf("stairs step %d (%s): landing error %.2f mm, yaw %.3f deg, height %.2f mm\n",
                f.step, f.foot == 0 ? "right" : "left", 1e3 * f.position, f.yaw * 180.0 / M_PI,
                1e3 * f.height);
    EXPECT_LT(f.position, 0.01) << "step " << f.step;
    EXPECT_LT(f.yaw, 2.0 * M_PI / 180.0) << "step " << f.step;
    EXPECT_LT(f.height, 0.005) << "step " << f.step;
  }
  const Eigen::Vector3d com = sim.groundTruth().com;  // the run's last step
  const double com_z0 = sim.result().initial_com.z();
  std::printf("stairs: final CoM %.2f mm from the final feet's midpoint, %.2f mm up\n",
              1e3 * score.finalComError(com), 1e3 * (com.z() - com_z0));
  EXPECT_LT(score.finalComError(com), 0.02);
  EXPECT_NEAR(com.z() - com_z0, 0.10, 0.01);
}

const std::string kRamp = std::string(WALK_SOURCE_DIR) + "/sim/scenarios/biped_ramp_up.yaml";

TEST(WalkingRamp, WalksUpAFiveDegreeRampWithPitchedSoles) {
  sim::Scenario sc = fourSteps(kRamp);
  sim::Simulation sim(sc.setup, std::move(sc.controller));
  const auto scored = walk::test::walkScored(sim);
  const WalkingScore& score = *scored;
  ASSERT_TRUE(walk::test::walkedAllSteps(sim, score, 4u));
  for (const FootprintError& f : score.footprints()) {
    std::printf("ramp step %d (%s): landing error %.2f mm, yaw %.3f deg, height %.2f mm, "
                "pitch %.3f deg\n",
                f.step, f.foot == 0 ? "right" : "left", 1e3 * f.position, f.yaw * 180.0 / M_PI,
                1e3 * f.height, f.pitch * 180.0 / M_PI);
    EXPECT_LT(f.position, 0.01) << "step " << f.step;
    EXPECT_LT(f.yaw, 2.0 * M_PI / 180.0) << "step " << f.step;
    EXPECT_LT(f.height, 0.005) << "step " << f.step;
    EXPECT_LT(f.pitch, 1.0 * M_PI / 180.0) << "step " << f.step;
  }
  EXPECT_LT(score.finalComError(sim.groundTruth().com), 0.02);
}

// The ramp plan's first 4 steps with every sole pitch 0: a plan that does not know the incline.
std::string levelSoleRampPlan() {
  FootstepPlan level =
      loadFootstepPlan(std::string(WALK_SOURCE_DIR) + "/planners/plans/ramp_up.yaml");
  for (Footstep& s : level.steps) s.pitch = 0.0;
  const std::string path = std::string(WALK_BINARY_DIR) + "/test_ramp_level_soles.yaml";
  std::ofstream(path) << footstepPlanToYaml(level);
  return path;
}

TEST(WalkingRamp, LevelSolesWithoutLandingComplianceDoNotWalkTheRamp) {
  // Held level by the stiff ankles, the soles land on their heels and the walk fails.
  sim::Scenario flat = fourSteps(kRamp, {"controller.config.plan=" + levelSoleRampPlan(),
                                         "controller.config.sole_compliance.enabled=false"});
  sim::Simulation sim(flat.setup, std::move(flat.controller));
  while (sim.step()) {
  }
  EXPECT_NE(sim.result().status, sim::RunStatus::Completed);
}

TEST(WalkingRamp, LandingComplianceWalksTheRampWithLevelSoles) {
  // The landing soles turn onto the incline the plan does not know (sole_compliance.hpp): all
  // 4 steps land within the flat-ground goals, and the last landed sole (left, on the incline)
  // has settled at the incline's pitch (-0.0873 rad, toe up) within 1 degree.
  sim::Scenario sc = fourSteps(kRamp, {"controller.config.plan=" + levelSoleRampPlan()});
  sim::Simulation sim(sc.setup, std::move(sc.controller));
  const auto& walker = dynamic_cast<const WalkingController&>(sim.controller());
  const auto scored = walk::test::walkScored(sim);
  const WalkingScore& score = *scored;
  ASSERT_TRUE(walk::test::walkedAllSteps(sim, score, 4u));
  walk::test::expectLandingsWithinGoals(score, "level soles, ramp");
  EXPECT_LT(score.finalComError(sim.groundTruth().com), 0.02);
  const std::vector<std::string> names = walker.referenceNames();
  const auto it = std::find(names.begin(), names.end(), "l_sole_pitch");
  ASSERT_NE(it, names.end());
  const double pitch = walker.references()(it - names.begin());
  std::printf("left sole's compliance pitch at the end: %.4f rad (incline -0.0873)\n", pitch);
  EXPECT_NEAR(pitch, -0.0873, 1.0 * M_PI / 180.0);
}

}  // namespace
}  // namespace walk::runner
