#pragma once
/// \file
/// The run list of a comparison: every experiment x strategy x seed cell, checked against its
/// scenario before anything runs, and the `walk-sim run` command line of each run.
///
/// A run is one process,
///
///   <program> run <scenario> --seed <N> --set <strategy set>... --set <experiment set>...
///             [--set <search key>=<value>] --out <out>/runs/<id> --no-log
///
/// with id `<experiment>.<strategy>.s<seed>` (a search's probes `<...>.p<k>`, k = 0, 1, ...),
/// which writes `<out>/runs/<id>/<scenario name>.json`. The command alone reproduces the run
/// (the same seed and overrides give the same summary but for its wall time), so the list can
/// go to a cluster scheduler; a search's probes depend on the previous ones and run in order.
///
/// Construction loads every cell's scenario in this process with the same overrides (and a
/// search's key at its low and high ends), through the registry of walk-sim's controllers:
/// an override the scenario does not read, a bad value or a missing push is a walk::Error that
/// names the experiment (and the strategy, when its overrides are the cause), the experiments
/// file's line and the scenario's key.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "walk/runner/experiments.hpp"
#include "walk/sim/scenario.hpp"

namespace walk::runner {

/// What the comparison needs to know of a cell's scenario.
struct ScenarioFacts {
  std::string name;             ///< scenario name: the summary is <name>.json
  double gravity = 0.0;         ///< |world.gravity| [m/s^2]
  double ground_height = 0.0;   ///< terrain.height [m]
  /// disturbances[i]: direction (world) and duration [s].
  std::vector<Eigen::Vector3d> push_directions;
  std::vector<double> push_durations;
};

/// One cell of the matrix for one seed.
struct PlannedCell {
  std::size_t experiment = 0;  ///< index into ExperimentsFile::experiments
  std::size_t strategy = 0;    ///< index into ExperimentsFile::strategies
  unsigned long long seed = 0;
  std::string id;              ///< "<experiment>.<strategy>.s<seed>"
  ScenarioFacts facts;
};

/// One `walk-sim run` process.
struct RunCommand {
  std::string id;                 ///< cell id, "<cell id>.p<k>" for probe k of a search
  std::vector<std::string> argv;  ///< argv[0] is the program
  std::string out_dir;            ///< <out>/runs/<id>
  std::string summary_path;       ///< <out_dir>/<scenario name>.json
  /// The command as one POSIX shell line (arguments quoted where needed).
  std::string shellLine() const;
};

/// How to build the plan.
struct PlanOptions {
  std::string program;                     ///< the walk-sim program to run (absolute path)
  std::string out_dir = ".";               ///< comparison folder; runs go to <out_dir>/runs/
  std::vector<unsigned long long> seeds;   ///< replaces the file's seeds when not empty
  sim::PostureResolver postures;           ///< robot.posture names (walk-sim's)
};

class RunPlan {
 public:
  /// Checks every cell (see the file comment); walk::Error on the first bad one.
  RunPlan(ExperimentsFile file, PlanOptions options);

  const ExperimentsFile& file() const { return file_; }
  const std::vector<unsigned long long>& seeds() const { return seeds_; }
  /// Cells in table order: experiment, then strategy, then seed.
  const std::vector<PlannedCell>& cells() const { return cells_; }
  /// The comparison folder (absolute).
  const std::string& outDir() const { return out_dir_; }

  /// The run of a cell; for a search, probe `probe` with the key set to `value`.
  RunCommand command(const PlannedCell& cell, std::optional<double> value = std::nullopt,
                     int probe = -1) const;
  /// Runs the comparison will take at most: one per run cell, Bisection::maxProbes per search.
  int maxRuns() const;
  /// Every run's command line, one per line, as a shell script: a run cell's command; for a
  /// search a comment ("# <id>: bisection of <key> over [low, high] to <tol>, ...") and its first
  /// probe (the later probes' values depend on the earlier results).
  std::string listing() const;

 private:
  ExperimentsFile file_;
  PlanOptions options_;
  std::string out_dir_;
  std::vector<unsigned long long> seeds_;
  std::vector<PlannedCell> cells_;
};

/// `text` quoted for a POSIX shell when it has characters the shell would interpret.
std::string shellQuote(const std::string& text);
/// A number as the shortest text that reads back exactly ("300", "337.5", "0.1").
std::string formatValue(double value);

}  // namespace walk::runner
