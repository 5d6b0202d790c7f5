#include "walk/runner/controllers.hpp"

#include "walk/core/config/config_node.hpp"
#include "walk/runner/position_balance_controller.hpp"
#include "walk/runner/quadruped_balance_controller.hpp"
#include "walk/runner/quadruped_mpc_controller.hpp"
#include "walk/runner/walking_controller.hpp"
#include "walk/runner/torque_balance_controller.hpp"

namespace walk::runner {

void addControllers(sim::ControllerRegistry& registry) {
  registry.add("balance", [](const ConfigNode& config) -> std::unique_ptr<sim::Controller> {
    PositionBalanceConfig c;
    if (!config.isNull()) load(config, c);
    return std::make_unique<PositionBalanceController>(c);
  });
  registry.add("walking", [](const ConfigNode& config) -> std::unique_ptr<sim::Controller> {
    WalkingConfig c;
    if (!config.isNull()) load(config, c);
    return std::make_unique<WalkingController>(c);
  });
  registry.add("torque_balance", [](const ConfigNode& config) -> std::unique_ptr<sim::Controller> {
    TorqueBalanceConfig c;
    if (!config.isNull()) load(config, c);
    return std::make_unique<TorqueBalanceController>(c);
  });
  registry.add("quadruped_mpc", [](const ConfigNode& config) -> std::unique_ptr<sim::Controller> {
    QuadrupedMpcConfig c;
    if (!config.isNull()) load(config, c);
    return std::make_unique<QuadrupedMpcController>(c);
  });
  registry.add("quadruped_balance",
               [](const ConfigNode& config) -> std::unique_ptr<sim::Controller> {
                 QuadrupedBalanceConfig c;
                 if (!config.isNull()) load(config, c);
                 return std::make_unique<QuadrupedBalanceController>(c);
               });
}

sim::ControllerRegistry controllerRegistry() {
  sim::ControllerRegistry registry = sim::ControllerRegistry::withBuiltins();
  addControllers(registry);
  return registry;
}

}  // namespace walk::runner
