// Footstep plans: the default plan, strict YAML loading with key paths, the schedule, the ZMP
// reference and the swing feet.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

#include "walk/core/config/config.hpp"
#include "walk/core/error.hpp"
#include "walk/planners/foot_trajectory.hpp"
#include "walk/planners/footstep_plan.hpp"
#include "walk/planners/step_schedule.hpp"
#include "walk/planners/zmp_reference.hpp"

namespace {

const std::string kPlans = std::string(WALK_SOURCE_DIR) + "/planners/plans/";

TEST(FootstepPlan, DefaultPlanIsTheSpecifiedOne) {
  const walk::FootstepPlan plan = walk::defaultFootstepPlan();
  ASSERT_EQ(plan.steps.size(), 10u);
  EXPECT_DOUBLE_EQ(plan.timing.single_support, 0.8);
  EXPECT_DOUBLE_EQ(plan.timing.double_support, 0.2);
  EXPECT_DOUBLE_EQ(plan.com_height, 0.8);
  EXPECT_DOUBLE_EQ(plan.sample_period, 0.005);
  EXPECT_EQ(plan.previewSamples(), 320);  // 1.6 s
  EXPECT_NEAR((plan.initial_left.position - plan.initial_right.position).norm(), 0.2, 1e-15);
  for (std::size_t i = 0; i < plan.steps.size(); ++i) {
    const walk::Footstep& s = plan.steps[i];
    EXPECT_NEAR(s.position.x(), 0.2 * static_cast<double>(i + 1), 1e-12) << i;
    EXPECT_NEAR(std::abs(s.position.y()), 0.1, 1e-15) << i;
    EXPECT_EQ(s.foot, i % 2 == 0 ? walk::Foot::Right : walk::Foot::Left);
  }
  EXPECT_NO_THROW(walk::validate(plan));
}

// planners/plans/default.yaml is the built-in default; the YAML text round-trips.
TEST(FootstepPlan, ShippedDefaultFileAndRoundTrip) {
  const walk::FootstepPlan builtin = walk::defaultFootstepPlan();
  const walk::FootstepPlan file = walk::loadFootstepPlan(kPlans + "default.yaml");
  EXPECT_EQ(walk::footstepPlanToYaml(file), walk::footstepPlanToYaml(builtin));
  const walk::FootstepPlan turn = walk::loadFootstepPlan(kPlans + "turn.yaml");
  walk::FootstepPlan again;
  walk::loadConfig(walk::ConfigFile::parse(walk::footstepPlanToYaml(turn)).root(), again);
  EXPECT_EQ(walk::footstepPlanToYaml(again), walk::footstepPlanToYaml(turn));
  ASSERT_EQ(again.steps.size(), turn.steps.size());
  for (std::size_t i = 0; i < turn.steps.size(); ++i) {
    EXPECT_EQ(again.steps[i].position, turn.steps[i].position);  // bit-exact doubles
    EXPECT_EQ(again.steps[i].yaw, turn.steps[i].yaw);
  }
}

TEST(FootstepPlan, OverridesReachEveryParameter) {
  const walk::FootstepPlan p = walk::loadFootstepPlan(
      "", {"timing.single_support=0.7", "com_height=0.75", "steps[2].position=[0.65, -0.1]",
           "weights.qx=[0, 0, 1]", "preview_samples=200", "sole.width=0.1"});
  EXPECT_DOUBLE_EQ(p.timing.single_support, 0.7);
  EXPECT_DOUBLE_EQ(p.com_height, 0.75);
  EXPECT_DOUBLE_EQ(p.steps[2].position.x(), 0.65);
  EXPECT_DOUBLE_EQ(p.weights.qx.z(), 1.0);
  EXPECT_EQ(p.previewSamples(), 200);
  EXPECT_DOUBLE_EQ(p.sole.width, 0.1);
  // And back to seconds over a plan given in samples.
  const walk::FootstepPlan q =
      walk::loadFootstepPlan("", {"preview_samples=200", "preview_horizon=1.0"});
  EXPECT_EQ(q.previewSamples(), 200);  // the later override wins
}

// Each bad plan gives a walk::Error naming the key path (and the value where there is one).
void expectPlanError(const std::vector<std::string>& overrides, const std::string& key,
                     const std::string& detail) {
  try {
    walk::loadFootstepPlan("", overrides);
    ADD_FAILURE() << "no error for " << overrides.back();
  } catch (const walk::Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("'" + key + "'"), std::string::npos) << what;
    EXPECT_NE(what.find(detail), std::string::npos) << what;
  }
}

TEST(FootstepPlan, BadPlansNameTheKey) {
  expectPlanError({"timing.single_support=-0.8"}, "timing.single_support", "> 0");
  expectPlanError({"timing.double_support=0"}, "timing.double_support", "> 0");
  expectPlanError({"timing.final_double_support=0.001"}, "timing.final_double_support",
                  "sample_period");
  expectPlanError({"com_height=.nan"}, "com_height", ".nan");
  expectPlanError({"steps[1].position=[.inf, 0.1]"}, "steps[1].position[0]", "finite");
  expectPlanError({"weights.r=0"}, "weights.r", "> 0");
  expectPlanError({"weights.qx=[0, -1, 0]"}, "weights.qx[1]", ">= 0");
  expectPlanError({"timing.single_suport=0.8"}, "timing.single_suport", "unknown");
  expectPlanError({"steps[4].foot=left"}, "steps[4].foot", "alternate");
  expectPlanError({"steps[4].foot=middle"}, "steps[4].foot", "middle");
  expectPlanError({"steps[2].position=[0.25, 0.05]"}, "steps[2].position", "overlaps");
  expectPlanError({"steps[1].position=[0.4, -0.3]"}, "steps[1].position", "crossed");
  expectPlanError({"initial_feet.left.position=[0.05, -0.05]"}, "initial_feet.left.position",
                  "overlaps");
  expectPlanError({"steps=[]"}, "steps", "at least one step");
  expectPlanError({"sample_period=0"}, "sample_period", "> 0");
  expectPlanError({"preview_horizon=0.001"}, "preview_horizon", "sample_period");
}

TEST(FootstepPlan, MissingKeyAndBothHorizonsAreErrors) {
  const std::string text = walk::footstepPlanToYaml(walk::defaultFootstepPlan());
  const std::size_t at = text.find("swing_height:");
  ASSERT_NE(at, std::string::npos);
  const std::string without = text.substr(0, at) + text.substr(text.find('\n', at) + 1);
  walk::FootstepPlan plan;
  try {
    walk::loadConfig(walk::ConfigFile::parse(without, "plan.yaml").root(), plan);
    ADD_FAILURE() << "no error";
  } catch (const walk::Error& e) {
    EXPECT_NE(std::string(e.what()).find("swing_height"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("plan.yaml"), std::string::npos) << e.what();
  }
  try {
    walk::loadConfig(walk::ConfigFile::parse(text + "preview_samples: 100\n", "p.yaml").root(),
                     plan);
    ADD_FAILURE() << "no error";
  } catch (const walk::Error& e) {
    EXPECT_NE(std::string(e.what()).find("not both"), std::string::npos) << e.what();
  }
  // validate() on a plan built in code names the key too.
  walk::FootstepPlan bad = walk::defaultFootstepPlan();
  bad.timing.double_support = -0.2;
  try {
    walk::validate(bad);
    ADD_FAILURE() << "no error";
  } catch (const walk::Error& e) {
    EXPECT_NE(std::string(e.what()).find("timing.double_support"), std::string::npos);
  }
}

// The schedule: phase sequence and durations, ZMP at the stance foot in single support,
// linear hand-over in double support, continuous at every phase boundary.
TEST(StepSchedule, PhasesAndZmpReference) {
  const walk::FootstepPlan plan = walk::defaultFootstepPlan();
  const walk::StepSchedule schedule(plan);
  const auto& phases = schedule.phases();
  ASSERT_EQ(phases.size(), 2 * plan.steps.size() + 3);
  EXPECT_NEAR(schedule.duration(), plan.duration(), 1e-12);
  EXPECT_NEAR(schedule.duration(), 1.6 + 10 * 1.0 + 0.2 + 2.0, 1e-12);
  for (std::size_t i = 0; i + 1 < phases.size(); ++i) {
    EXPECT_NEAR(phases[i].start + phases[i].duration, phases[i + 1].start, 1e-12);
    // Continuity of the reference across the boundary.
    EXPECT_LT((phases[i].zmp_end - phases[i + 1].zmp_start).norm(), 1e-15) << i;
  }
  const Eigen::Vector2d centre = 0.5 * (plan.initial_left.position + plan.initial_right.position);
  EXPECT_LT((phases.front().zmp_start - centre).norm(), 1e-15);
  for (std::size_t s = 0; s < plan.steps.size(); ++s) {
    const walk::SchedulePhase& single = phases[2 + 2 * s];
    const walk::SchedulePhase& transfer = phases[1 + 2 * s];
    ASSERT_GE(single.swing, 0);
    EXPECT_EQ(single.swing, static_cast<int>(plan.steps[s].foot));
    const int stance = 1 - single.swing;
    EXPECT_EQ(single.support, stance == 0 ? walk::SupportPhase::Right : walk::SupportPhase::Left);
    // ZMP at the stance-foot centre through the single support.
    for (double f : {0.0, 0.3, 1.0}) {
      const Eigen::Vector2d p = walk::zmpReferenceAt(single, single.start + f * single.duration);
      EXPECT_LT((p - single.feet[stance].position).norm(), 1e-15);
    }
    // Linear in double support: the midpoint of the transfer is the mean of its ends.
    EXPECT_EQ(transfer.support, walk::SupportPhase::Double);
    const Eigen::Vector2d mid =
        walk::zmpReferenceAt(transfer, transfer.start + 0.5 * transfer.duration);
    EXPECT_LT((mid - 0.5 * (transfer.zmp_start + transfer.zmp_end)).norm(), 1e-15);
  }
  const Eigen::Vector2d final_centre =
      0.5 * (schedule.finalFoot(0).position + schedule.finalFoot(1).position);
  EXPECT_LT((phases.back().zmp_end - final_centre).norm(), 1e-15);
  // Sampled reference and support agree with the phases.
  const int n = schedule.sampleCount(plan.sample_period);
  Eigen::Matrix2Xd zmp(2, n);
  std::vector<walk::SupportPhase> support(static_cast<std::size_t>(n));
  walk::sampleZmpReference(schedule, plan.sample_period, zmp, support.data());
  int singles = 0;
  for (int k = 1; k < n; ++k) {
    singles += support[k] != support[k - 1] && support[k] != walk::SupportPhase::Double;
  }
  EXPECT_EQ(singles, 10);
  EXPECT_LT((zmp.col(n - 1) - final_centre).norm(), 1e-15);
}

// Swing feet: lift-off and touch-down at the footsteps with zero velocity, the apex height,
// yaw blended over the shortest angle; support feet do not move.
TEST(FootTrajectories, SwingFeet) {
  walk::FootstepPlan plan = walk::defaultFootstepPlan();
  plan.steps[0].yaw = 0.3;
  plan.steps[1].yaw = -0.2;
  const walk::StepSchedule schedule(plan);
  const walk::FootTrajectories feet(schedule, plan.swing_height);
  const auto& phases = schedule.phases();
  for (std::size_t i = 0; i < phases.size(); ++i) {
    const walk::SchedulePhase& p = phases[i];
    const int idx = static_cast<int>(i);
    for (int foot = 0; foot < 2; ++foot) {
      const walk::FootState a = feet.evaluate(foot, idx, p.start);
      const walk::FootState b = feet.evaluate(foot, idx, p.start + p.duration);
      EXPECT_LT((a.position.head<2>() - p.feet[foot].position).norm(), 1e-12);
      EXPECT_NEAR(a.yaw, p.feet[foot].yaw, 1e-12);
      EXPECT_LT(a.velocity.norm() + b.velocity.norm(), 1e-12);
      EXPECT_LT(std::abs(a.yaw_rate) + std::abs(b.yaw_rate), 1e-12);
      if (foot == p.swing) {
        EXPECT_LT((b.position.head<2>() - p.landing.position).norm(), 1e-12);
        EXPECT_NEAR(b.yaw, p.landing.yaw, 1e-12);
        const walk::FootState apex = feet.evaluate(foot, idx, p.start + 0.5 * p.duration);
        EXPECT_NEAR(apex.position.z(), plan.swing_height, 1e-12);
        EXPECT_NEAR(apex.yaw, 0.5 * (p.feet[foot].yaw + p.landing.yaw), 1e-12);
        // Velocity is the derivative of the position (central difference).
        const double t = p.start + 0.3 * p.duration, h = 1e-6;
        const walk::FootState m = feet.evaluate(foot, idx, t - h);
        const walk::FootState q = feet.evaluate(foot, idx, t + h);
        const walk::FootState c = feet.evaluate(foot, idx, t);
        EXPECT_LT(((q.position - m.position) / (2 * h) - c.velocity).norm(), 1e-6);
        EXPECT_NEAR((q.yaw - m.yaw) / (2 * h), c.yaw_rate, 1e-6);
      } else {
        EXPECT_LT((b.position - a.position).norm(), 1e-15);
        EXPECT_EQ(b.position.z(), 0.0);
      }
    }
  }
  // The shortest angle: from 0.1 rad to 0.1 - 6 rad the foot turns by 2 pi - 6, not by -6.
  walk::FootstepPlan wrap = walk::straightFootstepPlan(1, 0.2, 0.2);
  wrap.initial_right.yaw = 0.1;
  wrap.steps[0].yaw = 0.1 - 6.0;
  const walk::StepSchedule ws(wrap);
  const walk::FootTrajectories wf(ws, wrap.swing_height);
  const walk::SchedulePhase& single = ws.phases()[2];
  const double mid = wf.evaluate(0, 2, single.start + 0.5 * single.duration).yaw;
  EXPECT_NEAR(mid, 0.1 + 0.5 * (2 * M_PI - 6.0), 1e-12);
  // The landing yaw is unwrapped: the swing ends where the next phase's stance starts (no 2 pi
  // jump), and it is the plan's yaw up to a multiple of 2 pi.
  const double end = wf.evaluate(0, 2, single.start + single.duration).yaw;
  EXPECT_NEAR(end, single.landing.yaw, 1e-12);
  EXPECT_NEAR(end, wf.evaluate(0, 3, ws.phases()[3].start).yaw, 1e-12);
  EXPECT_NEAR(std::remainder(single.landing.yaw - wrap.steps[0].yaw, 2 * M_PI), 0.0, 1e-12);
}

TEST(FootTrajectories, YawIsContinuousWhenTurningInPlaceThroughPi) {
  // Turning in place by 0.6 rad per pair of steps through +-pi, with the plan's yaws given in
  // (-pi, pi]:
  // the sampled foot yaws change smoothly (no 2 pi jump) and always equal the plan's modulo
  // 2 pi at the landings.
  walk::FootstepPlan plan = walk::straightFootstepPlan(12, 0.0, 0.2);
  for (std::size_t i = 0; i < plan.steps.size(); ++i) {
    const double yaw = 0.6 * static_cast<double>(i / 2 + 1);
    const double side = plan.steps[i].foot == walk::Foot::Right ? -0.1 : 0.1;
    plan.steps[i].position = Eigen::Vector2d(-side * std::sin(yaw), side * std::cos(yaw));
    plan.steps[i].yaw = std::remainder(yaw, 2 * M_PI);
  }
  const walk::StepSchedule schedule(plan);
  const walk::FootTrajectories feet(schedule, plan.swing_height);
  double previous[2] = {0.0, 0.0};
  int phase = 0;
  for (int k = 0; k < schedule.sampleCount(plan.sample_period); ++k) {
    const double t = k * plan.sample_period;
    phase = schedule.phaseAt(t, phase);
    for (int foot = 0; foot < 2; ++foot) {
      const double yaw = feet.evaluate(foot, phase, t).yaw;
      if (k > 0) EXPECT_LT(std::abs(yaw - previous[foot]), 0.05) << "t " << t << " foot " << foot;
      previous[foot] = yaw;
    }
  }
  EXPECT_GT(previous[0], M_PI);  // turned past pi without wrapping
  for (const auto& p : schedule.phases()) {
    if (p.swing < 0) continue;
    EXPECT_NEAR(std::remainder(p.landing.yaw - plan.steps[static_cast<std::size_t>(p.step)].yaw,
                               2 * M_PI),
                0.0, 1e-12);
  }
}

}  // namespace
