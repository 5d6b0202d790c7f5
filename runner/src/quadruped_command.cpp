#include "walk/runner/quadruped_command.hpp"

#include <algorithm>
#include <cmath>

#include "walk/core/config/config_node.hpp"
#include "walk/core/error.hpp"
#include "walk/planners/gait.hpp"

namespace walk::runner {

namespace {

bool knownGait(const std::string& name) {
  const std::vector<std::string> names = namedGaitNames();
  return std::find(names.begin(), names.end(), name) != names.end();
}

}  // namespace

QuadrupedCommandSchedule::QuadrupedCommandSchedule() : commands_(1) {}

QuadrupedCommandSchedule::QuadrupedCommandSchedule(std::vector<QuadrupedCommand> commands)
    : commands_(std::move(commands)) {
  if (commands_.empty()) throw Error("quadruped commands: the schedule is empty");
  for (std::size_t i = 0; i < commands_.size(); ++i) {
    const QuadrupedCommand& c = commands_[i];
    const std::string where = "quadruped commands[" + std::to_string(i) + "]";
    if (i == 0 && c.time != 0.0) throw Error(where + ".time: the first command must be at 0");
    if (i > 0 && !(c.time > commands_[i - 1].time)) {
      throw Error(where + ".time: times must increase strictly");
    }
    if (!std::isfinite(c.time) || !c.velocity.allFinite() || !std::isfinite(c.yaw_rate) ||
        !std::isfinite(c.height) || !c.rpy.allFinite() || !c.offset.allFinite()) {
      throw Error(where + ": non-finite value");
    }
    if (!knownGait(c.gait)) throw Error(where + ".gait: unknown gait '" + c.gait + "'");
  }
}

std::size_t QuadrupedCommandSchedule::indexAt(double t) const {
  // The last command whose time is <= t (binary search; the first for t < 0 or NaN).
  const auto it = std::upper_bound(commands_.begin(), commands_.end(), t,
                                   [](double v, const QuadrupedCommand& c) { return v < c.time; });
  if (it == commands_.begin()) return 0;
  return static_cast<std::size_t>(it - commands_.begin()) - 1;
}

const QuadrupedCommand& QuadrupedCommandSchedule::at(double t) const {
  return commands_[indexAt(t)];
}

void load(const ConfigNode& node, QuadrupedCommandSchedule& schedule) {
  node.expectSequence();
  std::vector<QuadrupedCommand> commands;
  QuadrupedCommand previous;
  const std::vector<ConfigNode> entries = node.elements();
  if (entries.empty()) node.fail("expected at least one command");
  const NumberCheck speed = NumberCheck::between(-20.0, 20.0);
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const ConfigNode& e = entries[i];
    e.expectMap();
    QuadrupedCommand c = previous;
    e.required("time", c.time, NumberCheck::between(0.0, 1e6));
    if (i == 0 && c.time != 0.0) e.fail("time", "the first command must be at time 0");
    if (i > 0 && !(c.time > previous.time)) {
      e.fail("time", "expected a time after the previous command's " +
                         std::to_string(previous.time) + " s");
    }
    e.optional("velocity", c.velocity, speed);
    e.optional("yaw_rate", c.yaw_rate, speed);
    e.optionalChoice("gait", c.gait, namedGaitNames());
    e.optional("height", c.height, NumberCheck::between(0.01, 10.0));
    e.optional("rpy", c.rpy, NumberCheck::between(-1.5, 1.5));
    e.optional("offset", c.offset, NumberCheck::between(-1.0, 1.0));
    commands.push_back(c);
    previous = c;
  }
  schedule = QuadrupedCommandSchedule(std::move(commands));
}

}  // namespace walk::runner
