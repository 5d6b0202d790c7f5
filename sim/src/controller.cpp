#include "walk/sim/controller.hpp"

#include "walk/core/error.hpp"
#include "walk/sim/hold_controller.hpp"

namespace walk::sim {

const Eigen::VectorXd& Controller::references() const {
  static const Eigen::VectorXd empty;
  return empty;
}

ControllerRegistry ControllerRegistry::withBuiltins() {
  ControllerRegistry r;
  r.add("passive", [](const ConfigNode& config) -> std::unique_ptr<Controller> {
    config.expectMap();  // no keys: anything given is rejected by finish()
    return std::make_unique<PassiveController>();
  });
  r.add("hold", [](const ConfigNode& config) -> std::unique_ptr<Controller> {
    HoldConfig c;
    if (!config.isNull()) config.read(c);
    return std::make_unique<HoldController>(c);
  });
  return r;
}

void ControllerRegistry::add(const std::string& name, ControllerFactory factory) {
  factories_[name] = std::move(factory);
}

std::unique_ptr<Controller> ControllerRegistry::create(const std::string& name,
                                                       const ConfigNode& config) const {
  auto it = factories_.find(name);
  if (it == factories_.end()) {
    std::string known;
    for (const auto& n : names()) known += (known.empty() ? "" : ", ") + n;
    throw Error("controller.type: unknown controller '" + name + "' (known: " + known + ")");
  }
  return it->second(config);
}

std::vector<std::string> ControllerRegistry::names() const {
  std::vector<std::string> n;
  for (const auto& [k, v] : factories_) n.push_back(k);
  return n;
}

// ---- built-ins --------------------------------------------------------------------------

void PassiveController::reset(const ControllerContext& /*context*/, const SensorData& sensors) {
  command_ = JointCommand::zero(sensors.q);
}

ControlStatus PassiveController::update(const SensorData& sensors, JointCommand& command) {
  command_.q = sensors.q;  // gains are zero: references do not matter
  command = command_;
  return ControlStatus::Ok;
}

void load(const ConfigNode& node, HoldConfig& config) {
  node.optional("kp", config.kp, NumberCheck::nonNegative());
  node.optional("kd", config.kd, NumberCheck::nonNegative());
}

HoldController::HoldController(const HoldConfig& config) : config_(config) {}

void HoldController::reset(const ControllerContext& /*context*/, const SensorData& sensors) {
  command_ = JointCommand::zero(sensors.q);
  command_.kp.setConstant(config_.kp);
  command_.kd.setConstant(config_.kd);
}

ControlStatus HoldController::update(const SensorData& /*sensors*/, JointCommand& command) {
  command.tau = command_.tau;
  command.q = command_.q;
  command.qd = command_.qd;
  command.kp = command_.kp;
  command.kd = command_.kd;
  return ControlStatus::Ok;
}

}  // namespace walk::sim
