// Gaits and the gait scheduler: stance fractions, contact tables, phases, transitions, YAML.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include <walk/core/error.hpp>
#include <walk/planners/gait.hpp>
#include <walk/planners/gait_scheduler.hpp>

namespace {

using walk::Gait;
using walk::GaitScheduler;

TEST(Gait, NamedGaitTablesHaveTheStanceFractionsTheirDurationsImply) {
  for (const auto& name : walk::namedGaitNames()) {
    const Gait g = walk::namedGait(name);
    GaitScheduler sched(g);
    // One full cycle at the segment resolution and at a finer, non-commensurate resolution.
    for (int refine : {1, 7}) {
      const int steps = g.segments * refine;
      walk::ContactTable table(4, steps);
      sched.contactTable(g.segment_duration / refine, table);
      for (int leg = 0; leg < 4; ++leg) {
        const double fraction = table.row(leg).cast<double>().sum() / steps;
        EXPECT_NEAR(fraction, double(g.durations[leg]) / g.segments, 1e-12)
            << name << " leg " << leg << " refine " << refine;
      }
    }
  }
}

TEST(Gait, TrotPairsDiagonalLegs) {
  const Gait g = walk::namedGait("trot");
  GaitScheduler sched(g);
  walk::ContactTable table(4, 20);
  sched.contactTable(g.segment_duration, table);
  for (int k = 0; k < 20; ++k) {
    EXPECT_EQ(table(0, k), table(3, k));      // FR with HL
    EXPECT_EQ(table(1, k), table(2, k));      // FL with HR
    EXPECT_NE(table(0, k), table(1, k));      // pairs alternate
    EXPECT_EQ(table(0, k), (k % 10) < 5 ? 1 : 0);
  }
}

TEST(GaitScheduler, PhasesAndRemainingTimes) {
  const Gait g = walk::namedGait("trot", 0.03);  // period 0.3 s, stance 0.15 s per leg
  GaitScheduler sched(g);
  sched.advance(0.06);  // 2 segments in
  EXPECT_TRUE(sched.inStance(0));
  EXPECT_NEAR(sched.stancePhase(0), 0.4, 1e-12);
  EXPECT_NEAR(sched.remainingStance(0), 0.09, 1e-12);
  EXPECT_FALSE(sched.inStance(1));  // FL swings in the first half
  EXPECT_NEAR(sched.swingPhase(1), 0.4, 1e-12);
  EXPECT_NEAR(sched.remainingSwing(1), 0.09, 1e-12);
  EXPECT_EQ(sched.remainingSwing(0), 0.0);
  // Stance plus swing time add up to the period along the cycle.
  for (int i = 0; i < 50; ++i) {
    sched.advance(0.0071);
    for (int leg = 0; leg < 4; ++leg) {
      const double left = sched.remainingStance(leg) + sched.remainingSwing(leg);
      const double phase = sched.inStance(leg) ? sched.stancePhase(leg) : sched.swingPhase(leg);
      const double whole = sched.inStance(leg) ? g.stanceTime(leg) : g.swingTime(leg);
      EXPECT_NEAR(left, (1.0 - phase) * whole, 1e-9);
    }
  }
}

TEST(GaitScheduler, TransitionHappensAtTheCycleBoundary) {
  const Gait trot = walk::namedGait("trot");
  const Gait stand = walk::namedGait("stand");
  GaitScheduler sched(trot);
  sched.advance(0.09);
  sched.requestGait(stand);
  EXPECT_TRUE(sched.transitionPending());
  EXPECT_EQ(sched.gait().name, "trot");
  // The horizon table already shows the new gait from the boundary at 0.3 s (7 steps ahead).
  walk::ContactTable table(4, 12);
  sched.contactTable(0.03, table);
  for (int k = 7; k < 12; ++k) EXPECT_EQ(table.col(k).sum(), 4) << k;
  EXPECT_EQ(table.col(6).sum(), 2);
  sched.advance(0.2);
  EXPECT_EQ(sched.gait().name, "trot");
  sched.advance(0.02);  // crosses 0.3 s
  EXPECT_EQ(sched.gait().name, "stand");
  EXPECT_FALSE(sched.transitionPending());
  EXPECT_NEAR(sched.cycleTime(), 0.01, 1e-12);
  for (int leg = 0; leg < 4; ++leg) EXPECT_TRUE(sched.inStance(leg));
}

TEST(Gait, ShippedYamlGaitsMatchTheNamedTables) {
  for (const auto& name : walk::namedGaitNames()) {
    const Gait y = walk::loadGait(std::string(WALK_SOURCE_DIR) + "/planners/gaits/" + name + ".yaml");
    const Gait n = walk::namedGait(name, y.segment_duration);
    EXPECT_EQ(y.name, name);
    EXPECT_EQ(y.segments, n.segments);
    EXPECT_EQ(y.offsets, n.offsets) << name;
    EXPECT_EQ(y.durations, n.durations) << name;
  }
}

std::string writeTemp(const std::string& name, const std::string& text) {
  const std::string path = std::string(WALK_BINARY_DIR) + "/" + name;
  std::ofstream(path) << text;
  return path;
}

TEST(Gait, YamlErrorsNameTheKey) {
  const std::string unknown = writeTemp("gait_unknown.yaml",
      "name: x\nsegments: 10\nsegment_duration: 0.03\noffsets: [0,0,0,0]\n"
      "durations: [5,5,5,5]\nspeed: 1\n");
  const std::string missing = writeTemp("gait_missing.yaml",
      "name: x\nsegments: 10\noffsets: [0,0,0,0]\ndurations: [5,5,5,5]\n");
  const std::string bad = writeTemp("gait_bad.yaml",
      "name: x\nsegments: 10\nsegment_duration: 0.03\noffsets: [0,0,12,0]\n"
      "durations: [5,5,5,5]\n");
  auto message = [](const std::string& file) {
    try {
      walk::loadGait(file);
    } catch (const walk::Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message(unknown).find("speed"), std::string::npos);
  EXPECT_NE(message(missing).find("segment_duration"), std::string::npos);
  EXPECT_NE(message(bad).find("offsets[2]"), std::string::npos);
  EXPECT_THROW(walk::namedGait("moonwalk"), walk::Error);
}

}  // namespace
