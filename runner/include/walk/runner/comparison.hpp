#pragma once
/// \file
/// Runs a comparison: every run of a RunPlan as its own `walk-sim run` process, up to `jobs` at
/// a time, and the result rows made from their JSON summaries (comparison_table.hpp).
///
/// Run cells are one process each; a search cell is a Bisection (bisection.hpp) whose probes
/// run one after the other, while different searches and runs share the slots (searches are
/// started first: they are the longest chains). A run that exits 0 (completed or fell) or 3
/// (diverged, controller failed: a result, not survived) is read from its summary; any other
/// exit (1: bad input, 2: usage, a signal) stops the comparison: the other runs are terminated
/// and a walk::Error names the run, its exit, the end of its log and its command line.
///
/// Rows, one per cell in plan order:
/// - run: status, survived, the metric's value from the summary (or a note that it is
///   missing), the pass verdict of the experiment's rule on the summary's fields (where
///   `survived` falls back to status == completed when the summary has no such field);
/// - search: the probes, the largest surviving value and the smallest failing one, the
///   reported value (the value, or value x push duration for report: impulse), the
///   capturability bound M omega d from the first probe's summary (total_mass, initial_com,
///   initial_support_polygon; a note names the missing ones), and the rule's verdict on the
///   fields value, impulse and bound.

#include <functional>
#include <string>
#include <vector>

#include "walk/runner/comparison_table.hpp"
#include "walk/runner/run_plan.hpp"
#include "walk/runner/summary_fields.hpp"

namespace walk::runner {

/// What a caller sees while the comparison runs.
struct ComparisonProgress {
  /// A run is about to start.
  std::function<void(const RunCommand&)> started;
  /// `done` runs have finished out of at most `total` (total shrinks when a search ends
  /// early).
  std::function<void(int done, int total)> progress;
};

/// Runs every cell of `plan` with up to `jobs` processes; rows in plan order.
std::vector<ResultRow> runComparison(const RunPlan& plan, int jobs,
                                     const ComparisonProgress& progress = {});

/// The row of a run cell from its summary.
ResultRow runRow(const RunPlan& plan, const PlannedCell& cell, const RunCommand& command,
                 const SummaryFields& summary);

/// The row of a search cell from its probes (in the order run), the summary of its first probe
/// (for the bound) and the search's result.
ResultRow searchRow(const RunPlan& plan, const PlannedCell& cell, const std::vector<Probe>& probes,
                    const SummaryFields& first_summary, std::optional<double> largest_survived,
                    std::optional<double> smallest_failed);

}  // namespace walk::runner
