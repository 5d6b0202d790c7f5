// Foothold re-anchoring and stance anchoring of the `walking` controller (touchdown.foothold,
// stance_anchor; walking_controller.hpp), scored from the simulator's ground truth: 5 steps of
// 0.3 m in 0.8 s (planners/plans/long_steps.yaml). The servos land each swing foot a few
// millimetres off its target relative to the stance foot; with the footholds measured at
// touch-down that error is the step's own, and every landing stays within a few millimetres
// of the plan. With both off, the commanded feet keep the error and it adds up from step to
// step: the landings drift away from the plan. The keys load strictly.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "runner/walking_test_support.hpp"
#include "sim/sim_test_support.hpp"
#include "support/error_of.hpp"
#include "walk/runner/controllers.hpp"
#include "walk/runner/walking_score.hpp"
#include "walk/sim/scenario.hpp"
#include "walk/sim/simulation.hpp"

namespace walk::runner {
namespace {

const std::string kScenario = std::string(WALK_SOURCE_DIR) + "/sim/scenarios/biped_walk.yaml";

// 5 steps: 1.6 s initial double support, 5 x 0.8 s, 2 s final double support.
constexpr int kSteps = 5;
constexpr double kDuration = 1.6 + kSteps * 0.8 + 2.0;

struct Walk {
  std::vector<double> landing;  ///< position error of each footprint [m]
  double final_com = 0.0;       ///< final CoM from the final feet's midpoint [m]
};

Walk walk(bool anchored) {
  std::vector<std::string> overrides = {"controller.config.plan=planners/plans/long_steps.yaml",
                                        "controller.config.steps=" + std::to_string(kSteps),
                                        "duration=" + std::to_string(kDuration), "log.rate=10"};
  if (!anchored) {
    overrides.push_back("controller.config.touchdown.foothold=false");
    overrides.push_back("controller.config.stance_anchor=false");
  }
  sim::Scenario sc =
      sim::loadScenario(kScenario, controllerRegistry(), &sim::test::shippedPosture, overrides);
  sim::Simulation sim(sc.setup, std::move(sc.controller));
  const auto scored = walk::test::walkScored(sim);
  EXPECT_TRUE(walk::test::walkedAllSteps(sim, *scored, kSteps));
  Walk w;
  for (const FootprintError& f : scored->footprints()) w.landing.push_back(f.position);
  w.final_com = scored->finalComError(sim.groundTruth().com);
  return w;
}

TEST(WalkingFootholds, LongStepsLandOnThePlanAndDriftWithoutTheAnchors) {
  const Walk on = walk(true), off = walk(false);
  ASSERT_EQ(on.landing.size(), static_cast<std::size_t>(kSteps));
  ASSERT_EQ(off.landing.size(), static_cast<std::size_t>(kSteps));
  for (int k = 0; k < kSteps; ++k) {
    std::printf("step %d: landing error %.2f mm anchored, %.2f mm not\n", k, 1e3 * on.landing[k],
                1e3 * off.landing[k]);
    EXPECT_LT(on.landing[static_cast<std::size_t>(k)], 0.004) << "step " << k;
  }
  std::printf("final CoM: %.2f mm anchored, %.2f mm not\n", 1e3 * on.final_com, 1e3 * off.final_com);
  EXPECT_LT(on.final_com, 0.005);
  // Without the anchors the error grows by millimetres a step.
  EXPECT_GT(off.landing.back() - off.landing.front(), 0.005);
}

// The keys load strictly: booleans, a blend time in [0, 1] s, errors naming the key.
TEST(WalkingFootholds, KeysAreCheckedNamingThem) {
  const auto load = [](const std::string& override) {
    return sim::loadScenario(kScenario, controllerRegistry(), &sim::test::shippedPosture,
                             {override});
  };
  EXPECT_NO_THROW(load("controller.config.touchdown={foothold: false, foothold_blend: 0.0}"));
  EXPECT_NO_THROW(load("controller.config.stance_anchor=false"));
  EXPECT_NO_THROW(load("controller.config.tilt_compensation=false"));
  for (const std::string& bad :
       {std::string("controller.config.touchdown.foothold_blend=2"),
        std::string("controller.config.touchdown.foothold_blend=-0.1"),
        std::string("controller.config.touchdown.foothold=maybe"),
        std::string("controller.config.stance_anchor=3"),
        std::string("controller.config.tilt_compensation=[1]")}) {
    const std::string key = bad.substr(std::string("controller.config.").size(),
                                       bad.find('=') - std::string("controller.config.").size());
    const std::string leaf = key.substr(key.rfind('.') + 1);
    EXPECT_CONTAINS(walk::test::errorOf([&] { load(bad); }), leaf) << bad;
  }
}

}  // namespace
}  // namespace walk::runner
