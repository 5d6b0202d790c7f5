#include "walk/runner/comparison.hpp"

#include <algorithm>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "walk/core/error.hpp"
#include "walk/runner/bisection.hpp"
#include "walk/runner/capturability_bound.hpp"
#include "walk/runner/process_pool.hpp"

namespace walk::runner {

namespace {

namespace fs = std::filesystem;

void addNote(std::string& note, const std::string& text) {
  if (note.find(text) != std::string::npos) return;
  note.append(note.empty() ? "" : "; ").append(text);
}

// The last `lines` lines of a log.
std::string logTail(const std::string& path, int lines = 8) {
  std::ifstream in(path);
  std::vector<std::string> all;
  for (std::string line; std::getline(in, line);) all.push_back(line);
  std::string tail;
  const std::size_t from = all.size() > static_cast<std::size_t>(lines) ? all.size() - lines : 0;
  for (std::size_t i = from; i < all.size(); ++i) tail += "\n  " + all[i];
  return tail;
}

// One cell being run: a single run, or a search advancing probe by probe.
struct Task {
  const PlannedCell* cell = nullptr;
  std::optional<Bisection> bisection;
  std::vector<Probe> probes;
  std::optional<SummaryFields> first_summary;
  RunCommand current;
  bool running = false;
  bool done = false;
  std::size_t row = 0;
};

}  // namespace

ResultRow runRow(const RunPlan& plan, const PlannedCell& cell, const RunCommand& command,
                 const SummaryFields& summary) {
  const Experiment& e = plan.file().experiments[cell.experiment];
  ResultRow r;
  r.experiment = e.name;
  r.strategy = plan.file().strategies[cell.strategy].name;
  r.seed = cell.seed;
  r.status = summary.status();
  r.survived = summary.survived(&r.survived_derived);
  r.metric = e.metric;
  r.unit = e.unit;
  const FieldValue metric = summary.field(e.metric);
  if (const double* d = std::get_if<double>(&metric)) {
    r.value = *d;
  } else if (std::holds_alternative<std::monostate>(metric)) {
    addNote(r.note, e.metric + " missing from the summary");
  } else {
    addNote(r.note, e.metric + " is not a number in the summary");
  }
  if (!e.pass.empty()) {
    const bool survived = r.survived;
    const PassVerdict v = e.pass.evaluate([&](const std::string& field) -> FieldValue {
      if (field == "survived") return survived;  // with the documented fallback
      return summary.field(field);
    });
    r.pass = v.pass;
    r.pass_reason = v.reason;
  }
  r.command = command.shellLine();
  return r;
}

ResultRow searchRow(const RunPlan& plan, const PlannedCell& cell, const std::vector<Probe>& probes,
                    const SummaryFields& first, std::optional<double> largest_survived,
                    std::optional<double> smallest_failed) {
  const Experiment& e = plan.file().experiments[cell.experiment];
  const Search& s = *e.search;
  ResultRow r;
  r.experiment = e.name;
  r.strategy = plan.file().strategies[cell.strategy].name;
  r.seed = cell.seed;
  r.search = true;
  r.status = "searched";
  r.survived = largest_survived.has_value();
  first.survived(&r.survived_derived);
  r.metric = s.report == Search::Report::Impulse ? "impulse" : "value";
  r.unit = e.unit;
  r.search_key = s.key;
  r.low = s.low;
  r.high = s.high;
  r.searched_value = largest_survived;
  r.failed_value = smallest_failed;
  r.probes = probes;
  const double duration = s.report == Search::Report::Impulse
                              ? cell.facts.push_durations[static_cast<std::size_t>(s.disturbance)]
                              : 1.0;
  if (largest_survived) r.value = *largest_survived * duration;
  if (e.bound == Bound::Capturability) {
    std::vector<std::string> missing;
    const FieldValue mass = first.field("total_mass");
    const auto com = first.vector3("initial_com");
    const auto polygon = first.points2("initial_support_polygon");
    if (!std::holds_alternative<double>(mass)) missing.push_back("total_mass");
    if (!com) missing.push_back("initial_com");
    if (!polygon) missing.push_back("initial_support_polygon");
    if (!missing.empty()) {
      std::string list;
      for (const std::string& m : missing) list.append(list.empty() ? "" : ", ").append(m);
      addNote(r.note, "no capturability bound: the summaries lack " + list);
    } else {
      std::string why;
      const auto bound = capturabilityBound(
          std::get<double>(mass), *com, *polygon, cell.facts.ground_height,
          cell.facts.push_directions[static_cast<std::size_t>(s.disturbance)],
          cell.facts.gravity, &why);
      if (bound) {
        r.bound = bound->impulse;
        r.bound_distance = bound->distance;
      } else {
        addNote(r.note, "no capturability bound for " + e.name + ": " + why);
      }
    }
  }
  if (!e.pass.empty()) {
    const PassVerdict v = e.pass.evaluate([&](const std::string& field) -> FieldValue {
      if (field == "value" && largest_survived) return *largest_survived;
      if (field == "impulse" && s.report == Search::Report::Impulse && r.value) return *r.value;
      if (field == "bound" && r.bound) return *r.bound;
      return std::monostate{};
    });
    r.pass = v.pass;
    r.pass_reason = v.reason;
  }
  // The command of the result: the largest surviving probe's, else the first.
  r.command = probes.empty() ? std::string() : probes.front().command;
  for (const Probe& p : probes)
    if (largest_survived && p.survived && p.value == *largest_survived) r.command = p.command;
  return r;
}

std::vector<ResultRow> runComparison(const RunPlan& plan, int jobs,
                                     const ComparisonProgress& progress) {
  const auto& cells = plan.cells();
  std::vector<ResultRow> rows(cells.size());
  std::vector<Task> tasks(cells.size());
  for (std::size_t i = 0; i < cells.size(); ++i) {
    tasks[i].cell = &cells[i];
    tasks[i].row = i;
    const Experiment& e = plan.file().experiments[cells[i].experiment];
    if (e.search) tasks[i].bisection.emplace(e.search->low, e.search->high, e.search->tolerance);
  }
  // Searches first: they are the long sequential chains.
  std::stable_partition(tasks.begin(), tasks.end(),
                        [](const Task& t) { return t.bisection.has_value(); });
  int total = plan.maxRuns(), finished = 0;
  std::map<pid_t, Task*> by_pid;
  ProcessPool pool(jobs);
  const auto launch = [&](Task& t) {
    const std::optional<double> value = t.bisection ? t.bisection->next() : std::nullopt;
    t.current = plan.command(*t.cell, value, t.bisection ? t.bisection->probes() : -1);
    fs::create_directories(t.current.out_dir);
    std::error_code ec;
    fs::remove(t.current.summary_path, ec);  // never read a summary of an earlier comparison
    if (progress.started) progress.started(t.current);
    const pid_t pid = pool.start(t.current.argv, (fs::path(t.current.out_dir) / "walk-sim.log").string());
    by_pid[pid] = &t;
    t.running = true;
  };
  if (progress.progress) progress.progress(0, total);
  std::size_t remaining = tasks.size();
  while (remaining > 0) {
    for (Task& t : tasks) {
      if (pool.full()) break;
      if (!t.running && !t.done) launch(t);
    }
    const ProcessPool::Exit exit = pool.waitAny();
    Task& t = *by_pid.at(exit.pid);
    by_pid.erase(exit.pid);
    t.running = false;
    ++finished;
    const std::string log = (fs::path(t.current.out_dir) / "walk-sim.log").string();
    if (exit.exit_code != 0 && exit.exit_code != 3) {
      pool.terminateAll();
      const std::string how = exit.signal != 0
                                  ? "was killed by signal " + std::to_string(exit.signal) + " (" +
                                        std::string(strsignal(exit.signal)) + ")"
                                  : "exited with status " + std::to_string(exit.exit_code);
      throw Error("run " + t.current.id + " " + how + "; its log " + log + " ends:" +
                  logTail(log) + "\ncommand: " + t.current.shellLine());
    }
    SummaryFields summary = [&] {
      try {
        return SummaryFields::load(t.current.summary_path);
      } catch (const Error& e) {
        pool.terminateAll();
        throw Error("run " + t.current.id + " exited " + std::to_string(exit.exit_code) +
                    " but wrote no readable summary (" + e.what() + "); command: " +
                    t.current.shellLine());
      }
    }();
    if (!t.bisection) {
      rows[t.row] = runRow(plan, *t.cell, t.current, summary);
      t.done = true;
    } else {
      const double value = *t.bisection->next();
      const Experiment& searched = plan.file().experiments[t.cell->experiment];
      bool survived = summary.survived();
      if (survived && !searched.search->survive.empty()) {
        survived = searched.search->survive
                       .evaluate([&](const std::string& field) -> FieldValue {
                         return summary.field(field);
                       })
                       .pass;
      }
      if (!t.first_summary) t.first_summary = summary;
      t.probes.push_back({value, survived, summary.status(), t.current.shellLine()});
      t.bisection->report(survived);
      if (t.bisection->done()) {
        const Experiment& e = plan.file().experiments[t.cell->experiment];
        total -= Bisection::maxProbes(e.search->low, e.search->high, e.search->tolerance) -
                 t.bisection->probes();
        rows[t.row] = searchRow(plan, *t.cell, t.probes, *t.first_summary,
                                t.bisection->largestSurvived(), t.bisection->smallestFailed());
        t.done = true;
      }
    }
    if (t.done) --remaining;
    if (progress.progress) progress.progress(finished, total);
  }
  return rows;
}

}  // namespace walk::runner
