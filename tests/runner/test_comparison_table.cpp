// The comparison's outputs from given result rows: the Markdown table has the experiments as
// rows and the strategies as columns, each cell the median over the seeds with the unit, the
// fall count, the bound and a mark that is ✓ only if every seed passes; missing fields are
// named in the cell and the footnotes. The CSV reads back to the rows (quoting of commands with
// commas and quotes), the JSON has every row and probe.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "support/csv_reader.hpp"

#include "walk/runner/comparison_table.hpp"

namespace {

using walk::runner::ResultRow;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

walk::runner::ExperimentsFile layout() {
  walk::runner::ExperimentsFile f;
  f.path = "test.experiments.yaml";
  f.seeds = {1, 2, 3};
  f.strategies = {{"alpha", {}, ""}, {"beta", {}, ""}};
  walk::runner::Experiment quiet;
  quiet.name = "quiet";
  quiet.metric = "max_com_displacement";
  quiet.unit = "m";
  quiet.pass.conditions.push_back({"survived", walk::runner::FieldValue(true), {}, {}});
  walk::runner::Experiment torque = quiet;
  torque.name = "torque";
  torque.metric = "torque_rms";
  torque.unit = "N m";
  walk::runner::Experiment push;
  push.name = "push";
  push.unit = "N·s";
  push.search = walk::runner::Search{"disturbances[0].magnitude", 0, 600, 5,
                                     walk::runner::Search::Report::Impulse, 0};
  push.bound = walk::runner::Bound::Capturability;
  f.experiments = {quiet, push, torque};
  return f;
}

ResultRow runRow(const std::string& e, const std::string& s, unsigned long long seed,
                 std::optional<double> value, bool survived) {
  ResultRow r;
  r.experiment = e;
  r.strategy = s;
  r.seed = seed;
  r.status = survived ? "completed" : "fell";
  r.survived = survived;
  r.metric = "max_com_displacement";
  r.unit = "m";
  r.value = value;
  r.pass = survived;
  if (!value) r.note = "torque_rms missing from the summary";
  r.command = "walk-sim run x.yaml --seed " + std::to_string(seed) +
              " --set 'controller={type: hold, config: {kp: 3000, kd: 300}}' --set name=\"q\"";
  return r;
}

ResultRow searchRow(const std::string& s, unsigned long long seed, std::optional<double> value,
                    std::optional<double> bound) {
  ResultRow r;
  r.experiment = "push";
  r.strategy = s;
  r.seed = seed;
  r.search = true;
  r.status = "searched";
  r.survived = value.has_value();
  r.metric = "impulse";
  r.unit = "N·s";
  r.search_key = "disturbances[0].magnitude";
  r.high = 600;
  if (value) {
    r.searched_value = *value * 10;
    r.value = *value;
  }
  r.failed_value = (value ? *value * 10 : 0) + 5;
  r.bound = bound;
  r.probes = {{0, true, "completed", "p0"}, {600, false, "fell", "p1"}};
  r.command = "p0";
  return r;
}

std::vector<ResultRow> rows() {
  return {runRow("quiet", "alpha", 1, 0.010, true),  runRow("quiet", "alpha", 2, 0.030, true),
          runRow("quiet", "alpha", 3, 0.020, true),  runRow("quiet", "beta", 1, 0.05, true),
          runRow("quiet", "beta", 2, 0.70, false),   runRow("quiet", "beta", 3, 0.07, true),
          searchRow("alpha", 1, 20.0, 38.0),         searchRow("alpha", 2, 30.0, 38.0),
          searchRow("alpha", 3, 25.5, 38.0),         searchRow("beta", 1, std::nullopt, {}),
          searchRow("beta", 2, std::nullopt, {}),    searchRow("beta", 3, std::nullopt, {}),
          runRow("torque", "alpha", 1, {}, true),    runRow("torque", "beta", 1, {}, false)};
}

// The table's cells by experiment and strategy.
std::map<std::string, std::map<std::string, std::string>> cells(const std::string& md,
                                                                std::vector<std::string>& header) {
  std::map<std::string, std::map<std::string, std::string>> out;
  std::istringstream in(md);
  std::string line;
  int n = 0;
  while (std::getline(in, line) && line.rfind("|", 0) == 0) {
    std::vector<std::string> parts;
    std::size_t start = 1;
    for (std::size_t bar = line.find(" |", start); bar != std::string::npos;
         bar = line.find(" |", start)) {
      std::string cell = line.substr(start, bar - start);
      cell.erase(0, cell.find_first_not_of(' '));
      parts.push_back(cell);
      start = bar + 2;
    }
    if (n == 0) {
      header = parts;
    } else if (n > 1) {
      for (std::size_t i = 1; i < parts.size() && i < header.size(); ++i) {
        out[parts[0]][header[i]] = parts[i];
      }
    }
    ++n;
  }
  return out;
}

TEST(ComparisonTable, MarkdownCellsAggregateTheSeeds) {
  const auto all = rows();
  const std::string md = walk::runner::markdownTable(all, layout(), {1, 2, 3});
  std::vector<std::string> header;
  const auto table = cells(md, header);
  ASSERT_EQ(header, (std::vector<std::string>{"experiment", "alpha", "beta"})) << md;
  ASSERT_EQ(table.size(), 3u) << md;
  // Medians of the metric over the seeds, with the unit and the marks.
  const std::string& qa = table.at("quiet").at("alpha");
  EXPECT_NEAR(std::strtod(qa.c_str(), nullptr), median({0.010, 0.030, 0.020}), 1e-9) << qa;
  EXPECT_NE(qa.find(" m"), std::string::npos) << qa;
  EXPECT_NE(qa.find("✓"), std::string::npos) << qa;
  const std::string& qb = table.at("quiet").at("beta");
  EXPECT_NEAR(std::strtod(qb.c_str(), nullptr), median({0.05, 0.70, 0.07}), 1e-9) << qb;
  EXPECT_NE(qb.find("fell 1/3"), std::string::npos) << qb;
  EXPECT_NE(qb.find("✗"), std::string::npos) << qb;
  EXPECT_EQ(qb.find("✓"), std::string::npos) << qb;
  // A search: the median impulse beside the bound; no rule, no mark.
  const std::string& pa = table.at("push").at("alpha");
  EXPECT_NEAR(std::strtod(pa.c_str(), nullptr), median({20.0, 30.0, 25.5}), 0.05) << pa;
  EXPECT_NE(pa.find("N·s"), std::string::npos) << pa;
  EXPECT_NE(pa.find("(bound 38"), std::string::npos) << pa;
  EXPECT_EQ(pa.find("✓"), std::string::npos) << pa;
  EXPECT_EQ(pa.find("✗"), std::string::npos) << pa;
  EXPECT_NE(table.at("push").at("beta").find("nothing survives"), std::string::npos);
  EXPECT_NE(table.at("push").at("beta").find("bound n/a"), std::string::npos);
  // A missing metric is named; a run that fell shows as fell.
  EXPECT_NE(table.at("torque").at("alpha").find("torque_rms missing"), std::string::npos);
  EXPECT_EQ(table.at("torque").at("beta"), "fell ✗");
  // Footnotes: the aggregation, the seeds and the note.
  EXPECT_NE(md.find("median over seeds 1, 2, 3"), std::string::npos) << md;
  EXPECT_NE(md.find("torque_rms missing from the summary"), std::string::npos) << md;
  EXPECT_NE(md.find("capturability"), std::string::npos) << md;
}

using walk::test::readCsv;

TEST(ComparisonTable, CsvReadsBackToTheRows) {
  const auto all = rows();
  const auto csv = readCsv(walk::runner::csvTable(all));
  ASSERT_EQ(csv.size(), all.size() + 1);
  const auto& header = csv[0];
  const auto col = [&](const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    EXPECT_NE(it, header.end()) << name;
    return static_cast<std::size_t>(it - header.begin());
  };
  for (std::size_t i = 0; i < all.size(); ++i) {
    const auto& r = csv[i + 1];
    ASSERT_EQ(r.size(), header.size()) << i;
    EXPECT_EQ(r[col("experiment")], all[i].experiment);
    EXPECT_EQ(r[col("strategy")], all[i].strategy);
    EXPECT_EQ(r[col("seed")], std::to_string(all[i].seed));
    EXPECT_EQ(r[col("kind")], all[i].search ? "search" : "run");
    EXPECT_EQ(r[col("command")], all[i].command);
    EXPECT_EQ(r[col("survived")], all[i].survived ? "true" : "false");
    if (all[i].value) {
      EXPECT_NEAR(std::stod(r[col("value")]), *all[i].value, 1e-8 * std::abs(*all[i].value));
    } else {
      EXPECT_EQ(r[col("value")], "");
    }
    if (all[i].bound) EXPECT_NEAR(std::stod(r[col("bound")]), *all[i].bound, 1e-7);
    if (all[i].search) EXPECT_EQ(r[col("probes")], std::to_string(all[i].probes.size()));
  }
}

TEST(ComparisonTable, JsonHasEveryRowAndProbe) {
  const auto all = rows();
  const auto j = nlohmann::json::parse(walk::runner::jsonResults(all, layout(), {1, 2, 3}));
  EXPECT_EQ(j["seeds"], nlohmann::json({1, 2, 3}));
  ASSERT_EQ(j["rows"].size(), all.size());
  for (std::size_t i = 0; i < all.size(); ++i) {
    const auto& r = j["rows"][i];
    EXPECT_EQ(r["experiment"], all[i].experiment);
    EXPECT_EQ(r["command"], all[i].command);
    if (all[i].search) {
      ASSERT_EQ(r["probes"].size(), all[i].probes.size());
      EXPECT_EQ(r["probes"][1]["value"], all[i].probes[1].value);
    }
    if (all[i].value) {
      EXPECT_EQ(r["value"].get<double>(), *all[i].value);
    } else {
      EXPECT_TRUE(r["value"].is_null());
    }
  }
}

}  // namespace
