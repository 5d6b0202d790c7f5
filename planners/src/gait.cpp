#include "walk/planners/gait.hpp"

#include <cmath>
#include <sstream>

#include "walk/core/config/config.hpp"
#include "walk/core/error.hpp"

namespace walk {

namespace {
constexpr double kPhaseEps = 1e-9;  // segments; absorbs rounding of t / segment_duration

// Reads the list `key` of one integer per leg (FR, FL, HR, HL), each within `check`.
void readLegs(const ConfigNode& n, const std::string& key, std::array<int, 4>& legs,
              const NumberCheck& check) {
  const std::string expected = "a list of 4 integers (legs FR, FL, HR, HL)";
  if (!n.has(key)) {  // the standard missing-key error, with this list's description
    const std::string path = n.path().empty() ? key : n.path() + "." + key;
    throw Error(n.location() + ": missing required key '" + path + "' (expected " + expected +
                ")");
  }
  const ConfigNode list = n.child(key);
  if (!list.isSequence() || list.size() != 4) list.failExpected(expected);
  list.expectSequence(4);
  for (std::size_t i = 0; i < 4; ++i) list[i].read(legs[i], check);
}
}

double Gait::progress(int leg, double t) const {
  double p = t / segment_duration - offsets[leg];
  p -= segments * std::floor(p / segments);
  if (p >= segments - kPhaseEps) p = 0.0;  // wrap values a rounding error below the boundary
  if (p < kPhaseEps) p = 0.0;
  return p;
}

bool Gait::inStance(int leg, double t) const {
  return progress(leg, t) < durations[leg] - kPhaseEps;
}

void Gait::validate() const {
  std::ostringstream msg;
  const std::string who = "gait '" + name + "': ";
  if (segments < 1) {
    msg << who << "segments must be >= 1, got " << segments;
    throw Error(msg.str());
  }
  if (!(segment_duration > 0.0) || !std::isfinite(segment_duration)) {
    msg << who << "segment_duration must be finite and > 0 s, got " << segment_duration;
    throw Error(msg.str());
  }
  for (int i = 0; i < 4; ++i) {
    if (offsets[i] < 0 || offsets[i] >= segments) {
      msg << who << "offsets[" << i << "] must be in [0, " << segments << "), got " << offsets[i];
      throw Error(msg.str());
    }
    if (durations[i] < 0 || durations[i] > segments) {
      msg << who << "durations[" << i << "] must be in [0, " << segments << "], got "
          << durations[i];
      throw Error(msg.str());
    }
  }
}

Gait namedGait(const std::string& name, double segment_duration) {
  Gait g;
  g.name = name;
  g.segments = 10;
  g.segment_duration = segment_duration;
  if (name == "stand") {
    g.offsets = {0, 0, 0, 0};
    g.durations = {10, 10, 10, 10};
  } else if (name == "trot") {
    g.offsets = {0, 5, 5, 0};
    g.durations = {5, 5, 5, 5};
  } else if (name == "walk") {
    g.offsets = {0, 3, 5, 8};
    g.durations = {5, 5, 5, 5};
  } else if (name == "pace") {
    g.offsets = {5, 0, 5, 0};
    g.durations = {5, 5, 5, 5};
  } else if (name == "bound") {
    g.offsets = {5, 5, 0, 0};
    g.durations = {4, 4, 4, 4};
  } else if (name == "pronk") {
    g.offsets = {0, 0, 0, 0};
    g.durations = {4, 4, 4, 4};
  } else if (name == "gallop") {
    g.offsets = {0, 2, 7, 9};
    g.durations = {4, 4, 4, 4};
  } else {
    std::string known;
    for (const auto& n : namedGaitNames()) known += (known.empty() ? "" : ", ") + n;
    throw Error("unknown gait name '" + name + "' (known: " + known + ")");
  }
  g.validate();
  return g;
}

std::vector<std::string> namedGaitNames() {
  return {"stand", "trot", "walk", "pace", "bound", "pronk", "gallop"};
}

void load(const ConfigNode& n, Gait& g) {
  n.expectMap();
  n.required("name", g.name);
  n.required("segments", g.segments, NumberCheck::atLeast(1));
  n.required("segment_duration", g.segment_duration, NumberCheck::positive());
  readLegs(n, "offsets", g.offsets, NumberCheck::between(0, g.segments - 1));
  readLegs(n, "durations", g.durations, NumberCheck::between(0, g.segments));
  try {
    g.validate();  // the checks above already cover it; kept as the single source of truth
  } catch (const Error& e) {
    n.fail(e.what());
  }
}

void save(ConfigWriter& w, const Gait& g) {
  w.write("name", g.name);
  w.write("segments", g.segments);
  w.write("segment_duration", g.segment_duration);
  w.write("offsets", g.offsets);
  w.write("durations", g.durations);
}

Gait loadGait(const std::string& file) {
  const ConfigFile config = ConfigFile::load(file);
  Gait g;
  loadConfig(config.root(), g);
  return g;
}

}  // namespace walk
