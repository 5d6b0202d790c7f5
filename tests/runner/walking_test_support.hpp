#pragma once
// Runs a `walking` simulation to its end while scoring the walk from the ground truth: the
// controller's plan anchored on the true initial soles (r_sole, l_sole), every footprint
// measured from the true sole poses after each step (walking_score.hpp).
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "walk/runner/walking_controller.hpp"
#include "walk/runner/walking_score.hpp"
#include "walk/sim/simulation.hpp"

namespace walk::test {

inline std::unique_ptr<runner::WalkingScore> walkScored(sim::Simulation& sim) {
  const int right = sim.robot().linkIndex("r_sole"), left = sim.robot().linkIndex("l_sole");
  const auto& walker = dynamic_cast<const runner::WalkingController&>(sim.controller());
  auto score = std::make_unique<runner::WalkingScore>(
      walker.loadedPlan(), sim.robot().linkPose(right), sim.robot().linkPose(left));
  const double t0 = sim.sensors().time;
  while (sim.step()) {
    score->observe(sim.world().time() - t0, sim.robot().linkPose(right), sim.robot().linkPose(left));
  }
  return score;
}

// The run completed without a fall and every one of `steps` footprints was measured.
inline ::testing::AssertionResult walkedAllSteps(const sim::Simulation& sim,
                                                 const runner::WalkingScore& score,
                                                 std::size_t steps) {
  const sim::RunResult& r = sim.result();
  if (r.status != sim::RunStatus::Completed) {
    return ::testing::AssertionFailure() << "the run did not complete: " << r.message;
  }
  if (r.fell) return ::testing::AssertionFailure() << "the robot fell";
  if (score.footprints().size() != steps) {
    return ::testing::AssertionFailure() << score.footprints().size() << " of " << steps
                                         << " footprints measured";
  }
  return ::testing::AssertionSuccess();
}

// Prints every footprint's landing error (`label` step N (foot): ...) and expects each within
// the flat-ground goals of issue 12: 1 cm in position, 2 degrees in yaw.
inline void expectLandingsWithinGoals(const runner::WalkingScore& score, const std::string& label) {
  for (const runner::FootprintError& f : score.footprints()) {
    std::printf("%s step %d (%s): landing error %.2f mm, yaw %.3f deg\n", label.c_str(), f.step,
                f.foot == 0 ? "right" : "left", 1e3 * f.position, f.yaw * 180.0 / M_PI);
    EXPECT_LT(f.position, 0.01) << label << " step " << f.step;
    EXPECT_LT(f.yaw, 2.0 * M_PI / 180.0) << label << " step " << f.step;
  }
}

}  // namespace walk::test
