// runComparison with stand-in programs (shell scripts that answer like `walk-sim run`): a
// search finds a scripted threshold within its tolerance while run cells and other searches
// share the slots; exit 3 is a result (not survived); exit 1, a signal or a missing summary stop
// the comparison with an error naming the run, its exit, its log and its command.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "walk/core/error.hpp"
#include "walk/models/robots.hpp"
#include "walk/runner/bisection.hpp"
#include "walk/runner/comparison.hpp"

namespace {

namespace fs = std::filesystem;

fs::path scratch() {
  const fs::path p = fs::path(WALK_BINARY_DIR) / "test_comparison_runs" /
                     ::testing::UnitTest::GetInstance()->current_test_info()->name();
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

// A stand-in for walk-sim: reads --out, --seed and the searched magnitude, then runs `body`.
fs::path script(const fs::path& dir, const std::string& body) {
  const fs::path p = dir / "fake-walk-sim";
  std::ofstream(p) << "#!/bin/sh\n"
                      "out=''; seed=''; value=''\n"
                      "while [ $# -gt 0 ]; do\n"
                      "  case \"$1\" in\n"
                      "    --out) out=\"$2\"; shift;;\n"
                      "    --seed) seed=\"$2\"; shift;;\n"
                      "    --set) case \"$2\" in 'disturbances[0].magnitude='*) value=\"${2#*=}\";; "
                      "esac; shift;;\n"
                      "  esac\n"
                      "  shift\n"
                      "done\n"
                      "mkdir -p \"$out\"\n"
                   << body;
  ::chmod(p.c_str(), 0755);
  return p;
}

// Survives up to 137 N; above 500 N "diverges" (exit 3); run cells complete.
const char* const kThreshold =
    "if [ -z \"$value\" ]; then\n"
    "  echo \"{\\\"status\\\": \\\"completed\\\", \\\"max_com_displacement\\\": 0.0$seed}\" > "
    "\"$out/biped_push_hold.json\"; exit 0\n"
    "fi\n"
    "if awk \"BEGIN{exit !($value <= 137)}\"; then s=completed; rc=0;\n"
    "elif awk \"BEGIN{exit !($value > 500)}\"; then s=diverged; rc=3;\n"
    "else s=fell; rc=0; fi\n"
    "echo \"{\\\"status\\\": \\\"$s\\\"}\" > \"$out/biped_push_hold.json\"\n"
    "exit $rc\n";

const char* const kFile = R"(
seeds: [1, 2]
strategies:
  - {name: a, set: {controller.config.kp: 3000}}
  - {name: b, set: {controller.config.kp: 2000}}
experiments:
  - name: quiet
    scenario: biped_push_hold.yaml
    metric: max_com_displacement
  - name: push
    scenario: biped_push_hold.yaml
    search: {key: "disturbances[0].magnitude", low: 0, high: 600, tolerance: 10}
)";

std::optional<walk::sim::Posture> posture(const std::string& name, const std::string& urdf) {
  if (name != "nominal") return std::nullopt;
  const auto p = walk::robots::shippedNominalPosture(urdf);
  if (!p) return std::nullopt;
  return walk::sim::Posture{p->q, p->base_height};
}

walk::runner::RunPlan plan(const fs::path& program, const fs::path& out) {
  walk::runner::PlanOptions o;
  o.program = program.string();
  o.out_dir = out.string();
  o.postures = &posture;
  return walk::runner::RunPlan(
      walk::runner::parseExperiments(kFile, "runs.yaml",
                                     std::string(WALK_SOURCE_DIR) + "/sim/scenarios"),
      o);
}

TEST(ComparisonRuns, SearchesFindTheThresholdAndRunsShareTheSlots) {
  const fs::path dir = scratch();
  const auto p = plan(script(dir, kThreshold), dir / "out");
  std::set<std::string> started;
  int last_done = -1, last_total = -1;
  walk::runner::ComparisonProgress progress;
  progress.started = [&](const walk::runner::RunCommand& c) {
    EXPECT_TRUE(started.insert(c.id).second) << c.id;
  };
  progress.progress = [&](int done, int total) {
    EXPECT_GE(done, last_done);
    EXPECT_LE(done, total);
    last_done = done;
    last_total = total;
  };
  const auto rows = walk::runner::runComparison(p, 3, progress);
  ASSERT_EQ(rows.size(), p.cells().size());
  EXPECT_EQ(last_done, static_cast<int>(started.size()));
  EXPECT_EQ(last_total, last_done);  // the estimate shrinks to what ran
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& r = rows[i];
    const auto& cell = p.cells()[i];
    EXPECT_EQ(r.seed, cell.seed);
    if (!r.search) {
      EXPECT_EQ(r.status, "completed");
      EXPECT_TRUE(r.survived);
      ASSERT_TRUE(r.value.has_value());
      EXPECT_NEAR(*r.value, std::stod("0.0" + std::to_string(cell.seed)), 1e-12);
      EXPECT_EQ(r.pass, true);
      continue;
    }
    ASSERT_TRUE(r.searched_value && r.failed_value);
    EXPECT_LE(*r.searched_value, 137.0);
    EXPECT_GT(*r.failed_value, 137.0);
    EXPECT_LE(*r.failed_value - *r.searched_value, 10.0);
    EXPECT_LE(static_cast<int>(r.probes.size()), walk::runner::Bisection::maxProbes(0, 600, 10));
    // The high end "diverged" with exit 3: a result that did not survive.
    ASSERT_GE(r.probes.size(), 2u);
    EXPECT_EQ(r.probes[1].value, 600.0);
    EXPECT_EQ(r.probes[1].status, "diverged");
    EXPECT_FALSE(r.probes[1].survived);
    for (const auto& probe : r.probes) {
      EXPECT_EQ(probe.survived, probe.value <= 137.0) << probe.value;
    }
  }
}

std::string errorOf(const walk::runner::RunPlan& p) {
  try {
    walk::runner::runComparison(p, 2);
  } catch (const walk::Error& e) {
    return e.what();
  }
  return "";
}

TEST(ComparisonRuns, FailedRunsStopTheComparison) {
  const fs::path dir = scratch();
  // Exit 1 (a bad input) on the searched runs.
  std::string e = errorOf(plan(script(dir, "if [ -n \"$value\" ]; then echo 'scenario: bad key' "
                                           ">&2; exit 1; fi\n" + std::string(kThreshold)),
                               dir / "out"));
  EXPECT_NE(e.find("exited with status 1"), std::string::npos) << e;
  EXPECT_NE(e.find("scenario: bad key"), std::string::npos) << e;
  EXPECT_NE(e.find("run push."), std::string::npos) << e;
  EXPECT_NE(e.find("command: " + (dir / "fake-walk-sim").string() + " run "), std::string::npos)
      << e;
  // A crash.
  e = errorOf(plan(script(dir, "kill -9 $$\n"), dir / "out"));
  EXPECT_NE(e.find("signal 9"), std::string::npos) << e;
  // No summary.
  e = errorOf(plan(script(dir, "exit 0\n"), dir / "out"));
  EXPECT_NE(e.find("no readable summary"), std::string::npos) << e;
  // A program that does not exist.
  e = errorOf(plan(dir / "no-such-program", dir / "out"));
  EXPECT_NE(e.find("exited with status 127"), std::string::npos) << e;
  EXPECT_NE(e.find("cannot execute"), std::string::npos) << e;
}

}  // namespace

// A search's `survive` rule: every probe completes and survives, but its scripted score
// walking.max_landing_error = value / 1000 passes the rule {max: 0.1} only up to 100.
TEST(ComparisonRuns, SurviveRuleOfASearchDecidesItsProbes) {
  const fs::path dir = scratch();
  const fs::path program = script(
      dir,
      "err=$(awk \"BEGIN{print ${value:-0} / 1000}\")\n"
      "echo \"{\\\"status\\\": \\\"completed\\\", \\\"survived\\\": true, \\\"walking\\\": "
      "{\\\"max_landing_error\\\": $err}}\" > \"$out/biped_push_hold.json\"\n"
      "exit 0\n");
  const char* const file = R"(
seeds: [1]
strategies:
  - {name: a, set: {controller.config.kp: 3000}}
experiments:
  - name: push
    scenario: biped_push_hold.yaml
    search: {key: "disturbances[0].magnitude", low: 0, high: 600, tolerance: 10,
             survive: {walking.max_landing_error: {max: 0.1}}}
)";
  walk::runner::PlanOptions o;
  o.program = program.string();
  o.out_dir = (dir / "out").string();
  o.postures = &posture;
  const walk::runner::RunPlan p(
      walk::runner::parseExperiments(file, "survive.yaml",
                                     std::string(WALK_SOURCE_DIR) + "/sim/scenarios"),
      o);
  const auto rows = walk::runner::runComparison(p, 2);
  ASSERT_EQ(rows.size(), 1u);
  ASSERT_TRUE(rows[0].searched_value && rows[0].failed_value);
  EXPECT_LE(*rows[0].searched_value, 100.0);
  EXPECT_GT(*rows[0].failed_value, 100.0);
  for (const auto& probe : rows[0].probes) {
    EXPECT_EQ(probe.survived, probe.value <= 100.0) << probe.value;  // all completed
  }
}
