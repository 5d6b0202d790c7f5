// Experiments files and the run plan: a good file loads with its seeds, strategies, overrides
// (maps and lists as one-line YAML that the scenario loader reads back), metrics, searches and
// rules; bad files (unknown key, missing scenario, bad search range, report/bound mismatches,
// duplicate names, bad seeds) are walk::Errors naming the file and the key; the plan rejects
// a strategy that does not apply to an experiment's scenario naming both, and builds the run
// commands with the seed and the overrides in order; pass rules evaluate as documented.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "walk/core/config/config_file.hpp"
#include "walk/core/error.hpp"
#include "walk/models/robots.hpp"
#include "walk/runner/bisection.hpp"
#include "walk/runner/experiments.hpp"
#include "walk/runner/pass_rule.hpp"
#include "walk/runner/run_plan.hpp"

namespace {

namespace fs = std::filesystem;
using walk::runner::ExperimentsFile;
using walk::runner::parseExperiments;

const std::string kScenarios = std::string(WALK_SOURCE_DIR) + "/sim/scenarios";

// The error message of parsing `yaml`, "" if it loads.
std::string errorOf(const std::string& yaml) {
  try {
    parseExperiments(yaml, "bad.experiments.yaml", kScenarios);
  } catch (const walk::Error& e) {
    return e.what();
  }
  return "";
}

const char* const kGood = R"(
seeds: [1, 2]
strategies:
  - name: stiff
    set: {controller: {type: hold, config: {kp: 3000, kd: 300}}}
  - name: soft
    set:
      controller.config.kp: 300
      controller.config.kd: 10
experiments:
  - name: quiet
    scenario: biped_push_hold.yaml
    set: {duration: 1.5, disturbances: []}
    metric: max_com_displacement
  - name: push
    scenario: biped_push_hold.yaml
    set:
      disturbances[0].direction: [0, 1, 0]
      name: "my run: push"
    search: {key: "disturbances[0].magnitude", low: 0, high: 600, tolerance: 5, report: impulse}
    bound: capturability
    pass: {impulse: {min: 10, max: 100}, bound: {min: 0}}
)";

TEST(Experiments, GoodFileLoads) {
  const ExperimentsFile f = parseExperiments(kGood, "good.yaml", kScenarios);
  EXPECT_EQ(f.seeds, (std::vector<unsigned long long>{1, 2}));
  ASSERT_EQ(f.strategies.size(), 2u);
  EXPECT_EQ(f.strategies[0].name, "stiff");
  ASSERT_EQ(f.strategies[0].set.size(), 1u);
  EXPECT_EQ(f.strategies[0].set[0].key, "controller");
  ASSERT_EQ(f.strategies[1].set.size(), 2u);
  EXPECT_EQ(f.strategies[1].set[1].assignment(), "controller.config.kd=10");
  ASSERT_EQ(f.experiments.size(), 2u);
  const auto& quiet = f.experiments[0];
  EXPECT_TRUE(fs::path(quiet.scenario).is_absolute());
  EXPECT_TRUE(fs::exists(quiet.scenario));
  EXPECT_EQ(quiet.metric, "max_com_displacement");
  EXPECT_EQ(quiet.unit, "m");
  EXPECT_FALSE(quiet.search.has_value());
  ASSERT_EQ(quiet.pass.conditions.size(), 1u);  // the default rule
  EXPECT_EQ(quiet.pass.conditions[0].field, "survived");
  const auto& push = f.experiments[1];
  ASSERT_TRUE(push.search.has_value());
  EXPECT_EQ(push.search->key, "disturbances[0].magnitude");
  EXPECT_EQ(push.search->disturbance, 0);
  EXPECT_EQ(push.search->report, walk::runner::Search::Report::Impulse);
  EXPECT_EQ(push.bound, walk::runner::Bound::Capturability);
  EXPECT_EQ(push.pass.conditions.size(), 2u);
}

// Every override value is one line of YAML that reads back to the value the file gave.
TEST(Experiments, OverrideValuesRoundTrip) {
  const ExperimentsFile f = parseExperiments(kGood, "good.yaml", kScenarios);
  std::vector<walk::runner::Override> all;
  for (const auto& s : f.strategies) all.insert(all.end(), s.set.begin(), s.set.end());
  for (const auto& e : f.experiments) all.insert(all.end(), e.set.begin(), e.set.end());
  for (const auto& o : all) {
    EXPECT_EQ(o.value.find('\n'), std::string::npos) << o.value;
    // The value read back as an override equals the file's node (compared as the writer's YAML).
    const walk::ConfigFile orig = walk::ConfigFile::parse(kGood, "good.yaml");
    // The original node is found by the override key in the set maps of the file.
    bool found = false;
    for (const char* list : {"strategies", "experiments"}) {
      for (const walk::ConfigNode& item : orig.root().child(list).elements()) {
        if (auto set = item.optionalChild("set"); set && set->has(o.key)) {
          walk::ConfigFile a = walk::ConfigFile::parse("{}", "a");
          a.applyOverride("v=" + o.value);
          EXPECT_EQ(a.root().child("v").toYaml(), set->child(o.key).toYaml()) << o.key;
          found = true;
        }
      }
    }
    EXPECT_TRUE(found) << o.key;
  }
  // A string with ": " stays a string.
  const auto& name = f.experiments[1].set[1];
  EXPECT_EQ(name.key, "name");
  walk::ConfigFile a = walk::ConfigFile::parse("{}", "a");
  a.applyOverride("v=" + name.value);
  EXPECT_EQ(a.root().child("v").as<std::string>(), "my run: push");
}

TEST(Experiments, ErrorsNameTheKey) {
  struct Case {
    std::string from, to, expect;
  };
  const std::vector<Case> cases = {
      {"    metric: max_com_displacement", "    metric: max_com_displacement\n    metrc: x",
       "experiments[0].metrc"},
      {"seeds: [1, 2]", "seeds: [1, 2]\nstrategy: []", "strategy"},
      {"scenario: biped_push_hold.yaml\n    set: {duration", "scenario: nowhere.yaml\n    set: {duration",
       "experiments[0].scenario"},
      {"low: 0, high: 600", "low: 600, high: 600", "experiments[1].search.high"},
      {"low: 0, high: 600", "low: 700, high: 600", "experiments[1].search.high"},
      {"tolerance: 5", "tolerance: 600", "experiments[1].search.tolerance"},
      {"tolerance: 5", "tolerance: 0", "experiments[1].search.tolerance"},
      {"tolerance: 5", "tolerance: 1e-9", "experiments[1].search.tolerance"},
      {"tolerance: 5", "tolerance: 5, up: 1", "experiments[1].search.up"},
      {"key: \"disturbances[0].magnitude\"", "key: \"duration\"", "experiments[1].search.report"},
      {"report: impulse}", "report: value}", "experiments[1].bound"},
      {"report: impulse}", "report: impulse}\n    metric: max_base_tilt", "experiments[1].metric"},
      {"  - name: soft", "  - name: stiff", "strategies[1].name"},
      {"  - name: soft", "  - name: so/ft", "strategies[1].name"},
      {"seeds: [1, 2]", "seeds: [1, 1]", "seeds"},
      {"seeds: [1, 2]", "seeds: []", "seeds"},
      {"seeds: [1, 2]", "seeds: [-1]", "seeds[0]"},
      {"bound: capturability", "bound: lipm", "experiments[1].bound"},
      {"{impulse: {min: 10, max: 100}", "{impulse: {min: 100, max: 10}", "experiments[1].pass.impulse"},
      {"{impulse: {min: 10, max: 100}", "{impulse: {mn: 10}", "experiments[1].pass.impulse"},
      {"controller.config.kd: 10", "controller.config.kd:", "strategies[1].set.controller.config.kd"},
      {"controller.config.kd: 10", "\"controller..kd\": 10", "strategies[1].set"},
  };
  for (const Case& c : cases) {
    std::string yaml = kGood;
    const auto at = yaml.find(c.from);
    ASSERT_NE(at, std::string::npos) << c.from;
    yaml.replace(at, c.from.size(), c.to);
    const std::string error = errorOf(yaml);
    EXPECT_NE(error.find("bad.experiments.yaml"), std::string::npos) << c.to << ": " << error;
    EXPECT_NE(error.find(c.expect), std::string::npos) << c.to << ": " << error;
  }
  // A missing required key.
  std::string yaml = kGood;
  yaml.replace(yaml.find("    metric: max_com_displacement\n"), 33, "");
  EXPECT_NE(errorOf(yaml).find("experiments[0].metric"), std::string::npos) << errorOf(yaml);
}

TEST(Experiments, SeedList) {
  EXPECT_EQ(walk::runner::parseSeedList("3"), (std::vector<unsigned long long>{3}));
  EXPECT_EQ(walk::runner::parseSeedList("1,20,3"), (std::vector<unsigned long long>{1, 20, 3}));
  for (const char* bad : {"", ",", "1,", "1,,2", "a", "1,1", "-1", "1 2"}) {
    EXPECT_THROW(walk::runner::parseSeedList(bad), walk::Error) << bad;
  }
}

std::optional<walk::sim::Posture> posture(const std::string& name, const std::string& urdf) {
  if (name != "nominal") return std::nullopt;
  const auto p = walk::robots::shippedNominalPosture(urdf);
  if (!p) return std::nullopt;
  return walk::sim::Posture{p->q, p->base_height};
}

walk::runner::PlanOptions planOptions() {
  walk::runner::PlanOptions o;
  o.program = "/opt/walk/bin/walk-sim";
  o.out_dir = "/tmp/walk-compare-plan";
  o.postures = &posture;
  return o;
}

TEST(RunPlan, CommandsCarryTheSeedAndTheOverridesInOrder) {
  const walk::runner::RunPlan plan(parseExperiments(kGood, "good.yaml", kScenarios),
                                   planOptions());
  ASSERT_EQ(plan.cells().size(), 2u * 2u * 2u);  // experiments x strategies x seeds
  EXPECT_EQ(plan.maxRuns(), 4 + 4 * walk::runner::Bisection::maxProbes(0, 600, 5));
  std::set<std::string> ids;
  for (const auto& cell : plan.cells()) {
    EXPECT_TRUE(ids.insert(cell.id).second) << cell.id;
    const auto& e = plan.file().experiments[cell.experiment];
    const auto c = e.search ? plan.command(cell, 42.5, 3) : plan.command(cell);
    const auto& a = c.argv;
    ASSERT_GE(a.size(), 8u);
    EXPECT_EQ(a[0], "/opt/walk/bin/walk-sim");
    EXPECT_EQ(a[1], "run");
    EXPECT_EQ(a[2], e.scenario);
    EXPECT_EQ(a[3], "--seed");
    EXPECT_EQ(a[4], std::to_string(cell.seed));
    // --set: strategy's, then experiment's, then the searched key.
    std::vector<std::string> sets;
    for (std::size_t i = 5; i + 1 < a.size(); ++i)
      if (a[i] == "--set") sets.push_back(a[i + 1]);
    std::vector<std::string> expected;
    for (const auto& o : plan.file().strategies[cell.strategy].set) expected.push_back(o.assignment());
    for (const auto& o : e.set) expected.push_back(o.assignment());
    if (e.search) expected.push_back(e.search->key + "=42.5");
    EXPECT_EQ(sets, expected);
    EXPECT_EQ(a[a.size() - 3], "--out");
    EXPECT_EQ(a[a.size() - 2], c.out_dir);
    EXPECT_EQ(a.back(), "--no-log");
    EXPECT_EQ(c.out_dir, "/tmp/walk-compare-plan/runs/" + c.id);
    EXPECT_EQ(c.id, e.search ? cell.id + ".p3" : cell.id);
    // The summary is named after the scenario's name, which the push experiment overrides.
    EXPECT_EQ(fs::path(c.summary_path).filename().string(),
              (e.name == "push" ? "my run: push" : "biped_push_hold") + std::string(".json"));
  }
  // --seeds replaces the file's.
  auto options = planOptions();
  options.seeds = {7};
  const walk::runner::RunPlan one(parseExperiments(kGood, "good.yaml", kScenarios), options);
  EXPECT_EQ(one.cells().size(), 4u);
  for (const auto& cell : one.cells()) EXPECT_EQ(cell.seed, 7u);
  // The listing has one command per run cell and the first probe of each search.
  const std::string list = one.listing();
  std::size_t commands = 0, comments = 0;
  std::istringstream lines(list);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("#", 0) == 0) {
      ++comments;
    } else {
      ++commands;
      EXPECT_EQ(line.rfind("/opt/walk/bin/walk-sim run ", 0), 0u) << line;
    }
  }
  EXPECT_EQ(commands, 4u);
  EXPECT_EQ(comments, 1u + 2u);
}

TEST(RunPlan, StrategyThatDoesNotApplyNamesStrategyAndExperiment) {
  // kd_typo is read by no controller: the scenario loader rejects it, the plan names both.
  std::string yaml = kGood;
  yaml.replace(yaml.find("controller.config.kd: 10"), 24, "controller.config.kd_typo: 10");
  try {
    walk::runner::RunPlan plan(parseExperiments(yaml, "good.yaml", kScenarios), planOptions());
    FAIL() << "expected an error";
  } catch (const walk::Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("strategy 'soft'"), std::string::npos) << m;
    EXPECT_NE(m.find("experiment 'quiet'"), std::string::npos) << m;
    EXPECT_NE(m.find("controller.config.kd_typo"), std::string::npos) << m;
    EXPECT_NE(m.find("good.yaml"), std::string::npos) << m;
  }
  // An experiment whose own override does not apply is named alone.
  yaml = kGood;
  yaml.replace(yaml.find("duration: 1.5"), 13, "duraton: 1.5");
  try {
    walk::runner::RunPlan plan(parseExperiments(yaml, "good.yaml", kScenarios), planOptions());
    FAIL() << "expected an error";
  } catch (const walk::Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("experiment 'quiet'"), std::string::npos) << m;
    EXPECT_EQ(m.find("strategy '"), std::string::npos) << m;
    EXPECT_NE(m.find("duraton"), std::string::npos) << m;
  }
  // A search whose high end the scenario rejects (push force limit) fails before any run.
  yaml = kGood;
  yaml.replace(yaml.find("high: 600"), 9, "high: 1e12");
  yaml.replace(yaml.find("tolerance: 5"), 12, "tolerance: 1e7");
  try {
    walk::runner::RunPlan plan(parseExperiments(yaml, "good.yaml", kScenarios), planOptions());
    FAIL() << "expected an error";
  } catch (const walk::Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("experiment 'push'"), std::string::npos) << m;
    EXPECT_NE(m.find("disturbances[0].magnitude"), std::string::npos) << m;
  }
}

TEST(PassRule, Evaluates) {
  const walk::ConfigFile f = walk::ConfigFile::parse(
      "{survived: true, status: completed, tilt: {max: 0.2}, j: {min: 1, max: 3}}", "rule");
  walk::runner::PassRule rule;
  walk::loadConfig(f.root(), rule);
  ASSERT_EQ(rule.conditions.size(), 4u);
  std::map<std::string, walk::runner::FieldValue> fields = {
      {"survived", true}, {"status", std::string("completed")}, {"tilt", 0.1}, {"j", 2.0}};
  const auto lookup = [&](const std::string& k) -> walk::runner::FieldValue {
    const auto it = fields.find(k);
    return it == fields.end() ? walk::runner::FieldValue{} : it->second;
  };
  EXPECT_TRUE(rule.evaluate(lookup).pass);
  fields["tilt"] = 0.25;
  auto v = rule.evaluate(lookup);
  EXPECT_FALSE(v.pass);
  EXPECT_NE(v.reason.find("tilt"), std::string::npos) << v.reason;
  fields["tilt"] = 0.2;  // inclusive
  EXPECT_TRUE(rule.evaluate(lookup).pass);
  fields["j"] = 0.5;
  EXPECT_FALSE(rule.evaluate(lookup).pass);
  fields["j"] = 3.0;
  fields["survived"] = false;
  v = rule.evaluate(lookup);
  EXPECT_FALSE(v.pass);
  EXPECT_NE(v.reason.find("survived"), std::string::npos) << v.reason;
  fields["survived"] = std::string("true");  // a string is not the boolean
  EXPECT_FALSE(rule.evaluate(lookup).pass);
  fields["survived"] = true;
  fields.erase("status");
  v = rule.evaluate(lookup);
  EXPECT_FALSE(v.pass);
  EXPECT_NE(v.reason.find("status missing"), std::string::npos) << v.reason;
  EXPECT_TRUE(walk::runner::PassRule{}.evaluate(lookup).pass);
}

}  // namespace
