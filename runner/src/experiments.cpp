#include "walk/runner/experiments.hpp"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <regex>
#include <set>

#include "walk/core/config/config_file.hpp"
#include "walk/core/error.hpp"

namespace walk::runner {

namespace {

namespace fs = std::filesystem;

// More probes than this per search is a typo in low, high or tolerance.
constexpr double kMaxBisectionRatio = 1 << 20;

std::string shortest(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

bool plainKey(const std::string& key) {
  if (key.empty()) return false;
  for (const char c : key) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '-' || c == '.';
    if (!ok) return false;
  }
  const char f = key.front();
  return !(f == '-' || f == '.' || (f >= '0' && f <= '9'));
}

std::string quotedKey(const std::string& key) {
  if (plainKey(key)) return key;
  std::string s = "\"";
  for (const char c : key) {
    if (c == '"' || c == '\\') s += '\\';
    s += c;
  }
  return s + "\"";
}

// A node as one line of flow YAML: scalars as the configuration writer writes them (quoted
// where a plain scalar would read differently), lists as [a, b], maps as {k: v}.
std::string flowYaml(const ConfigNode& node) {
  if (node.isSequence()) {
    std::string s = "[";
    for (std::size_t i = 0; i < node.size(); ++i) {
      s.append(i > 0 ? ", " : "").append(flowYaml(node[i]));
    }
    return s + "]";
  }
  if (node.isMap()) {
    std::string s = "{";
    bool first = true;
    for (const std::string& key : node.keys()) {
      s.append(first ? "" : ", ").append(quotedKey(key) + ": " + flowYaml(node.child(key)));
      first = false;
    }
    return s + "}";
  }
  std::string text = node.toYaml();
  while (!text.empty() && text.back() == '\n') text.pop_back();
  return text;
}

std::vector<Override> loadOverrides(const ConfigNode& set) {
  set.expectMap();
  std::vector<Override> out;
  for (const std::string& key : set.keys()) {
    const ConfigNode value = set.child(key);
    if (!ConfigFile::isOverride(key + "=0")) {
      set.fail(key, "expected a scenario key path such as controller.config.kp or "
                    "disturbances[0].magnitude, got '" + key + "'");
    }
    if (value.isNull()) value.fail("expected a value (a scalar, a list or a map), got null");
    out.push_back({key, flowYaml(value)});
    value.ignoreAll();
  }
  return out;
}

void checkName(const ConfigNode& node, const std::string& what, std::set<std::string>& seen,
               std::string& name) {
  node.required("name", name);
  static const std::regex kName("[A-Za-z0-9_-]+");
  if (!std::regex_match(name, kName) || name.size() > 64) {
    node.fail("name", "expected a " + what + " name of letters, digits, '_' and '-' (at most 64), "
                      "got '" + name + "'");
  }
  if (!seen.insert(name).second) node.fail("name", "a second " + what + " named '" + name + "'");
}

void loadSearch(const ConfigNode& n, Search& s) {
  n.expectMap();
  n.required("key", s.key);
  if (!ConfigFile::isOverride(s.key + "=0")) {
    n.fail("key", "expected a scenario key path such as disturbances[0].magnitude, got '" +
                      s.key + "'");
  }
  n.required("low", s.low);
  n.required("high", s.high);
  n.required("tolerance", s.tolerance, NumberCheck::positive());
  if (!(s.high > s.low)) {
    n.fail("high", "expected high > low, got low " + shortest(s.low) + ", high " +
                       shortest(s.high));
  }
  if (!(s.tolerance < s.high - s.low)) {
    n.fail("tolerance", "expected a tolerance smaller than high - low = " +
                            shortest(s.high - s.low));
  }
  if ((s.high - s.low) / s.tolerance > kMaxBisectionRatio) {
    n.fail("tolerance", "expected (high - low) / tolerance at most 2^20 (about 22 probes)");
  }
  if (auto survive = n.optionalChild("survive")) load(*survive, s.survive);
  s.report = Search::Report::Value;
  n.optionalChoice<Search::Report>("report", s.report,
                                   {{"value", Search::Report::Value},
                                    {"impulse", Search::Report::Impulse}});
  if (s.report == Search::Report::Impulse) {
    static const std::regex kPush(R"(disturbances\[([0-9]{1,4})\]\.magnitude)");
    std::smatch m;
    if (!std::regex_match(s.key, m, kPush)) {
      n.fail("report", "report: impulse needs the key disturbances[<i>].magnitude, got '" +
                           s.key + "'");
    }
    s.disturbance = std::stoi(m[1]);
  }
}

void loadExperiment(const ConfigNode& n, const std::string& directory, Experiment& e) {
  n.expectMap();
  e.location = n.location();
  const ConfigNode scenario = n.child("scenario");
  const std::string value = scenario.as<std::string>();
  std::error_code ec;
  const fs::path p = fs::absolute(fs::path(directory) / value, ec).lexically_normal();
  if (value.empty() || !fs::is_regular_file(p, ec)) {
    scenario.fail("scenario file '" + value + "' not found or not a regular file (looked at " +
                  p.string() + ", relative to the experiments file)");
  }
  e.scenario = p.string();
  if (auto s = n.optionalChild("set")) e.set = loadOverrides(*s);
  if (auto s = n.optionalChild("search")) {
    Search search;
    loadSearch(*s, search);
    e.search = search;
    if (n.has("metric")) {
      n.fail("metric", "a search experiment reports the searched value; remove metric or search");
    }
    e.unit = search.report == Search::Report::Impulse ? "N·s" : "";
  } else {
    n.required("metric", e.metric);
    if (e.metric.empty() || !ConfigFile::isOverride(e.metric + "=0")) {
      n.fail("metric", "expected a summary field such as max_com_displacement, got '" +
                           e.metric + "'");
    }
    e.unit = knownUnit(e.metric);
    e.pass.conditions.push_back({"survived", FieldValue(true), std::nullopt, std::nullopt});
  }
  n.optional("unit", e.unit);
  n.optional("pass", e.pass);
  e.bound = Bound::None;
  n.optionalChoice<Bound>("bound", e.bound,
                          {{"none", Bound::None}, {"capturability", Bound::Capturability}});
  if (e.bound == Bound::Capturability &&
      (!e.search || e.search->report != Search::Report::Impulse)) {
    n.fail("bound", "bound: capturability needs a search with report: impulse");
  }
}

ExperimentsFile loadFrom(ConfigFile& file, const std::string& source,
                         const std::string& directory) {
  const ConfigNode root = file.root();
  root.expectMap();
  ExperimentsFile f;
  f.path = source;
  const ConfigNode seeds = root.child("seeds");
  seeds.read(f.seeds);
  if (f.seeds.empty()) seeds.fail("expected at least one seed");
  std::set<unsigned long long> unique(f.seeds.begin(), f.seeds.end());
  if (unique.size() != f.seeds.size()) seeds.fail("a seed is listed twice");
  const ConfigNode strategies = root.child("strategies");
  strategies.expectSequence();
  if (strategies.size() == 0) strategies.fail("expected at least one strategy");
  std::set<std::string> names;
  for (const ConfigNode& s : strategies.elements()) {
    s.expectMap();
    Strategy strategy;
    strategy.location = s.location();
    checkName(s, "strategy", names, strategy.name);
    if (auto set = s.optionalChild("set")) strategy.set = loadOverrides(*set);
    f.strategies.push_back(std::move(strategy));
  }
  const ConfigNode experiments = root.child("experiments");
  experiments.expectSequence();
  if (experiments.size() == 0) experiments.fail("expected at least one experiment");
  names.clear();
  for (const ConfigNode& e : experiments.elements()) {
    e.expectMap();
    Experiment experiment;
    checkName(e, "experiment", names, experiment.name);
    loadExperiment(e, directory, experiment);
    f.experiments.push_back(std::move(experiment));
  }
  file.finish();
  return f;
}

}  // namespace

std::string knownUnit(const std::string& field) {
  static const std::pair<const char*, const char*> kUnits[] = {
      {"max_com_displacement", "m"}, {"final_com_displacement", "m"},
      {"max_base_tilt", "rad"},      {"base_tilt_rms", "rad"},
      {"torque_rms", "N m"},         {"fall_time", "s"},
      {"duration", "s"},             {"wall_time", "s"},
      {"total_mass", "kg"}};
  for (const auto& [name, unit] : kUnits)
    if (field == name) return unit;
  static const std::regex kDisturbance(R"(disturbances\[[0-9]+\]\.(\w+))");
  std::smatch m;
  if (std::regex_match(field, m, kDisturbance)) {
    const std::string f = m[1];
    if (f == "start" || f == "end" || f == "settle_time") return "s";
    if (f == "com_offset_at_end" || f == "max_com_offset") return "m";
  }
  return "";
}

ExperimentsFile loadExperiments(const std::string& path) {
  ConfigFile file = ConfigFile::load(path);
  const std::string directory = fs::path(path).parent_path().string();
  try {
    return loadFrom(file, path, directory.empty() ? "." : directory);
  } catch (const Error& e) {
    const std::string what = e.what();
    if (what.find(path) != std::string::npos) throw;
    throw Error(path + ": " + what);
  }
}

ExperimentsFile parseExperiments(const std::string& yaml, const std::string& source,
                                 const std::string& directory) {
  ConfigFile file = ConfigFile::parse(yaml, source);
  try {
    return loadFrom(file, source, directory);
  } catch (const Error& e) {
    const std::string what = e.what();
    if (what.find(source) != std::string::npos) throw;
    throw Error(source + ": " + what);
  }
}

std::vector<unsigned long long> parseSeedList(const std::string& text) {
  std::vector<unsigned long long> seeds;
  std::set<unsigned long long> seen;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    const std::string item =
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (item.empty() || item.size() > 19 || item.find_first_not_of("0123456789") != std::string::npos) {
      throw Error("--seeds: expected whole numbers separated by commas (1,2,3), got '" + text +
                  "'");
    }
    const unsigned long long seed = std::stoull(item);
    if (!seen.insert(seed).second) throw Error("--seeds: seed " + item + " is listed twice");
    seeds.push_back(seed);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return seeds;
}

}  // namespace walk::runner
