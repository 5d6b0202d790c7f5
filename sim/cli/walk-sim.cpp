// walk-sim: runs a simulation scenario (robot, terrain, controller, disturbances) in ODE and
// writes a CSV log and a JSON summary.
//
//   walk-sim run SCENARIO.yaml [--seed N] [--out DIR] [--set key.path=value]...
//                              [--dump-scenario] [--no-log]
//
// Exit status: 0 when the run completed or the robot fell (see the summary), 1 for bad
// arguments or scenario errors, 2 when the simulation diverged or the controller failed.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "walk/core/error.hpp"
#include "walk/models/robots.hpp"
#include "walk/sim/csv_log.hpp"
#include "walk/sim/run_summary.hpp"
#include "walk/sim/scenario.hpp"
#include "walk/sim/simulation.hpp"

namespace {

namespace fs = std::filesystem;

const char* kUsage =
    "usage: walk-sim run SCENARIO.yaml [--seed N] [--out DIR] [--set key.path=value]...\n"
    "                                  [--dump-scenario] [--no-log]\n"
    "  --seed N          sensor-noise seed (overrides the scenario's seed)\n"
    "  --out DIR         output folder for <name>.csv and <name>.json (default: .)\n"
    "  --set k=v         override a scenario key, e.g. --set duration=2\n"
    "  --dump-scenario   print the scenario actually used (all defaults) and exit\n"
    "  --no-log          write the JSON summary only\n";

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

int run(const std::vector<std::string>& args) {
  std::string scenario_path, out_dir = ".";
  std::optional<unsigned long long> seed;
  std::vector<std::string> overrides;
  bool dump = false, log = true;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= args.size()) throw walk::Error(a + ": missing value\n" + kUsage);
      return args[++i];
    };
    if (a == "--seed") {
      const std::string v = value();
      try {
        if (v.empty() || v.find_first_not_of("0123456789") != std::string::npos) {
          throw std::invalid_argument(v);
        }
        seed = std::stoull(v);
      } catch (const std::exception&) {
        throw walk::Error("--seed: expected a non-negative integer, got '" + v + "'");
      }
    } else if (a == "--out") {
      out_dir = value();
    } else if (a == "--set") {
      overrides.push_back(value());
    } else if (a == "--dump-scenario") {
      dump = true;
    } else if (a == "--no-log") {
      log = false;
    } else if (!a.empty() && a[0] == '-') {
      throw walk::Error("unknown option '" + a + "'\n" + kUsage);
    } else if (scenario_path.empty()) {
      scenario_path = a;
    } else {
      throw walk::Error("more than one scenario given ('" + scenario_path + "', '" + a + "')");
    }
  }
  if (scenario_path.empty()) throw walk::Error(std::string("no scenario given\n") + kUsage);

  const auto registry = walk::sim::ControllerRegistry::withBuiltins();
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

  std::printf("%s: %s, %.3f s simulated in %.3f s (%.1fx real time)%s%s\n",
              scenario.name.c_str(), walk::sim::runStatusName(result.status).c_str(),
              result.simulated_time, result.wall_time, result.real_time_factor,
              log ? ", log " : "", log ? csv.c_str() : "");
  if (result.status == walk::sim::RunStatus::Diverged ||
      result.status == walk::sim::RunStatus::ControllerFailed) {
    std::fprintf(stderr, "walk-sim: %s\n", result.message.c_str());
    return 2;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    std::fputs(kUsage, args.empty() ? stderr : stdout);
    return args.empty() ? 1 : 0;
  }
  if (args[0] != "run") {
    std::fprintf(stderr, "walk-sim: unknown command '%s'\n%s", args[0].c_str(), kUsage);
    return 1;
  }
  try {
    return run(std::vector<std::string>(args.begin() + 1, args.end()));
  } catch (const walk::Error& e) {
    std::fprintf(stderr, "walk-sim: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "walk-sim: %s\n", e.what());
    return 1;
  }
}
