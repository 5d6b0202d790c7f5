#include "walk/runner/run_plan.hpp"

#include <charconv>
#include <filesystem>

#include "walk/core/error.hpp"
#include "walk/runner/bisection.hpp"
#include "walk/runner/controllers.hpp"

namespace walk::runner {

namespace {

namespace fs = std::filesystem;

std::vector<std::string> assignments(const std::vector<Override>& set) {
  std::vector<std::string> out;
  for (const Override& o : set) out.push_back(o.assignment());
  return out;
}

std::vector<std::string> cellOverrides(const Strategy* strategy, const Experiment& e,
                                       std::optional<double> value) {
  std::vector<std::string> out;
  if (strategy != nullptr) out = assignments(strategy->set);
  for (const std::string& a : assignments(e.set)) out.push_back(a);
  if (e.search && value) out.push_back(e.search->key + "=" + formatValue(*value));
  return out;
}

ScenarioFacts factsOf(const sim::Scenario& s) {
  ScenarioFacts f;
  f.name = s.name;
  f.gravity = s.setup.world.gravity.norm();
  f.ground_height = s.setup.world.terrain.height;
  for (const sim::Push& p : s.setup.pushes) {
    f.push_directions.push_back(p.direction);
    f.push_durations.push_back(p.duration);
  }
  return f;
}

}  // namespace

std::string shellQuote(const std::string& text) {
  if (!text.empty() &&
      text.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789"
                             "_-./=:,+@%") == std::string::npos) {
    return text;
  }
  std::string q = "'";
  for (const char c : text) {
    if (c == '\'') {
      q += "'\\''";
    } else {
      q += c;
    }
  }
  return q + "'";
}

std::string formatValue(double value) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, value);
  return std::string(buf, r.ptr);
}

std::string RunCommand::shellLine() const {
  std::string line;
  for (const std::string& a : argv) line.append(line.empty() ? "" : " ").append(shellQuote(a));
  return line;
}

RunPlan::RunPlan(ExperimentsFile file, PlanOptions options)
    : file_(std::move(file)), options_(std::move(options)) {
  std::error_code ec;
  out_dir_ = fs::absolute(options_.out_dir, ec).lexically_normal().string();
  seeds_ = options_.seeds.empty() ? file_.seeds : options_.seeds;
  const sim::ControllerRegistry registry = controllerRegistry();
  const auto load = [&](const Experiment& e, const std::vector<std::string>& overrides) {
    return sim::loadScenario(e.scenario, registry, options_.postures, overrides);
  };
  for (std::size_t ei = 0; ei < file_.experiments.size(); ++ei) {
    const Experiment& e = file_.experiments[ei];
    // The experiment on its own (and a search at both ends of its range).
    try {
      if (e.search) {
        load(e, cellOverrides(nullptr, e, e.search->low));
        load(e, cellOverrides(nullptr, e, e.search->high));
      } else {
        load(e, cellOverrides(nullptr, e, std::nullopt));
      }
    } catch (const Error& err) {
      throw Error(e.location + ": experiment '" + e.name + "' does not apply to its scenario: " +
                  err.what());
    }
    for (std::size_t si = 0; si < file_.strategies.size(); ++si) {
      const Strategy& s = file_.strategies[si];
      ScenarioFacts facts;
      try {
        facts = factsOf(load(e, cellOverrides(&s, e, e.search ? std::optional(e.search->low)
                                                              : std::nullopt)));
      } catch (const Error& err) {
        throw Error(s.location + ": strategy '" + s.name + "' does not apply to experiment '" +
                    e.name + "' (" + e.location + "): " + err.what());
      }
      if (e.search && e.search->report == Search::Report::Impulse &&
          static_cast<std::size_t>(e.search->disturbance) >= facts.push_durations.size()) {
        throw Error(e.location + ": experiment '" + e.name + "': search.key " + e.search->key +
                    ": the scenario has " + std::to_string(facts.push_durations.size()) +
                    " disturbances with strategy '" + s.name + "'");
      }
      for (const unsigned long long seed : seeds_) {
        PlannedCell cell;
        cell.experiment = ei;
        cell.strategy = si;
        cell.seed = seed;
        cell.id = e.name + "." + s.name + ".s" + std::to_string(seed);
        cell.facts = facts;
        cells_.push_back(std::move(cell));
      }
    }
  }
}

RunCommand RunPlan::command(const PlannedCell& cell, std::optional<double> value,
                            int probe) const {
  const Experiment& e = file_.experiments[cell.experiment];
  const Strategy& s = file_.strategies[cell.strategy];
  RunCommand c;
  c.id = cell.id + (probe >= 0 ? ".p" + std::to_string(probe) : std::string());
  c.out_dir = (fs::path(out_dir_) / "runs" / c.id).string();
  c.summary_path = (fs::path(c.out_dir) / (cell.facts.name + ".json")).string();
  c.argv = {options_.program, "run", e.scenario, "--seed", std::to_string(cell.seed)};
  for (const std::string& a : cellOverrides(&s, e, value)) {
    c.argv.push_back("--set");
    c.argv.push_back(a);
  }
  c.argv.insert(c.argv.end(), {"--out", c.out_dir, "--no-log"});
  return c;
}

int RunPlan::maxRuns() const {
  int n = 0;
  for (const PlannedCell& cell : cells_) {
    const Experiment& e = file_.experiments[cell.experiment];
    n += e.search ? Bisection::maxProbes(e.search->low, e.search->high, e.search->tolerance) : 1;
  }
  return n;
}

std::string RunPlan::listing() const {
  std::string out = "# walk-sim compare " + file_.path + ": " + std::to_string(cells_.size()) +
                    " cells, at most " + std::to_string(maxRuns()) + " runs\n";
  for (const PlannedCell& cell : cells_) {
    const Experiment& e = file_.experiments[cell.experiment];
    if (!e.search) {
      out += command(cell).shellLine() + "\n";
      continue;
    }
    const Search& s = *e.search;
    out += "# " + cell.id + ": bisection of " + s.key + " over [" + formatValue(s.low) + ", " +
           formatValue(s.high) + "] to " + formatValue(s.tolerance) + ", at most " +
           std::to_string(Bisection::maxProbes(s.low, s.high, s.tolerance)) +
           " probes in order (low, high, then midpoints of the bracket); the first:\n";
    out += command(cell, s.low, 0).shellLine() + "\n";
  }
  return out;
}

}  // namespace walk::runner
