// Online step adaptation of the `walking` controller (step_adaptation_layer.hpp) on the shipped
// biped in ODE, 4 steps of the default plan with a 0.1 s push of 100 N at the pelvis to the
// right at t = 4.0 s (the middle of the third step's single support: the left foot stands, the
// right one swings): without adaptation the walk is lost, with it the walk completes; the
// adapted landing lies in the capture region (or at least within the kinematic limits, feet
// not crossing) and moved towards the push; the control tick allocates nothing while adapting;
// with no push the adaptation changes nothing; bad keys are errors naming them. A push towards
// the stance foot (the swing foot cannot cross over), lost by the fixed plan, is recovered by
// the stance ankle and the swing foot landing towards the push (no closer than
// min_step_width), the next step inheriting the shift; the re-planned weight transfer
// allocates nothing either.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "runner/walking_test_support.hpp"
#include "sim/sim_test_support.hpp"
#include "support/allocation_counter.hpp"
#include "walk/core/error.hpp"
#include "walk/runner/controllers.hpp"
#include "walk/runner/step_adaptation_layer.hpp"
#include "walk/runner/walking_controller.hpp"
#include "walk/runner/walking_score.hpp"
#include "walk/sim/scenario.hpp"
#include "walk/sim/simulation.hpp"

namespace walk::runner {
namespace {

const std::string kScenario = std::string(WALK_SOURCE_DIR) + "/sim/scenarios/biped_walk.yaml";

// 4 steps: 1.6 s initial double support, 4 x (0.8 + 0.2) s, 2 s final double support.
const std::string kPush =
    "disturbances=[{type: push, link: pelvis, point: [0, 0, 0], direction: [0, -1, 0], "
    "magnitude: 100, start: 4.0, duration: 0.1}]";

// 5 N s to the left, towards the left stance foot, in the same single support.
const std::string kStancePush =
    "disturbances=[{type: push, link: pelvis, point: [0, 0, 0], direction: [0, 1, 0], "
    "magnitude: 50, start: 4.0, duration: 0.1}]";

// The stance-side push is recovered over the steps after it: 6 steps, 9.6 s.
sim::Scenario scenario(bool adapt, bool push, const std::string& disturbance = kPush,
                       int steps = 4) {
  std::vector<std::string> overrides = {
      "controller.config.steps=" + std::to_string(steps),
      "duration=" + std::to_string(1.6 + steps + 2.0), "log.rate=10"};
  if (push) overrides.push_back(disturbance);
  if (adapt) overrides.push_back("controller.config.step_adaptation={enabled: true}");
  return sim::loadScenario(kScenario, controllerRegistry(), &sim::test::shippedPosture, overrides);
}

TEST(WalkingStepAdaptation, SurvivesAPushTheFixedPlanDoesNot) {
  {
    sim::Scenario sc = scenario(false, true);
    sim::Simulation sim(sc.setup, std::move(sc.controller));
    while (sim.step()) {
    }
    EXPECT_NE(sim.result().status, sim::RunStatus::Completed)
        << "the fixed plan survived the push: the test push is too weak to show anything";
  }
  sim::Scenario sc = scenario(true, true);
  sim::Simulation sim(sc.setup, std::move(sc.controller));
  const auto& walker = dynamic_cast<const WalkingController&>(sim.controller());
  const auto scored = walk::test::walkScored(sim);
  const WalkingScore& score = *scored;
  const sim::RunResult& r = sim.result();
  ASSERT_EQ(r.status, sim::RunStatus::Completed) << r.message;
  EXPECT_FALSE(r.fell);
  ASSERT_NE(walker.stepAdaptation(), nullptr);
  EXPECT_GT(walker.stepAdaptation()->reanchors(), 0);
  ASSERT_EQ(score.footprints().size(), 4u);

  // The adapted landing: step 3 (index 2), the right foot, beside the left stance foot.
  const AdaptedLanding& a = walker.stepAdaptation()->lastLanding();
  ASSERT_EQ(a.step, 2);
  EXPECT_EQ(a.foot, 0);
  const StepAdaptationConfig limits;  // the defaults the scenario uses
  const Eigen::Vector2d in_stance = Eigen::Rotation2Dd(-a.stance_yaw) * (a.target - a.stance);
  EXPECT_LE(in_stance.norm(), limits.max_step_length + 1e-9);
  EXPECT_LE(in_stance.y(), -limits.min_step_width + 1e-9) << "the right foot crossed the left";
  EXPECT_TRUE(a.in_capture_region);
  // It stepped towards the push (-y) by more than 3 cm, and the
  // robot's true right sole landed there rather than on the plan (ground truth, scoring only).
  EXPECT_LT(a.target.y() - a.planned.y(), -0.03);
  const FootprintError& f = score.footprints()[2];
  EXPECT_EQ(f.foot, 0);
  EXPECT_GT(f.position, 0.03);
  std::printf("adapted step 3: %.1f mm beside the plan (target %.1f mm), reanchors %d\n",
              1e3 * f.position, 1e3 * (a.target - a.planned).norm(),
              walker.stepAdaptation()->reanchors());
}

TEST(WalkingStepAdaptation, RecoversAPushTowardsTheStanceFoot) {
  {
    sim::Scenario sc = scenario(false, true, kStancePush, 6);
    sim::Simulation sim(sc.setup, std::move(sc.controller));
    while (sim.step()) {
    }
    EXPECT_NE(sim.result().status, sim::RunStatus::Completed)
        << "the fixed plan survived the push: the test push is too weak to show anything";
  }
  sim::Scenario sc = scenario(true, true, kStancePush, 6);
  sim::Simulation sim(sc.setup, std::move(sc.controller));
  const auto& walker = dynamic_cast<const WalkingController&>(sim.controller());
  const int right = sim.robot().linkIndex("r_sole"), left = sim.robot().linkIndex("l_sole");
  // The plan as walked is the loaded one moved onto the true initial soles (flat ground, both
  // facing +x): its lateral offset (ground truth, scoring only).
  const double plan_offset =
      0.5 * (sim.robot().linkPose(right).translation().y() +
             sim.robot().linkPose(left).translation().y()) -
      0.5 * (walker.loadedPlan().initial_right.position.y() +
             walker.loadedPlan().initial_left.position.y());
  // The true soles after the landings of step 3 (index 2, the right foot, landing at 4.6 s)
  // and step 4 (index 3, the left foot, at 5.6 s), each read in the double support after it
  // (ground truth, scoring only).
  double right_y = 0.0, left_y = 0.0;
  while (sim.step()) {
    const double t = sim.sensors().time;
    if (t < 4.75) right_y = sim.robot().linkPose(right).translation().y();
    if (t < 5.75) left_y = sim.robot().linkPose(left).translation().y();
  }
  ASSERT_EQ(sim.result().status, sim::RunStatus::Completed) << sim.result().message;
  EXPECT_FALSE(sim.result().fell);
  EXPECT_GT(walker.stepAdaptation()->reanchors(), 0);
  const double planned_right = walker.loadedPlan().steps[2].position.y() + plan_offset;
  const double planned_left = walker.loadedPlan().steps[3].position.y() + plan_offset;
  const StepAdaptationConfig limits;  // the defaults the scenario uses
  // The swing foot stepped towards the push (+y), not across the stance foot ...
  EXPECT_GT(right_y - planned_right, 0.02);
  // ... and the next step inherited that shift (the rest of the plan translated by it) or
  // went wider still.
  EXPECT_GT(left_y - planned_left, right_y - planned_right - 0.01);
  EXPECT_GE(left_y - right_y, limits.min_step_width - 0.01) << "the feet crossed";
  EXPECT_LE(left_y - right_y, limits.max_step_length + 0.01);
  std::printf("stance-side push: right foot %.1f mm, left foot %.1f mm beside the plan\n",
              1e3 * (right_y - planned_right), 1e3 * (left_y - planned_left));
}

TEST(WalkingStepAdaptation, ChangesNothingWithoutAPush) {
  sim::Scenario sc = scenario(true, false);
  sim::Simulation sim(sc.setup, std::move(sc.controller));
  const auto& walker = dynamic_cast<const WalkingController&>(sim.controller());
  const auto scored = walk::test::walkScored(sim);
  const WalkingScore& score = *scored;
  ASSERT_EQ(sim.result().status, sim::RunStatus::Completed) << sim.result().message;
  EXPECT_EQ(walker.stepAdaptation()->reanchors(), 0);
  EXPECT_EQ(walker.stepAdaptation()->advance(), 0.0);
  ASSERT_EQ(score.footprints().size(), 4u);
  for (const FootprintError& fp : score.footprints()) EXPECT_LT(fp.position, 0.01) << fp.step;
}

TEST(WalkingStepAdaptation, UpdateAllocatesNothingWhileAdapting) {
  sim::Scenario sc = scenario(true, true);
  sim::Simulation sim(sc.setup, std::move(sc.controller));
  const auto& walker = dynamic_cast<const WalkingController&>(sim.controller());
  while (sim.sensors().time < 3.95) ASSERT_TRUE(sim.step());
  long allocations = 0;
  {
    walk::test::AllocationCounter counter;
    while (sim.sensors().time < 4.4) ASSERT_TRUE(sim.step());
    allocations = counter.count();
  }
  EXPECT_GT(walker.stepAdaptation()->reanchors(), 0) << "the window did not adapt";
  EXPECT_EQ(allocations, 0);
}

TEST(WalkingStepAdaptation, UpdateAllocatesNothingWhileReplanningATransfer) {
  // A stronger stance-side push (6 N s): the swing and the weight transfer after it are
  // re-planned (the transfer: 4.6 s to 4.8 s).
  const std::string push =
      "disturbances=[{type: push, link: pelvis, point: [0, 0, 0], direction: [0, 1, 0], "
      "magnitude: 60, start: 4.0, duration: 0.1}]";
  sim::Scenario sc = scenario(true, true, push, 6);
  sim::Simulation sim(sc.setup, std::move(sc.controller));
  const auto& walker = dynamic_cast<const WalkingController&>(sim.controller());
  while (sim.sensors().time < 4.55) ASSERT_TRUE(sim.step());
  const int before = walker.stepAdaptation()->reanchors();
  long allocations = 0;
  {
    walk::test::AllocationCounter counter;
    while (sim.sensors().time < 4.8) ASSERT_TRUE(sim.step());
    allocations = counter.count();
  }
  EXPECT_GT(walker.stepAdaptation()->reanchors(), before) << "the window did not adapt";
  EXPECT_EQ(allocations, 0);
}

TEST(WalkingStepAdaptation, BadKeysAreErrorsNamingThem) {
  const auto expectError = [](const std::string& set, const std::string& key) {
    try {
      sim::Scenario sc = sim::loadScenario(kScenario, controllerRegistry(),
                                           &sim::test::shippedPosture, {set});
      sim::Simulation sim(sc.setup, std::move(sc.controller));
      ADD_FAILURE() << "accepted " << set;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  };
  expectError("controller.config.step_adaptation={enabled: true, ankle_fractoin: 0.5}",
              "ankle_fractoin");
  expectError("controller.config.step_adaptation={enabled: true, ankle_fraction: 1.5}",
              "ankle_fraction");
  expectError("controller.config.step_adaptation={enabled: true, com_tolerance: -0.01}",
              "com_tolerance");
  expectError("controller.config.step_adaptation={enabled: true, capture_steps: 9}",
              "capture_steps");
  expectError("controller.config.step_adaptation={enabled: true, min_step_width: 0.5, "
              "max_step_length: 0.3}",
              "min_step_width");
}

}  // namespace
}  // namespace walk::runner
