// `walk-sim compare` end to end on a tiny experiments file (the built-in hold controller at two
// gain settings on biped_push_hold.yaml shortened to 1.5 s, one seed, quiet standing and one
// coarse bisection of the push): the Markdown table has a row per experiment and a column per
// strategy whose cells agree with the runs' own summaries, the CSV has a row per cell, every
// run's command line is printed, a printed command run alone reproduces its row, the search
// brackets a survived and a failed probe within the tolerance, --list prints the plan without
// running, and a strategy that does not apply fails before any run naming both.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "support/csv_reader.hpp"

#include "support/program_run.hpp"

namespace {

namespace fs = std::filesystem;

const fs::path kProgram = fs::path(WALK_BINARY_DIR) / "bin" / "walk-sim";

fs::path scratch() {
  const fs::path p = fs::path(WALK_BINARY_DIR) / "test_compare_cli" /
                     ::testing::UnitTest::GetInstance()->current_test_info()->name();
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

std::string experiments(const std::string& soft_gains = "kp: 300, kd: 10") {
  const std::string scenario = std::string(WALK_SOURCE_DIR) + "/sim/scenarios/biped_push_hold.yaml";
  return "seeds: [1]\n"
         "strategies:\n"
         "  - name: stiff\n"
         "    set: {controller: {type: hold, config: {kp: 3000, kd: 300}}}\n"
         "  - name: soft\n"
         "    set: {controller: {type: hold, config: {" + soft_gains + "}}}\n"
         "experiments:\n"
         "  - name: standing\n"
         "    scenario: " + scenario + "\n"
         "    set: {duration: 1.5, disturbances: []}\n"
         "    metric: max_com_displacement\n"
         "  - name: push_forward\n"
         "    scenario: " + scenario + "\n"
         "    set: {duration: 1.5, \"disturbances[0].start\": 0.5}\n"
         "    search: {key: \"disturbances[0].magnitude\", low: 0, high: 600, tolerance: 100,\n"
         "             report: impulse}\n"
         "    bound: capturability\n";
}

using walk::test::readCsv;

// The value after `option` in a shell command line of plain words.
std::string optionValue(const std::string& command, const std::string& option) {
  const auto at = command.find(" " + option + " ");
  if (at == std::string::npos) return "";
  const auto start = at + option.size() + 2;
  return command.substr(start, command.find(' ', start) - start);
}

std::string replaceOut(std::string command, const fs::path& out) {
  const std::string old = optionValue(command, "--out");
  command.replace(command.find(" --out " + old) + 7, old.size(), out.string());
  return command;
}

nlohmann::json summary(const fs::path& dir) {
  return nlohmann::json::parse(walk::test::readText(dir / "biped_push_hold.json"));
}

TEST(CompareCli, TableCsvAndReproducibleCommands) {
  if (!fs::exists(kProgram)) FAIL() << "walk-sim not built at " << kProgram;
  const fs::path dir = scratch();
  std::ofstream(dir / "tiny.experiments.yaml") << experiments();
  const auto r = walk::test::runCommand(kProgram.string() + " compare " +
                                            (dir / "tiny.experiments.yaml").string() +
                                            " --jobs 2 --out " + (dir / "out").string(),
                                        dir);
  ASSERT_EQ(r.status, 0) << r.out << r.err;

  // CSV: one row per experiment x strategy (1 seed).
  const auto csv = readCsv(walk::test::readText(dir / "out" / "comparison.csv"));
  ASSERT_EQ(csv.size(), 1u + 2u * 2u) << r.out;
  std::map<std::string, std::size_t> col;
  for (std::size_t i = 0; i < csv[0].size(); ++i) col[csv[0][i]] = i;
  std::map<std::string, std::vector<std::string>> by_cell;  // "experiment/strategy"
  for (std::size_t i = 1; i < csv.size(); ++i) {
    ASSERT_EQ(csv[i].size(), csv[0].size());
    by_cell[csv[i][col["experiment"]] + "/" + csv[i][col["strategy"]]] = csv[i];
  }
  ASSERT_EQ(by_cell.size(), 4u);

  // The Markdown table: header and one line per experiment, the cells agree with the CSV.
  std::istringstream out(r.out);
  std::string header, rule, standing, push;
  std::getline(out, header);
  std::getline(out, rule);
  std::getline(out, standing);
  std::getline(out, push);
  EXPECT_EQ(header, "| experiment | stiff | soft |") << r.out;
  EXPECT_EQ(standing.rfind("| standing | ", 0), 0u) << r.out;
  EXPECT_EQ(push.rfind("| push_forward | ", 0), 0u) << r.out;
  EXPECT_NE(r.out.find("median over seeds 1"), std::string::npos) << r.out;

  // Every command in the CSV was printed on stderr.
  for (const auto& [cell, row] : by_cell) {
    EXPECT_NE(r.err.find(row[col["command"]]), std::string::npos) << cell << "\n" << r.err;
  }

  // Run cells: the row is the run's summary, and the table's cell shows it.
  std::istringstream standing_cells(standing);
  std::vector<std::string> cells;
  for (std::string c; std::getline(standing_cells, c, '|');) cells.push_back(c);
  ASSERT_EQ(cells.size(), 4u) << standing;  // "", name, stiff, soft
  for (const std::string strategy : {"stiff", "soft"}) {
    const auto& row = by_cell.at("standing/" + strategy);
    const fs::path run_dir = optionValue(row[col["command"]], "--out");
    const auto s = summary(run_dir);
    EXPECT_EQ(row[col["status"]], s["status"].get<std::string>());
    EXPECT_NEAR(std::stod(row[col["value"]]), s["max_com_displacement"].get<double>(), 1e-8);
    const std::string& cell = cells[strategy == "stiff" ? 2 : 3];
    if (s["status"] == "completed") {
      EXPECT_NEAR(std::strtod(cell.c_str(), nullptr), s["max_com_displacement"].get<double>(),
                  0.006 * s["max_com_displacement"].get<double>())
          << cell;
      EXPECT_NE(cell.find("✓"), std::string::npos) << cell;
    } else {
      EXPECT_NE(cell.find(s["status"].get<std::string>()), std::string::npos) << cell;
      EXPECT_NE(cell.find("✗"), std::string::npos) << cell;
    }
  }
  // The stiff standing run, run alone from its printed command, gives the same result.
  {
    const auto& row = by_cell.at("standing/stiff");
    const fs::path again = dir / "again";
    const auto rerun = walk::test::runCommand(replaceOut(row[col["command"]], again), dir / "rerun");
    ASSERT_EQ(rerun.status, 0) << rerun.err;
    const auto a = summary(again), b = summary(optionValue(row[col["command"]], "--out"));
    EXPECT_EQ(a["status"], b["status"]);
    EXPECT_EQ(a["max_com_displacement"], b["max_com_displacement"]);
    EXPECT_EQ(a["final_com"], b["final_com"]);
    EXPECT_EQ(a["seed"], 1);
  }

  // Searches: the probes bracket the result within the tolerance, the probes' summaries agree
  // with the survived flags, and the result's command alone reproduces a survival.
  const auto json = nlohmann::json::parse(walk::test::readText(dir / "out" / "comparison.json"));
  int searches = 0;
  for (const auto& row : json["rows"]) {
    if (row["kind"] != "search") continue;
    ++searches;
    const auto& probes = row["probes"];
    ASSERT_GE(probes.size(), 1u);
    EXPECT_LE(probes.size(), 2u + 3u);  // 2 + ceil(log2(600 / 100))
    for (const auto& probe : probes) {
      const fs::path run_dir = optionValue(probe["command"].get<std::string>(), "--out");
      const auto s = summary(run_dir);
      EXPECT_EQ(probe["survived"].get<bool>(), s["status"] == "completed") << run_dir;
      const std::string command = probe["command"];
      const auto at = command.find("disturbances[0].magnitude=");
      ASSERT_NE(at, std::string::npos) << command;
      EXPECT_EQ(std::stod(command.substr(at + 26)), probe["value"].get<double>()) << command;
    }
    if (!row["searched_value"].is_null()) {
      const double v = row["searched_value"], f = row["failed_value"];
      EXPECT_LE(f - v, 100.0);
      EXPECT_NEAR(row["value"].get<double>(), v * 0.1, 1e-9);  // impulse: x 0.1 s
      const std::string command = row["command"];
      const auto rerun =
          walk::test::runCommand(replaceOut(command, dir / "again_search"), dir / "rerun_search");
      ASSERT_EQ(rerun.status, 0) << rerun.err;
      EXPECT_EQ(summary(dir / "again_search")["status"], "completed") << command;
    }
    // The bound needs the simulator's initial-state fields; without them the row says so.
    if (row["bound"].is_null()) {
      EXPECT_NE(row["note"].get<std::string>().find("total_mass"), std::string::npos) << row;
    }
  }
  EXPECT_EQ(searches, 2);
  EXPECT_TRUE(fs::exists(dir / "out" / "commands.sh"));
  EXPECT_TRUE(fs::exists(dir / "out" / "comparison.md"));
}

TEST(CompareCli, ListPrintsThePlanAndBadStrategiesFailEarly) {
  if (!fs::exists(kProgram)) FAIL() << "walk-sim not built at " << kProgram;
  const fs::path dir = scratch();
  std::ofstream(dir / "tiny.experiments.yaml") << experiments();
  auto r = walk::test::runCommand(kProgram.string() + " compare " +
                                      (dir / "tiny.experiments.yaml").string() +
                                      " --list --seeds 3,4 --out " + (dir / "out").string(),
                                  dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out" / "runs"));  // nothing ran
  int commands = 0;
  std::istringstream lines(r.out);
  for (std::string line; std::getline(lines, line);) {
    if (line.empty() || line[0] == '#') continue;
    ++commands;
    EXPECT_EQ(line.rfind(fs::canonical(kProgram).string() + " run ", 0), 0u) << line;
    const std::string seed = optionValue(line, "--seed");
    EXPECT_TRUE(seed == "3" || seed == "4") << line;
  }
  EXPECT_EQ(commands, 2 * 2 * 2);  // 2 experiments x 2 strategies x 2 seeds (first probes)

  // A gain no controller reads.
  std::ofstream(dir / "bad.experiments.yaml") << experiments("kp: 300, kdd: 10");
  r = walk::test::runCommand(kProgram.string() + " compare " +
                                 (dir / "bad.experiments.yaml").string() + " --out " +
                                 (dir / "bad").string(),
                             dir);
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("strategy 'soft'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("experiment 'standing'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("controller.config.kdd"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "bad" / "runs"));
  // Command-line errors.
  r = walk::test::runCommand(kProgram.string() + " compare " +
                                 (dir / "tiny.experiments.yaml").string() + " --seeds 1,,2",
                             dir);
  EXPECT_EQ(r.status, 2) << r.err;
  r = walk::test::runCommand(kProgram.string() + " compare", dir);
  EXPECT_EQ(r.status, 2) << r.err;
}

}  // namespace
