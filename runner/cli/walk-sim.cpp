// walk-sim: runs a simulation scenario (robot, terrain, controller, disturbances) in ODE and
// writes a CSV log and a JSON summary.
//
//   walk-sim run SCENARIO.yaml [--seed N] [--out DIR] [--set key.path=value]...
//                              [--dump-scenario] [--no-log]
//   walk-sim compare ...       (not implemented yet: no balance strategies to compare)
//
// Exit status (cli_program.hpp): 0 when the run completed or the robot fell (see the summary),
// 1 for scenario or output errors, 2 for command-line errors, 3 when the simulation diverged or
// the controller failed.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "cli_program.hpp"
#include "walk/core/error.hpp"
#include "walk/models/robots.hpp"
#include "walk/runner/controllers.hpp"
#include "walk/sim/csv_log.hpp"
#include "walk/sim/run_summary.hpp"
#include "walk/sim/scenario.hpp"
#include "walk/sim/simulation.hpp"

namespace {

namespace fs = std::filesystem;

// Postures of the shipped robots (walk::models).
std::optional<walk::sim::Posture> shippedPosture(const std::string& name,
                                                 const std::string& urdf) {
  if (name != "nominal") return std::nullopt;
  const auto p = walk::robots::shippedNominalPosture(urdf);
  if (!p) return std::nullopt;
  return walk::sim::Posture{p->q, p->base_height};
}

// A progress bar on stderr, shown only on a terminal and once the run has taken a second.
class ProgressBar {
 public:
  ProgressBar() : tty_(isatty(STDERR_FILENO) == 1), start_(std::chrono::steady_clock::now()) {}
  void operator()(double fraction) {
    if (!tty_) return;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    if (elapsed < 1.0) return;
    shown_ = true;
    const int width = 40, filled = static_cast<int>(fraction * width);
    std::fprintf(stderr, "\r[%s%s] %3d%%", std::string(static_cast<std::size_t>(filled), '#').c_str(),
                 std::string(static_cast<std::size_t>(width - filled), '.').c_str(),
                 static_cast<int>(100 * fraction));
    std::fflush(stderr);
  }
  ~ProgressBar() {
    if (shown_) std::fprintf(stderr, "\n");
  }

 private:
  bool tty_;
  bool shown_ = false;
  std::chrono::steady_clock::time_point start_;
};

/// The options of `walk-sim run`.
struct RunOptions {
  std::string scenario;
  std::string out_dir = ".";
  std::optional<unsigned long long> seed;
  std::vector<std::string> overrides;
  bool dump = false;
  bool no_log = false;
};

int run(const RunOptions& options) {
  const std::string& scenario_path = options.scenario;
  const std::string& out_dir = options.out_dir;
  const auto& seed = options.seed;
  const auto& overrides = options.overrides;
  const bool dump = options.dump, log = !options.no_log;
  const auto registry = walk::runner::controllerRegistry();
  walk::sim::Scenario scenario =
      walk::sim::loadScenario(scenario_path, registry, &shippedPosture, overrides);
  if (seed) scenario.setup.seed = *seed;
  if (dump) {
    std::cout << walk::sim::dumpScenario(scenario);
    return 0;
  }

  fs::create_directories(out_dir);
  const std::string csv = (fs::path(out_dir) / (scenario.name + ".csv")).string();
  const std::string json = (fs::path(out_dir) / (scenario.name + ".json")).string();
  walk::sim::Simulation sim(scenario.setup, std::move(scenario.controller));
  std::optional<walk::sim::CsvLog> csv_log;
  if (log) {
    csv_log.emplace(csv, sim.robot().jointNames(), sim.robot().feet(),
                    sim.controller().referenceNames(), scenario.setup.run.log_digits);
  }
  walk::sim::RunResult result;
  {
    ProgressBar bar;
    result = sim.run(csv_log ? &*csv_log : nullptr, [&bar](double f) { bar(f); });
  }
  if (csv_log) csv_log->close();
  std::ofstream out(json);
  out << walk::sim::summaryJson(scenario, result, log ? csv : "");
  out.close();
  if (!out) throw walk::Error("cannot write '" + json + "'");

  std::printf("%s: %s, %.3f s simulated in %.3f s (%.1fx real time), robot %s%s%s\n",
              scenario.name.c_str(), walk::sim::runStatusName(result.status).c_str(),
              result.simulated_time, result.wall_time, result.real_time_factor,
              scenario.setup.robot.urdf.c_str(), log ? ", log " : "", log ? csv.c_str() : "");
  if (result.status == walk::sim::RunStatus::Diverged ||
      result.status == walk::sim::RunStatus::ControllerFailed) {
    std::fprintf(stderr, "walk-sim: %s\n", result.message.c_str());
    return walk::cli::kExitRunFailed;
  }
  return walk::cli::kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("Runs simulation scenarios (robot, terrain, controller, disturbances) in ODE.",
               "walk-sim");
  walk::cli::configure(app);
  app.require_subcommand(1);
  app.footer(walk::cli::exitCodesHelp());

  RunOptions options;
  CLI::App* run_cmd = app.add_subcommand(
      "run", "run one scenario: CSV log <name>.csv and JSON summary <name>.json in --out");
  run_cmd->add_option("SCENARIO.yaml", options.scenario, "scenario file (sim/README.md)")
      ->required();
  unsigned long long seed = 0;
  auto* seed_opt =
      run_cmd->add_option("--seed", seed, "sensor-noise seed (overrides the scenario's seed)")
          ->type_name("N")
          ->check(walk::cli::wholeNumber(0, ~0ull, "a non-negative integer"));
  run_cmd->add_option("--out", options.out_dir, "output folder for <name>.csv and <name>.json "
                                                "(default: .)")
      ->type_name("DIR");
  run_cmd->add_option("--set", options.overrides,
                      "override a scenario key (repeatable), e.g. --set duration=2")
      ->type_name("KEY.PATH=VALUE")
      ->allow_extra_args(false);
  run_cmd->add_flag("--dump-scenario", options.dump,
                    "print the scenario actually used (all defaults) and exit");
  run_cmd->add_flag("--no-log", options.no_log, "write the JSON summary only");

  CLI::App* compare_cmd = app.add_subcommand(
      "compare", "compare balance strategies over scenarios and seeds (not implemented yet)");
  compare_cmd->allow_extras();

  if (argc > 1 && argv[1][0] != '-' && std::string(argv[1]) != "run" &&
      std::string(argv[1]) != "compare") {
    return walk::cli::usageError(app, "unknown command '" + walk::cli::shortened(argv[1]) +
                                          "' (expected run or compare)");
  }
  if (const auto exit = walk::cli::parse(app, argc, argv)) return *exit;
  if (compare_cmd->parsed()) {
    std::fprintf(stderr,
                 "walk-sim compare: not implemented yet: no balance strategies are registered to "
                 "compare; run each scenario with 'walk-sim run'\n");
    return walk::cli::kExitInput;
  }
  if (seed_opt->count() > 0) options.seed = seed;
  for (const std::string& s : options.overrides) {
    if (s.find('=') == std::string::npos) {
      return walk::cli::usageError(*run_cmd, "--set: expected key.path=value, got '" +
                                                 walk::cli::shortened(s) + "'");
    }
  }
  try {
    return run(options);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "walk-sim: %s\n", e.what());
    return walk::cli::kExitInput;
  }
}
