#pragma once
/// \file
/// Experiments files: the strategy x experiment x seed matrix that `walk-sim compare` runs.
///
/// \code{.yaml}
///   # biped_hold.experiments.yaml
///   seeds: [1, 2]                 # every cell of the matrix once per seed (--seed N)
///   strategies:                   # the table's columns: scenario overrides per strategy
///     - name: hold_stiff          # [A-Za-z0-9_-]+, unique
///       set: {controller: {type: hold, config: {kp: 3000, kd: 300}}}
///     - name: hold_soft
///       set: {controller.config.kp: 300, controller.config.kd: 10}
///   experiments:                  # the table's rows
///     - name: quiet_standing
///       scenario: ../biped_push_hold.yaml   # relative to this file
///       set: {duration: 10, disturbances: []}
///       metric: max_com_displacement        # a field of the run's JSON summary (key path)
///       unit: m                             # optional; known for the summary's fields
///       pass: {survived: true}              # pass_rule.hpp; default {survived: true}
///     - name: push_forward
///       scenario: ../biped_push_hold.yaml
///       set: {duration: 2.5}
///       search:                             # bisection: the largest value that survives
///         key: disturbances[0].magnitude    # the scenario key varied (--set syntax)
///         low: 0                            # must survive (probed first)
///         high: 600                         # should fail (probed second)
///         tolerance: 5                      # stop when the bracket is at most this wide
///         report: impulse                   # value | impulse (value x that push's duration)
///       bound: capturability                # none | capturability: M omega d beside it
///       pass: {impulse: {min: 10}}          # optional; fields value, impulse, bound
///     (a search may also say `survive: {field: rule}`: a probe survives only if it survived and
///     meets the rule, e.g. survive: {walking.max_landing_error: {max: 0.01}})
/// \endcode
///
/// `set` maps scenario key paths, as `walk-sim run --set` takes them ("controller.config.kp",
/// "disturbances[0].start"), to YAML values: a scalar, a list or a map, which replaces the
/// scenario's node at that path whole (so `controller: {type: hold}` drops the scenario's
/// controller config, while `controller.config.kp: 300` changes one gain). In a flow map
/// (`{...}`) a key with brackets must be quoted: `{"disturbances[0].start": 2}`. A run applies
/// the strategy's set, then the experiment's, then the searched key, in that order, so the
/// experiment's conditions win over the strategy's. Every override must be read by the scenario
/// loader: one that the scenario does not have (a controller gain of another controller) is an
/// error naming the strategy, the experiment and the key (run_plan.hpp checks this before any
/// run starts).
///
/// A search runs one bisection per strategy and seed: the probes are runs with the key set to
/// the probed value; a probe survives when the summary's `survived` is true (or, in summaries
/// without that field, when the status is `completed`). Bisection assumes survival is monotone
/// in the value (bisection.hpp). `report: impulse` needs the key `disturbances[<i>].magnitude`
/// and reports value x `disturbances[<i>].duration` [N s]; `bound: capturability` needs
/// `report: impulse` (capturability_bound.hpp).
///
/// Every key is checked strictly (walk::ConfigNode): unknown keys, missing required keys,
/// wrong types and bad ranges throw walk::Error naming the file, line and key path
/// (`experiments[1].search.high`).

#include <optional>
#include <string>
#include <vector>

#include "walk/runner/pass_rule.hpp"

namespace walk::runner {

/// One scenario override: a key path and its value as one-line (flow) YAML.
struct Override {
  std::string key;    ///< "controller.config.kp"
  std::string value;  ///< "300", "[]", "{type: hold, config: {kp: 300, kd: 10}}"
  /// The `--set` argument "key=value".
  std::string assignment() const { return key + "=" + value; }
};

/// A column of the table: overrides that select and tune a controller.
struct Strategy {
  std::string name;
  std::vector<Override> set;
  std::string location;  ///< "file:line" of the strategy, for errors
};

/// A bisection over one scenario key.
struct Search {
  enum class Report { Value, Impulse };
  std::string key;          ///< scenario key path ("disturbances[0].magnitude")
  double low = 0.0;         ///< lower end (probed first; should survive)
  double high = 0.0;        ///< upper end (probed second; should fail)
  double tolerance = 0.0;   ///< final bracket width (> 0, < high - low)
  Report report = Report::Value;
  int disturbance = -1;     ///< i of disturbances[i].magnitude for Report::Impulse
  /// What a probe must meet besides `survived` to count as surviving (key survive, a pass rule
  /// on summary fields, e.g. {walking.max_landing_error: {max: 0.01}}); empty: survived only.
  PassRule survive;
};

/// The reference printed beside a search's result.
enum class Bound { None, Capturability };

/// A row of the table: a scenario with overrides, measured by a metric or by a search.
struct Experiment {
  std::string name;
  std::string scenario;          ///< absolute path of the scenario file
  std::vector<Override> set;
  std::string metric;            ///< summary field (run experiments only)
  std::string unit;              ///< of the metric or the reported value ("m", "N·s")
  PassRule pass;                 ///< run experiments default to {survived: true}
  std::optional<Search> search;  ///< a search experiment
  Bound bound = Bound::None;
  std::string location;          ///< "file:line" of the experiment, for errors
};

/// A loaded experiments file.
struct ExperimentsFile {
  std::string path;
  std::vector<unsigned long long> seeds;
  std::vector<Strategy> strategies;
  std::vector<Experiment> experiments;
};

/// The unit shown for a summary field: "m" for displacements, "rad" for tilts, "s" for times,
/// "N m" for torque_rms, "" if unknown.
std::string knownUnit(const std::string& field);

/// Loads an experiments file strictly; scenario paths are resolved against its folder and must
/// exist.
ExperimentsFile loadExperiments(const std::string& path);

/// Experiments text (not a file) for tests; `source` names it in errors and scenario paths are
/// resolved against `directory`.
ExperimentsFile parseExperiments(const std::string& yaml, const std::string& source,
                                 const std::string& directory);

/// Parses "1,2,3" (the --seeds option): whole numbers, at least one, no repeats.
std::vector<unsigned long long> parseSeedList(const std::string& text);

}  // namespace walk::runner
