// Footstep plans with per-step sole heights (Footstep::z) and pitches (Footstep::pitch): 2-D
// plans load unchanged and write neither, heights and pitches round-trip and are checked, the
// schedule carries each landing's pitch to the feet that follow, and both pattern generators carry them: the
// stance soles at their planned heights, the swing apex swing_height above the higher end, and
// the CoM height following the mean support height.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <string>

#include "walk/core/error.hpp"
#include "walk/planners/footstep_plan.hpp"
#include "walk/planners/pattern_generator.hpp"
#include "walk/planners/step_schedule.hpp"

namespace {

const std::string kPlans = std::string(WALK_SOURCE_DIR) + "/planners/plans/";

// The plan written as YAML to the build folder under `name` and loaded back.
walk::FootstepPlan roundTrip(const walk::FootstepPlan& plan, const std::string& name) {
  const std::string path = std::string(WALK_BINARY_DIR) + "/" + name;
  std::ofstream(path) << walk::footstepPlanToYaml(plan);
  return walk::loadFootstepPlan(path);
}

TEST(FootstepHeights, TwoDimensionalPlansHaveZeroHeightsAndWriteNone) {
  const walk::FootstepPlan plan = walk::loadFootstepPlan(kPlans + "default.yaml");
  for (const walk::Footstep& s : plan.steps) EXPECT_EQ(s.z, 0.0);
  EXPECT_EQ(walk::footstepPlanToYaml(plan).find("z:"), std::string::npos);
  for (const walk::Footstep& s : plan.steps) EXPECT_EQ(s.pitch, 0.0);
  EXPECT_EQ(walk::footstepPlanToYaml(plan).find("pitch:"), std::string::npos);
}

TEST(FootstepHeights, RampPlanRoundTripsItsPitchesAndTheScheduleCarriesThem) {
  const walk::FootstepPlan plan = walk::loadFootstepPlan(kPlans + "ramp_up.yaml");
  ASSERT_EQ(plan.steps.size(), 9u);
  // The first step lands on the flat, the others on the 5 degree incline (toe up: -5 degrees),
  // each at the incline's height under its centre: (x - 0.375) tan(5 degrees).
  EXPECT_EQ(plan.steps[0].pitch, 0.0);
  EXPECT_EQ(plan.steps[0].z, 0.0);
  for (std::size_t i = 1; i < plan.steps.size(); ++i) {
    EXPECT_NEAR(plan.steps[i].pitch, -5.0 * M_PI / 180.0, 1e-4) << i;
    EXPECT_NEAR(plan.steps[i].z, (plan.steps[i].position.x() - 0.375) * std::tan(5.0 * M_PI / 180.0),
                1e-6) << i;
  }
  const walk::FootstepPlan again = roundTrip(plan, "test_footstep_pitches.yaml");
  ASSERT_EQ(again.steps.size(), plan.steps.size());
  for (std::size_t i = 0; i < plan.steps.size(); ++i) {
    EXPECT_EQ(again.steps[i].pitch, plan.steps[i].pitch) << i;
  }
  // Each single support lands its swing foot at the step's pitch; the phases after it start
  // with that foot at that pitch, and the other foot keeps its own.
  const walk::StepSchedule schedule(plan);
  double pitch[2] = {0.0, 0.0};
  for (const walk::SchedulePhase& ph : schedule.phases()) {
    EXPECT_EQ(ph.feet[0].pitch, pitch[0]);
    EXPECT_EQ(ph.feet[1].pitch, pitch[1]);
    if (ph.swing >= 0) {
      EXPECT_EQ(ph.landing.pitch, plan.steps[static_cast<std::size_t>(ph.step)].pitch);
      pitch[ph.swing] = ph.landing.pitch;
    }
  }
  EXPECT_EQ(schedule.finalFoot(0).pitch, pitch[0]);
  EXPECT_EQ(schedule.finalFoot(1).pitch, pitch[1]);
  // A pitch beyond +-0.5 rad or non-numeric is an error naming the key.
  walk::FootstepPlan bad = plan;
  bad.steps[2].pitch = 0.6;
  try {
    walk::validate(bad);
    FAIL() << "accepted a pitch of 0.6 rad";
  } catch (const walk::Error& e) {
    EXPECT_NE(std::string(e.what()).find("steps[2].pitch"), std::string::npos) << e.what();
  }
  try {
    walk::loadFootstepPlan(kPlans + "default.yaml", {"steps[1].pitch=steep"});
    FAIL() << "accepted a non-numeric pitch";
  } catch (const walk::Error& e) {
    EXPECT_NE(std::string(e.what()).find("steps[1].pitch"), std::string::npos) << e.what();
  }
}

TEST(FootstepHeights, StairsPlanRoundTripsItsHeights) {
  const walk::FootstepPlan plan = walk::loadFootstepPlan(kPlans + "stairs_up.yaml");
  ASSERT_EQ(plan.steps.size(), 8u);
  for (std::size_t i = 0; i < plan.steps.size(); ++i) {
    EXPECT_NEAR(plan.steps[i].z, 0.05 * static_cast<double>(i / 2 + 1), 1e-12) << i;
  }
  const walk::FootstepPlan again = roundTrip(plan, "test_footstep_heights.yaml");
  ASSERT_EQ(again.steps.size(), plan.steps.size());
  for (std::size_t i = 0; i < plan.steps.size(); ++i) EXPECT_EQ(again.steps[i].z, plan.steps[i].z);
  // An override sets one step's height; a non-numeric height is an error naming the key.
  const walk::FootstepPlan raised =
      walk::loadFootstepPlan(kPlans + "default.yaml", {"steps[2].z=0.03"});
  EXPECT_DOUBLE_EQ(raised.steps[2].z, 0.03);
  EXPECT_EQ(raised.steps[1].z, 0.0);
  try {
    walk::loadFootstepPlan(kPlans + "default.yaml", {"steps[1].z=high"});
    FAIL() << "accepted a non-numeric height";
  } catch (const walk::Error& e) {
    EXPECT_NE(std::string(e.what()).find("steps[1].z"), std::string::npos) << e.what();
  }
  walk::FootstepPlan bad = plan;
  bad.steps[3].z = std::numeric_limits<double>::quiet_NaN();
  try {
    walk::validate(bad);
    FAIL() << "accepted a NaN height";
  } catch (const walk::Error& e) {
    EXPECT_NE(std::string(e.what()).find("steps[3].z"), std::string::npos) << e.what();
  }
}

class EveryGenerator : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryGenerator, PatternCarriesTheHeights) {
  for (const char* name : {"stairs_up.yaml", "stairs_down.yaml"}) {
    const walk::FootstepPlan plan = walk::loadFootstepPlan(kPlans + name);
    const auto generator = walk::makePatternGenerator(GetParam(), plan);
    generator->generate();
    const walk::WalkingPattern& p = generator->pattern();
    const walk::StepSchedule schedule(plan);
    int phase = 0;
    double apex[2] = {-1e9, -1e9};
    double previous_com_z = p.com_position(2, 0);
    const double direction = plan.steps.back().z > 0 ? 1.0 : -1.0;
    for (Eigen::Index k = 0; k < p.size(); ++k) {
      const double t = p.time(k);
      phase = schedule.phaseAt(t, phase);
      const walk::SchedulePhase& ph = schedule.phases()[static_cast<std::size_t>(phase)];
      double support = 0.0;
      for (int foot = 0; foot < 2; ++foot) {
        const double z = p.foot_pose[foot](2, k);
        if (ph.swing == foot) {
          // Never below the lower end, and the apex checked per swing below.
          EXPECT_GE(z, std::min(ph.feet[foot].z, ph.landing.z) - 1e-12) << name << " t " << t;
          apex[foot] = std::max(apex[foot], z);
          const bool end = t + plan.sample_period > ph.start + ph.duration;
          if (end) {
            EXPECT_GE(apex[foot], std::max(ph.feet[foot].z, ph.landing.z) + plan.swing_height - 1e-3)
                << name << " swing ending at " << t;
            apex[foot] = -1e9;
          }
        } else {
          EXPECT_NEAR(z, ph.feet[foot].z, 1e-12) << name << " stance foot at t " << t;
          support += 0.5 * z;
        }
      }
      // The CoM height moves monotonically with the stairs and is com_height above the mean
      // support in double support.
      const double com_z = p.com_position(2, k);
      EXPECT_GE(direction * (com_z - previous_com_z), -1e-12) << name << " t " << t;
      previous_com_z = com_z;
      if (ph.swing < 0) EXPECT_NEAR(com_z, plan.com_height + support, 1e-12) << name << " t " << t;
    }
    const double final_mean = 0.5 * (schedule.finalFoot(0).z + schedule.finalFoot(1).z);
    EXPECT_NEAR(p.com_position(2, p.size() - 1), plan.com_height + final_mean, 1e-12) << name;
    EXPECT_NEAR(std::abs(final_mean), 0.2, 1e-12) << name;
  }
}

INSTANTIATE_TEST_SUITE_P(Planners, EveryGenerator,
                         ::testing::ValuesIn(walk::patternGeneratorNames()));

}  // namespace
