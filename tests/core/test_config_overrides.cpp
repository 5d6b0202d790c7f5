// Command-line overrides "key.path=value" applied to a loaded configuration document.
#include <gtest/gtest.h>

#include <string>

#include "support/error_of.hpp"
#include "walk/core/config/config.hpp"
#include "walk/core/error.hpp"

namespace {

using walk::ConfigFile;
using walk::ConfigNode;
using walk::test::errorOf;

struct Step {
  double time = 0.0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
};
void load(const ConfigNode& n, Step& s) {
  n.required("time", s.time);
  n.required("position", s.position);
}

struct Solver {
  int max_iter = 100;
  double tolerance = 1e-8;
};
void load(const ConfigNode& n, Solver& s) {
  n.optional("max_iter", s.max_iter);
  n.optional("tolerance", s.tolerance);
}

struct Plan {
  double step_time = 0.8;
  double com_height = 0.814;
  std::vector<Step> steps;
  Solver solver;
};
void load(const ConfigNode& n, Plan& p) {
  n.optional("step_time", p.step_time);
  n.optional("com_height", p.com_height);
  n.required("steps", p.steps);
  n.optional("solver", p.solver);
}

const char* kText = R"(step_time: 0.8
steps:
  - {time: 0.0, position: [0, -0.1, 0]}
  - {time: 0.8, position: [0.2, 0.1, 0]}
  - {time: 1.6, position: [0.4, -0.1, 0]}
)";

Plan loadWith(const std::vector<std::string>& overrides) {
  ConfigFile f = ConfigFile::parse(kText, "plan.yaml");
  f.applyOverrides(overrides);
  Plan p;
  walk::loadConfig(f.root(), p);
  return p;
}

TEST(ConfigOverrides, ReplaceScalarsListsAndListElements) {
  const Plan base = loadWith({});
  const Plan p = loadWith({"step_time=0.65", "steps[1].position=[0.25, 0.12, 0.01]",
                           "steps[2].time = 1.7", "com_height=7.5e-1"});
  EXPECT_EQ(p.step_time, 0.65);
  EXPECT_EQ(p.com_height, 0.75);
  EXPECT_EQ(p.steps[1].position, Eigen::Vector3d(0.25, 0.12, 0.01));
  EXPECT_EQ(p.steps[2].time, 1.7);
  // Everything not overridden is as in the file.
  EXPECT_EQ(p.steps[0].position, base.steps[0].position);
  EXPECT_EQ(p.steps[1].time, base.steps[1].time);
  EXPECT_EQ(p.steps[2].position, base.steps[2].position);
}

TEST(ConfigOverrides, SetKeysTheFileLeavesAtTheirDefault) {
  // "solver" is absent from the file: the override creates the nested map.
  const Plan p = loadWith({"solver.max_iter=7"});
  EXPECT_EQ(p.solver.max_iter, 7);
  EXPECT_EQ(p.solver.tolerance, 1e-8);
  const Plan q = loadWith({"solver={max_iter: 3, tolerance: 1e-6}"});
  EXPECT_EQ(q.solver.max_iter, 3);
  EXPECT_EQ(q.solver.tolerance, 1e-6);
  // Later overrides win.
  EXPECT_EQ(loadWith({"step_time=1", "step_time=2"}).step_time, 2.0);
  // Replace the whole list.
  const Plan r = loadWith({"steps=[{time: 0, position: [1, 2, 3]}]"});
  ASSERT_EQ(r.steps.size(), 1u);
  EXPECT_EQ(r.steps[0].position, Eigen::Vector3d(1, 2, 3));
}

TEST(ConfigOverrides, UnknownKeysAreRejectedNamingTheOverride) {
  std::string msg = errorOf([] { loadWith({"step_tim=0.5"}); });
  EXPECT_CONTAINS(msg, "command-line override 'step_tim=0.5': unknown key 'step_tim'");
  EXPECT_CONTAINS(msg, "did you mean 'step_time'");
  msg = errorOf([] { loadWith({"steps[0].positon=[0, 0, 0]"}); });
  EXPECT_CONTAINS(msg, "unknown key 'steps[0].positon'");
  msg = errorOf([] { loadWith({"solver.max_iterations=5"}); });
  EXPECT_CONTAINS(msg, "unknown key 'solver.max_iterations'");
}

TEST(ConfigOverrides, WrongValuesAreReportedAgainstTheOverride) {
  std::string msg = errorOf([] { loadWith({"step_time=fast"}); });
  EXPECT_CONTAINS(msg, "command-line override 'step_time=fast': key 'step_time': "
                       "expected a finite number, got 'fast'");
  msg = errorOf([] { loadWith({"steps[0].position=[1, 2]"}); });
  EXPECT_CONTAINS(msg, "key 'steps[0].position': expected a list of 3 finite numbers");
  msg = errorOf([] { loadWith({"step_time=.nan"}); });
  EXPECT_CONTAINS(msg, "got .nan");
}

TEST(ConfigOverrides, BadAssignmentsAndPaths) {
  ConfigFile f = ConfigFile::parse(kText, "plan.yaml");
  std::string msg = errorOf([&] { f.applyOverride("step_time"); });
  EXPECT_CONTAINS(msg, "command-line override 'step_time': expected key.path=value");
  msg = errorOf([&] { f.applyOverride("step_time="); });
  EXPECT_CONTAINS(msg, "empty value");
  msg = errorOf([&] { f.applyOverride("=3"); });
  EXPECT_CONTAINS(msg, "bad key path");
  msg = errorOf([&] { f.applyOverride("a..b=3"); });
  EXPECT_CONTAINS(msg, "bad key path 'a..b'");
  msg = errorOf([&] { f.applyOverride("steps[x]=3"); });
  EXPECT_CONTAINS(msg, "list index 'x'");
  msg = errorOf([&] { f.applyOverride("steps[5].time=3"); });
  EXPECT_CONTAINS(msg, "index 5 out of range, 'steps' has 3 elements");
  msg = errorOf([&] { f.applyOverride("step_time.x=3"); });
  EXPECT_CONTAINS(msg, "'step_time' is a scalar ('0.8'), not a map");
  msg = errorOf([&] { f.applyOverride("steps.time=3"); });
  EXPECT_CONTAINS(msg, "'steps' is a list, not a map");
  msg = errorOf([&] { f.applyOverride("step_time[0]=3"); });
  EXPECT_CONTAINS(msg, "not a list");
  msg = errorOf([&] { f.applyOverride("step_time=[1, 2"); });
  EXPECT_CONTAINS(msg, "command-line override 'step_time=[1, 2': ");
  EXPECT_CONTAINS(msg, "malformed YAML");
  // Nothing above changed the document.
  Plan p;
  walk::loadConfig(f.root(), p);
  EXPECT_EQ(p.step_time, 0.8);
}

TEST(ConfigOverrides, DumpShowsTheOverriddenDocument) {
  ConfigFile f = ConfigFile::parse(kText, "plan.yaml");
  f.applyOverrides({"steps[1].time=0.9", "solver.max_iter=4"});
  const ConfigFile dumped = ConfigFile::parse(f.toYaml(), "dump.yaml");
  Plan p;
  walk::loadConfig(dumped.root(), p);
  EXPECT_EQ(p.steps[1].time, 0.9);
  EXPECT_EQ(p.solver.max_iter, 4);
}

TEST(ConfigOverrides, RecognisesOverrideArguments) {
  EXPECT_TRUE(ConfigFile::isOverride("step_time=0.7"));
  EXPECT_TRUE(ConfigFile::isOverride("plan.steps[3].position=[0, 1, 2]"));
  EXPECT_TRUE(ConfigFile::isOverride("name=a=b"));
  EXPECT_FALSE(ConfigFile::isOverride("--plan=file.yaml"));
  EXPECT_FALSE(ConfigFile::isOverride("plan.yaml"));
  EXPECT_FALSE(ConfigFile::isOverride("=3"));
  EXPECT_FALSE(ConfigFile::isOverride("a..b=3"));
}

TEST(ConfigOverrides, OverridesOnAnEmptyDocument) {
  ConfigFile f = ConfigFile::parse("", "empty.yaml");
  f.applyOverride("solver.max_iter=9");
  Solver s;
  walk::loadConfig(f.root().child("solver"), s);
  EXPECT_EQ(s.max_iter, 9);
  EXPECT_NO_THROW(f.finish());
}

}  // namespace
