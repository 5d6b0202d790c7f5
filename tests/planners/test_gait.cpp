// Gaits and the gait scheduler: stance fractions, contact tables, phases, transitions, YAML.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include <walk/core/config/config.hpp>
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

std::string loadMessage(const std::string& file) {
  try {
    walk::loadGait(file);
  } catch (const walk::Error& e) {
    return std::string(e.what());
  }
  return std::string();
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(Gait, YamlErrorsNameFileLineAndKey) {
  const std::string unknown = writeTemp("gait_unknown.yaml",
      "name: x\nsegments: 10\nsegment_duration: 0.03\noffsets: [0,0,0,0]\n"
      "durations: [5,5,5,5]\nspeed: 1\n");
  const std::string missing = writeTemp("gait_missing.yaml",
      "name: x\nsegments: 10\noffsets: [0,0,0,0]\ndurations: [5,5,5,5]\n");
  const std::string bad = writeTemp("gait_bad.yaml",
      "name: x\nsegments: 10\nsegment_duration: 0.03\noffsets: [0,0,12,0]\n"
      "durations: [5,5,5,5]\n");
  // Unknown key: named with its line (6) and column (1), and the keys accepted there.
  const std::string u = loadMessage(unknown);
  EXPECT_TRUE(contains(u, unknown + ":6:1")) << u;
  EXPECT_TRUE(contains(u, "'speed'")) << u;
  EXPECT_TRUE(contains(u, "segment_duration")) << u;
  // Missing key: named, with what it expects.
  const std::string m = loadMessage(missing);
  EXPECT_TRUE(contains(m, missing + ":")) << m;
  EXPECT_TRUE(contains(m, "missing required key 'segment_duration'")) << m;
  EXPECT_TRUE(contains(m, "> 0")) << m;
  // Out-of-range element: full key path, position of the element (line 4, column 15), the
  // range implied by segments = 10 and the value found.
  const std::string b = loadMessage(bad);
  EXPECT_TRUE(contains(b, bad + ":4:15")) << b;
  EXPECT_TRUE(contains(b, "key 'offsets[2]'")) << b;
  EXPECT_TRUE(contains(b, "[0, 9]")) << b;
  EXPECT_TRUE(contains(b, "got 12")) << b;
  // A file that does not exist: named.
  const std::string absent = std::string(WALK_BINARY_DIR) + "/no_such_gait.yaml";
  EXPECT_TRUE(contains(loadMessage(absent), absent)) << loadMessage(absent);
  EXPECT_THROW(walk::namedGait("moonwalk"), walk::Error);
}

TEST(Gait, YamlRejectsEveryBadValueNamingItsKey) {
  const std::string ok_head = "name: x\nsegments: 10\nsegment_duration: 0.03\n";
  struct Case {
    std::string text;
    std::string key;  // the key path the message must name
    std::string got;  // what the message must report as found
  };
  const std::vector<Case> cases = {
      {ok_head + "offsets: [0,0,0]\ndurations: [5,5,5,5]\n", "key 'offsets'", "3 elements"},
      {ok_head + "offsets: 0\ndurations: [5,5,5,5]\n", "key 'offsets'", "got"},
      {ok_head + "offsets: [0,0,-1,0]\ndurations: [5,5,5,5]\n", "key 'offsets[2]'", "-1"},
      {ok_head + "offsets: [0,0,0,0]\ndurations: [5,5.5,5,5]\n", "key 'durations[1]'", "5.5"},
      {ok_head + "offsets: [0,0,0,0]\ndurations: [5,5,5,11]\n", "key 'durations[3]'", "11"},
      {ok_head + "offsets: [0,0,0,0]\n", "'durations'", "4 integers"},
      {"name: x\nsegments: 0\nsegment_duration: 0.03\noffsets: [0,0,0,0]\n"
       "durations: [0,0,0,0]\n", "key 'segments'", "got 0"},
      {"name: x\nsegments: 10\nsegment_duration: -0.03\noffsets: [0,0,0,0]\n"
       "durations: [5,5,5,5]\n", "key 'segment_duration'", "-0.03"},
      {"name: x\nsegments: 10\nsegment_duration: .nan\noffsets: [0,0,0,0]\n"
       "durations: [5,5,5,5]\n", "key 'segment_duration'", "nan"},
      {"name: [x]\nsegments: 10\nsegment_duration: 0.03\noffsets: [0,0,0,0]\n"
       "durations: [5,5,5,5]\n", "key 'name'", "a list"},
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const std::string file = writeTemp("gait_case_" + std::to_string(i) + ".yaml", cases[i].text);
    const std::string msg = loadMessage(file);
    EXPECT_TRUE(contains(msg, file + ":")) << i << ": " << msg;
    EXPECT_TRUE(contains(msg, cases[i].key)) << i << ": " << msg;
    EXPECT_TRUE(contains(msg, cases[i].got)) << i << ": " << msg;
  }
}

TEST(Gait, SavedYamlLoadsBackToTheSameGait) {
  // A segment duration with no short decimal form: the writer must keep every bit.
  for (const auto& name : walk::namedGaitNames()) {
    const Gait g = walk::namedGait(name, 1.0 / 30.0);
    const walk::ConfigFile file = walk::ConfigFile::parse(walk::configToYaml(g), name);
    Gait back;
    walk::loadConfig(file.root(), back);
    EXPECT_EQ(back.name, g.name);
    EXPECT_EQ(back.segments, g.segments);
    EXPECT_EQ(back.segment_duration, g.segment_duration) << name;
    EXPECT_EQ(back.offsets, g.offsets) << name;
    EXPECT_EQ(back.durations, g.durations) << name;
  }
}

}  // namespace
