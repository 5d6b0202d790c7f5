// walk-sim: runs a simulation scenario (robot, terrain, controller, disturbances) in ODE and
// writes a CSV log and a JSON summary.
//
//   walk-sim run SCENARIO.yaml [--seed N] [--out DIR] [--set key.path=value]...
//                              [--dump-scenario] [--no-log]
//   walk-sim compare EXPERIMENTS.yaml [--jobs N] [--out DIR] [--seeds 1,2,3] [--list]
//
// compare runs the strategy x experiment x seed matrix of an experiments file
// (walk/runner/experiments.hpp), each run as its own `walk-sim run` process (this program,
// /proc/self/exe) printed as its command line on stderr, with bisection searches for the
// largest survived push; it writes <out>/comparison.csv, comparison.json, comparison.md and
// commands.sh and prints the Markdown table (rows experiments, columns strategies).
//
// Exit status (cli_program.hpp): run: 0 when the run completed or the robot fell (see the
// summary), 1 for scenario or output errors, 2 for command-line errors, 3 when the simulation
// diverged or the controller failed. compare: 0 when every run gave a result (whatever it is),
// 1 for a bad experiments file, a strategy that does not apply to a scenario, or a run that
// failed with exit 1 or 2 or a signal, 2 for command-line errors.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_program.hpp"
#include "walk/core/error.hpp"
#include "walk/models/robots.hpp"
#include "walk/runner/comparison.hpp"
#include "walk/runner/comparison_table.hpp"
#include "walk/runner/controllers.hpp"
#include "walk/runner/walking_controller.hpp"
#include "walk/runner/walking_score.hpp"
#include "walk/runner/quadruped_mpc_controller.hpp"
#include "walk/runner/quadruped_score.hpp"
#include "walk/runner/quadruped_balance_controller.hpp"
#include "walk/runner/quadruped_pose_score.hpp"
#include "walk/runner/experiments.hpp"
#include "walk/runner/run_plan.hpp"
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
                    sim.controller().referenceNames(), scenario.setup.run.log_digits,
                    scenario.setup.run.log_links);
  }
  // A walk is also scored against its plan, from the ground truth (walking_score.hpp).
  std::optional<walk::runner::WalkingScore> walking;
  if (const auto* walker = dynamic_cast<const walk::runner::WalkingController*>(&sim.controller())) {
    const int right = sim.robot().footLink(0), left = sim.robot().footLink(1);
    walking.emplace(walker->loadedPlan(), sim.robot().linkPose(right), sim.robot().linkPose(left),
                    walker->generator().name(), walker->plan().com_height);
    const double t0 = sim.world().time();
    sim.setStepObserver([&walking, right, left, t0](walk::sim::Simulation& s) {
      const double t = s.world().time() - t0;
      walking->observe(t, s.robot().linkPose(right), s.robot().linkPose(left));
      const auto& truth = s.groundTruth();  // of the last control tick
      if (truth.zmp_valid) walking->observeZmp(truth.time - t0, truth.zmp.head<2>());
    });
  }
  // A quadruped run is scored against its command schedule (quadruped_score.hpp).
  std::optional<walk::runner::QuadrupedScore> quadruped;
  if (const auto* q = dynamic_cast<const walk::runner::QuadrupedMpcController*>(&sim.controller())) {
    quadruped.emplace(q->config().commands, scenario.setup.run.duration, 1.0,
                      q->config().observer.estimator.foot_contact_height);
    const double t0 = sim.world().time();
    const double h = scenario.setup.world.time_step;
    sim.setStepObserver([&quadruped, t0, h](walk::sim::Simulation& s) {
      quadruped->observe(s.world().time() - t0, h, s.robot());
    });
  }
  // A standing quadruped's pose tracking against its schedule (quadruped_pose_score.hpp).
  std::optional<walk::runner::QuadrupedPoseScore> pose;
  if (const auto* b =
          dynamic_cast<const walk::runner::QuadrupedBalanceController*>(&sim.controller())) {
    pose.emplace(b->config().commands, scenario.setup.run.duration, 0.4,
                 b->config().observer.estimator.foot_contact_height);
    const double t0 = sim.world().time();
    sim.setStepObserver([&pose, t0](walk::sim::Simulation& s) {
      pose->observe(s.world().time() - t0, s.robot());
    });
  }
  walk::sim::RunResult result;
  {
    ProgressBar bar;
    result = sim.run(csv_log ? &*csv_log : nullptr, [&bar](double f) { bar(f); });
  }
  if (csv_log) csv_log->close();
  std::ofstream out(json);
  std::string extra;
  if (walking) {
    nlohmann::ordered_json w, footprints = nlohmann::ordered_json::array();
    for (const auto& f : walking->footprints()) {
      footprints.push_back({{"step", f.step},
                            {"foot", f.foot == 0 ? "right" : "left"},
                            {"time", f.time},
                            {"position_error", f.position},
                            {"yaw_error", f.yaw},
                            {"height_error", f.height},
                            {"pitch_error", f.pitch}});
    }
    w["steps_planned"] = walking->plannedSteps();
    w["steps_measured"] = walking->footprints().size();
    w["max_landing_error"] = walking->maxPositionError();
    w["max_landing_yaw_error"] = walking->maxYawError();
    w["max_landing_height_error"] = walking->maxHeightError();
    w["max_landing_pitch_error"] = walking->maxPitchError();
    w["final_com_error"] = walking->finalComError(result.final_com);
    w["zmp_error_rms"] = walking->zmpErrorRms();
    w["zmp_error_max"] = walking->zmpErrorMax();
    w["footprints"] = footprints;
    nlohmann::ordered_json e;
    e["walking"] = w;
    extra = e.dump();
  }
  if (quadruped) {
    nlohmann::ordered_json qj, segments = nlohmann::ordered_json::array();
    for (const auto& g : quadruped->segments()) {
      segments.push_back({{"from", g.from},
                          {"to", g.to},
                          {"commanded", {g.commanded.x(), g.commanded.y(), g.commanded.z()}},
                          {"measured", {g.measured.x(), g.measured.y(), g.measured.z()}},
                          {"velocity_error", g.velocity_error},
                          {"yaw_rate_error", g.yaw_rate_error}});
    }
    qj["max_velocity_error"] = quadruped->maxVelocityError();
    qj["max_yaw_rate_error"] = quadruped->maxYawRateError();
    qj["height_error_rms"] = quadruped->heightErrorRms();
    qj["roll_rms"] = quadruped->rollRms();
    qj["pitch_rms"] = quadruped->pitchRms();
    qj["max_tilt"] = quadruped->maxTilt();
    qj["mean_slip"] = quadruped->meanSlip();
    qj["max_slip"] = quadruped->maxSlip();
    qj["stances"] = quadruped->stances();
    qj["distance"] = quadruped->distance();
    qj["cost_of_transport"] = quadruped->costOfTransport();
    qj["segments"] = segments;
    nlohmann::ordered_json e = extra.empty() ? nlohmann::ordered_json::object()
                                             : nlohmann::ordered_json::parse(extra);
    e["quadruped"] = qj;
    extra = e.dump();
  }
  if (pose) {
    nlohmann::ordered_json pj, segments = nlohmann::ordered_json::array();
    for (const auto& g : pose->segments()) {
      segments.push_back(
          {{"from", g.from},
           {"to", g.to},
           {"commanded_rpy", {g.commanded_rpy.x(), g.commanded_rpy.y(), g.commanded_rpy.z()}},
           {"commanded_height", g.commanded_height},
           {"max_rpy_error", {g.max_rpy_error.x(), g.max_rpy_error.y(), g.max_rpy_error.z()}},
           {"max_height_error", g.max_height_error}});
    }
    pj["max_roll_pitch_error"] = pose->maxRollPitchError();
    pj["max_yaw_error"] = pose->maxYawError();
    pj["max_height_error"] = pose->maxHeightError();
    pj["segments"] = segments;
    nlohmann::ordered_json e = extra.empty() ? nlohmann::ordered_json::object()
                                             : nlohmann::ordered_json::parse(extra);
    e["quadruped_pose"] = pj;
    extra = e.dump();
  }
  out << walk::sim::summaryJson(scenario, result, log ? csv : "", extra);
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

/// The options of `walk-sim compare`.
struct CompareOptions {
  std::string experiments;
  std::string out_dir = ".";
  int jobs = 0;  // 0: one per core
  std::vector<unsigned long long> seeds;
  bool list = false;
};

// The command lines of the runs and a bar "[####....] 12/40 runs" on stderr; the bar only on a
// terminal, redrawn under each command line.
class CompareProgress {
 public:
  CompareProgress() : tty_(isatty(STDERR_FILENO) == 1) {}
  void started(const walk::runner::RunCommand& c) {
    if (tty_ && shown_) std::fprintf(stderr, "\r\033[K");
    std::fprintf(stderr, "%s\n", c.shellLine().c_str());
    draw();
  }
  void progress(int done, int total) {
    done_ = done;
    total_ = total;
    draw();
  }
  ~CompareProgress() {
    if (shown_) std::fprintf(stderr, "\n");
  }

 private:
  void draw() {
    if (!tty_ || total_ <= 0) return;
    shown_ = true;
    const int width = 40;
    const int filled = std::clamp(done_ * width / total_, 0, width);
    std::fprintf(stderr, "\r[%s%s] %d/%d runs",
                 std::string(static_cast<std::size_t>(filled), '#').c_str(),
                 std::string(static_cast<std::size_t>(width - filled), '.').c_str(), done_, total_);
    std::fflush(stderr);
  }
  bool tty_;
  bool shown_ = false;
  int done_ = 0, total_ = 0;
};

void writeText(const fs::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  out.close();
  if (!out) throw walk::Error("cannot write '" + path.string() + "'");
}

int compare(const CompareOptions& options) {
  walk::runner::ExperimentsFile file = walk::runner::loadExperiments(options.experiments);
  std::error_code ec;
  const fs::path program = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw walk::Error("cannot find this program (/proc/self/exe): " + ec.message());
  walk::runner::PlanOptions plan_options;
  plan_options.program = program.string();
  plan_options.out_dir = options.out_dir;
  plan_options.seeds = options.seeds;
  plan_options.postures = &shippedPosture;
  const walk::runner::RunPlan plan(std::move(file), plan_options);
  if (options.list) {
    std::cout << plan.listing();
    return walk::cli::kExitOk;
  }
  int jobs = options.jobs;
  if (jobs <= 0) jobs = std::max(1, static_cast<int>(sysconf(_SC_NPROCESSORS_ONLN)));
  const fs::path out(plan.outDir());
  fs::create_directories(out);
  std::string commands = "# walk-sim compare " + plan.file().path + ": the runs in the order run\n";
  std::vector<walk::runner::ResultRow> rows;
  {
    CompareProgress bar;
    walk::runner::ComparisonProgress callbacks;
    callbacks.started = [&](const walk::runner::RunCommand& c) {
      commands += c.shellLine() + "\n";
      bar.started(c);
    };
    callbacks.progress = [&](int done, int total) { bar.progress(done, total); };
    rows = walk::runner::runComparison(plan, jobs, callbacks);
  }
  const std::string table = walk::runner::markdownTable(rows, plan.file(), plan.seeds());
  writeText(out / "comparison.csv", walk::runner::csvTable(rows));
  writeText(out / "comparison.json", walk::runner::jsonResults(rows, plan.file(), plan.seeds()));
  writeText(out / "comparison.md", table);
  writeText(out / "commands.sh", commands);
  std::fprintf(stderr, "walk-sim compare: %zu results in %s (comparison.csv, comparison.json, "
               "comparison.md, commands.sh)\n", rows.size(), out.string().c_str());
  std::cout << table;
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

  CompareOptions compare_options;
  CLI::App* compare_cmd = app.add_subcommand(
      "compare", "run the strategy x experiment x seed matrix of an experiments file, one process "
                 "per run; CSV, JSON and a Markdown table");
  compare_cmd
      ->add_option("EXPERIMENTS.yaml", compare_options.experiments,
                   "experiments file (walk/runner/experiments.hpp, sim/README.md)")
      ->required();
  compare_cmd->add_option("--jobs", compare_options.jobs, "runs at a time (default: one per core)")
      ->type_name("N")
      ->check(walk::cli::wholeNumber(1, 4096, "a whole number from 1 to 4096"));
  compare_cmd->add_option("--out", compare_options.out_dir,
                          "output folder: comparison.csv/.json/.md, commands.sh, runs/<id>/ "
                          "(default: .)")
      ->type_name("DIR");
  std::string seeds_text;
  auto* seeds_opt = compare_cmd->add_option("--seeds", seeds_text,
                                            "seeds to run instead of the file's, e.g. 1,2,3")
                        ->type_name("LIST");
  compare_cmd->add_flag("--list", compare_options.list,
                        "print every run's command line (a shell script) and exit");

  if (argc > 1 && argv[1][0] != '-' && std::string(argv[1]) != "run" &&
      std::string(argv[1]) != "compare") {
    return walk::cli::usageError(app, "unknown command '" + walk::cli::shortened(argv[1]) +
                                          "' (expected run or compare)");
  }
  if (const auto exit = walk::cli::parse(app, argc, argv)) return *exit;
  if (compare_cmd->parsed()) {
    if (seeds_opt->count() > 0) {
      try {
        compare_options.seeds = walk::runner::parseSeedList(seeds_text);
      } catch (const walk::Error& e) {
        return walk::cli::usageError(*compare_cmd, e.what());
      }
    }
    try {
      return compare(compare_options);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "walk-sim compare: %s\n", e.what());
      return walk::cli::kExitInput;
    }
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
