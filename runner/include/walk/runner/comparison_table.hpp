#pragma once
/// \file
/// The results of a comparison: one row per experiment x strategy x seed, and the three ways
/// they are written: CSV and JSON (every row) and a Markdown table (rows: experiments, columns:
/// strategies, one cell aggregated over the seeds).
///
/// A cell aggregates its seeds as follows:
/// - run experiments: the median of the metric over the seeds that have it, then
///   ", fell k/n" when k of the n seeds did not survive; when no seed survived, the status alone
///   ("fell", "diverged", "controller failed"): `0.012 m ✓`, `0.31 m, fell 1/2 ✗`, `fell ✗`;
/// - search experiments: the median over the seeds of the reported value of the largest value
///   that survived (">= high" when high survived; "fails at <low>" when even low failed), with
///   the bound's median: `41.2 N·s (bound 38.0)`;
/// - the mark: ✓ when every seed passes the experiment's rule, ✗ otherwise; no mark without a
///   rule. A missing field shows as "<field> missing" and fails the rule.
/// Footnotes under the table say this and list each experiment's rule and every field a
/// summary lacked.
///
/// CSV columns: experiment, strategy, seed, kind (run | search), status, survived, metric,
/// value, unit, pass, pass_reason, search_key, searched_value, failed_value, bound,
/// bound_distance, probes, note, command (a search's: its largest surviving probe's, else its
/// first). The JSON has the same fields per row, plus every probe (value, survived, status,
/// command).

#include <optional>
#include <string>
#include <vector>

#include "walk/runner/experiments.hpp"

namespace walk::runner {

/// One run of a search.
struct Probe {
  double value = 0.0;     ///< the searched key's value
  bool survived = false;
  std::string status;     ///< summary status
  std::string command;    ///< shell line
};

/// The result of one experiment x strategy x seed.
struct ResultRow {
  std::string experiment;
  std::string strategy;
  unsigned long long seed = 0;
  bool search = false;
  /// Run: the summary's status. Search: "searched".
  std::string status;
  /// Run: the summary's `survived` (or status == completed). Search: some value survived.
  bool survived = false;
  /// True when a summary had no `survived` field and status decided.
  bool survived_derived = false;
  std::string metric;              ///< run: the metric field; search: "value" or "impulse"
  std::string unit;
  std::optional<double> value;     ///< run: the metric; search: reported value of the result
  std::optional<bool> pass;        ///< std::nullopt without a rule
  std::string pass_reason;         ///< why it failed
  // Search experiments.
  std::string search_key;
  double low = 0.0, high = 0.0;
  std::optional<double> searched_value;  ///< largest value that survived
  std::optional<double> failed_value;    ///< smallest value that failed
  std::optional<double> bound;           ///< capturability bound [N s]
  std::optional<double> bound_distance;  ///< its d [m]
  std::vector<Probe> probes;
  /// Fields a summary lacked or why a number does not exist ("total_mass missing from the
  /// summary"), "; "-separated.
  std::string note;
  std::string command;
};

/// The Markdown table of `rows` laid out by the file's experiments and strategies, with its
/// footnotes; `seeds` are the seeds run.
std::string markdownTable(const std::vector<ResultRow>& rows, const ExperimentsFile& file,
                          const std::vector<unsigned long long>& seeds);
/// One cell's text, aggregated over `rows` (the seeds of one experiment x strategy).
std::string cellText(const std::vector<const ResultRow*>& rows, const Experiment& experiment);
/// Every row as CSV (header first, RFC 4180 quoting).
std::string csvTable(const std::vector<ResultRow>& rows);
/// Every row as JSON: {experiments_file, seeds, aggregation, rows: [...]}.
std::string jsonResults(const std::vector<ResultRow>& rows, const ExperimentsFile& file,
                        const std::vector<unsigned long long>& seeds);
/// A number for a table: at most 3 significant digits, no exponent from 100 up ("0.0123",
/// "4.5", "412", "1234").
std::string tableNumber(double value);

}  // namespace walk::runner
