#include "walk/stabilizers/hip_strategy.hpp"

#include <cmath>

#include "walk/core/config/config_node.hpp"
#include "walk/core/config/number_check.hpp"
#include "walk/core/error.hpp"

namespace walk {

void load(const ConfigNode& node, HipStrategyConfig& config) {
  load(node, config.dcm);
  const NumberCheck positive = NumberCheck::positive();
  node.required("mass", config.mass, positive);
  node.required("trunk_inertia", config.trunk_inertia);
  node.required("return_stiffness", config.return_stiffness, NumberCheck::nonNegative());
  node.required("return_damping", config.return_damping, NumberCheck::nonNegative());
  node.required("max_tilt", config.max_tilt, positive);
}

HipStrategy::HipStrategy(const HipStrategyConfig& config) : dcm_(config.dcm) {
  configure(config);
}

void HipStrategy::configure(const HipStrategyConfig& config) {
  dcm_.configure(config.dcm);
  requirePositive(config.mass, "HipStrategyConfig.mass");
  requirePositive(config.trunk_inertia.x(), "HipStrategyConfig.trunk_inertia[0]");
  requirePositive(config.trunk_inertia.y(), "HipStrategyConfig.trunk_inertia[1]");
  require(std::isfinite(config.return_stiffness) && config.return_stiffness >= 0.0,
          "HipStrategyConfig.return_stiffness", "a finite number >= 0", config.return_stiffness);
  require(std::isfinite(config.return_damping) && config.return_damping >= 0.0,
          "HipStrategyConfig.return_damping", "a finite number >= 0", config.return_damping);
  require(std::isfinite(config.max_tilt) && config.max_tilt > 0.0 && config.max_tilt < 1.5,
          "HipStrategyConfig.max_tilt", "a number in (0, 1.5) rad", config.max_tilt);
  config_ = config;
  reset();
}

void HipStrategy::reset() {
  dcm_.reset();
  tilt_.setZero();
  rate_.setZero();
}

StabilizerStatus HipStrategy::update(const StabilizerInput& input, StabilizerOutput& output) {
  if (dcm_.update(input, output) != StabilizerStatus::Ok) {
    output.trunk_tilt = tilt_;  // hold the trunk where it is
    output.has_trunk_tilt = true;
    return output.status;
  }
  const double mg = config_.mass * config_.dcm.gravity;
  const Eigen::Vector2d r = output.unclamped_zmp - output.zmp;
  // Desired centroidal moment rate (x, y) and the trunk's angular accelerations.
  const Eigen::Vector2d l_dot(-mg * r.y(), mg * r.x());
  const Eigen::Vector2d& inertia = config_.trunk_inertia;
  Eigen::Vector2d accel = l_dot.cwiseQuotient(inertia) - config_.return_stiffness * tilt_ -
                          config_.return_damping * rate_;
  const double dt = config_.dcm.control_period;
  for (int i = 0; i < 2; ++i) {
    // At the tilt limit the trunk stops (no acceleration further out, rate zeroed) and then
    // produces no moment.
    const double next = tilt_(i) + dt * (rate_(i) + dt * accel(i));
    if (std::abs(next) >= config_.max_tilt && accel(i) * tilt_(i) >= 0.0) {
      tilt_(i) = std::copysign(config_.max_tilt, next);
      rate_(i) = 0.0;
      accel(i) = 0.0;
      continue;
    }
    rate_(i) += dt * accel(i);
    tilt_(i) += dt * rate_(i);
  }
  const Eigen::Vector2d produced = inertia.cwiseProduct(accel);  // I * tilt_dd (x, y)
  output.cmp = output.zmp + Eigen::Vector2d(produced.y(), -produced.x()) / mg;
  output.trunk_tilt = tilt_;
  output.has_trunk_tilt = true;
  return output.status;
}

}  // namespace walk
