#include "walk/planners/gait.hpp"

#include <cmath>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "walk/core/error.hpp"

namespace walk {

namespace {
constexpr double kPhaseEps = 1e-9;  // segments; absorbs rounding of t / segment_duration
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

Gait loadGait(const std::string& file) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(file);
  } catch (const YAML::Exception& e) {
    throw Error(file + ": cannot read gait file: " + e.what());
  }
  if (!root.IsMap()) throw Error(file + ": a gait file must be a map");
  const std::set<std::string> keys = {"name", "segments", "segment_duration", "offsets",
                                      "durations"};
  for (const auto& kv : root) {
    const std::string k = kv.first.as<std::string>();
    if (!keys.count(k)) throw Error(file + ": unknown key '" + k + "'");
  }
  for (const auto& k : keys) {
    if (!root[k]) throw Error(file + ": missing key '" + k + "'");
  }
  Gait g;
  auto read = [&](const std::string& key, auto& out) {
    try {
      out = root[key].as<std::decay_t<decltype(out)>>();
    } catch (const YAML::Exception& e) {
      throw Error(file + ": key '" + key + "': " + e.what());
    }
  };
  read("name", g.name);
  read("segments", g.segments);
  read("segment_duration", g.segment_duration);
  for (const char* key : {"offsets", "durations"}) {
    const YAML::Node n = root[key];
    if (!n.IsSequence() || n.size() != 4) {
      throw Error(file + ": key '" + key + "' must be a list of 4 integers (FR, FL, HR, HL)");
    }
    auto& arr = std::string(key) == "offsets" ? g.offsets : g.durations;
    for (int i = 0; i < 4; ++i) {
      try {
        arr[i] = n[i].as<int>();
      } catch (const YAML::Exception&) {
        throw Error(file + ": key '" + std::string(key) + "[" + std::to_string(i) +
                    "]' must be an integer, got '" + n[i].as<std::string>() + "'");
      }
    }
  }
  try {
    g.validate();
  } catch (const Error& e) {
    throw Error(file + ": " + e.what());
  }
  return g;
}

}  // namespace walk
