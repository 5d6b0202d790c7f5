#include "walk/stabilizers/zmp_admittance.hpp"

#include <cmath>
#include <sstream>
#include <string>

#include "walk/core/config/config_node.hpp"
#include "walk/core/config/number_check.hpp"
#include "walk/core/error.hpp"

namespace walk {
namespace {

std::string number(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

// Empty if K_X > w > K_P > 0 holds; otherwise the key that breaks it and why.
std::pair<std::string, std::string> gainViolation(const ZmpAdmittanceConfig& c) {
  const double w = std::sqrt(c.gravity / c.com_height);
  const std::string cond = " (Choi's stability condition K_X > omega > K_P > 0, omega = sqrt(g / "
                           "com_height) = " + number(w) + " 1/s)";
  if (!(c.k_p > 0.0)) return {"k_p", "expected k_p > 0" + cond + ", got " + number(c.k_p)};
  if (!(c.k_p < w)) return {"k_p", "expected k_p < omega" + cond + ", got " + number(c.k_p)};
  if (!(c.k_x > w)) return {"k_x", "expected k_x > omega" + cond + ", got " + number(c.k_x)};
  return {};
}

}  // namespace

void load(const ConfigNode& node, ZmpAdmittanceConfig& config) {
  const NumberCheck positive = NumberCheck::positive();
  node.required("com_height", config.com_height, positive);
  node.required("gravity", config.gravity, positive);
  node.required("control_period", config.control_period, positive);
  node.required("k_x", config.k_x);
  node.required("k_p", config.k_p);
  node.required("max_com_offset", config.max_com_offset, positive);
  const auto [key, message] = gainViolation(config);
  if (!key.empty()) node.fail(key, message);
}

ZmpAdmittance::ZmpAdmittance(const ZmpAdmittanceConfig& config) { configure(config); }

void ZmpAdmittance::configure(const ZmpAdmittanceConfig& config) {
  requirePositive(config.com_height, "ZmpAdmittanceConfig.com_height");
  requirePositive(config.gravity, "ZmpAdmittanceConfig.gravity");
  requirePositive(config.control_period, "ZmpAdmittanceConfig.control_period");
  requirePositive(config.max_com_offset, "ZmpAdmittanceConfig.max_com_offset");
  const auto [key, message] = gainViolation(config);
  if (!key.empty()) throw Error("ZmpAdmittanceConfig." + key + ": " + message);
  config_ = config;
  omega_ = std::sqrt(config.gravity / config.com_height);
  reset();
}

double ZmpAdmittance::effectiveStiffness(double mass) const {
  return (config_.k_x / config_.k_p - 1.0) * mass * config_.gravity / config_.com_height;
}

void ZmpAdmittance::reset() {
  started_ = false;
  has_last_ = false;
  com_target_.setZero();
}

StabilizerStatus ZmpAdmittance::update(const StabilizerInput& input, StabilizerOutput& output) {
  StabilizerFailure failure = checkStabilizerInput(input);
  Eigen::Vector2d p = Eigen::Vector2d::Zero();
  if (failure == StabilizerFailure::None && !measuredZmp(input, p)) {
    failure = StabilizerFailure::NoContact;
  }
  if (failure != StabilizerFailure::None) {
    holdStabilizerOutput(has_last_ ? &last_ : nullptr, input, failure, output);
    return output.status;
  }
  const StabilizerReference& r = input.reference;
  if (!started_) {
    com_target_ = input.estimate.com_position.head<2>();
    started_ = true;
  }
  const double dt = config_.control_period;
  const Eigen::Vector2d x_ref = r.com_position.head<2>();
  const Eigen::Vector2d velocity = r.com_velocity.head<2>() -
                                   config_.k_x * (com_target_ - x_ref) +
                                   config_.k_p * (p - r.zmp);
  const double limit = config_.max_com_offset;
  const Eigen::Vector2d offset =
      (com_target_ + dt * velocity - x_ref).cwiseMax(-limit).cwiseMin(limit);
  const Eigen::Vector2d next = x_ref + offset;
  output.com_velocity.head<2>() = (next - com_target_) / dt;
  output.com_velocity.z() = r.com_velocity.z();
  com_target_ = next;
  output.com_position.head<2>() = com_target_;
  output.com_position.z() = r.com_position.z();
  output.zmp = r.zmp;
  output.measured_zmp = p;
  output.has_foot_wrenches = false;
  output.zmp_clamped = false;
  output.unclamped_zmp = r.zmp;
  output.cmp = r.zmp;
  output.has_trunk_tilt = false;
  output.status = StabilizerStatus::Ok;
  output.failure = StabilizerFailure::None;
  last_ = output;
  has_last_ = true;
  return output.status;
}

}  // namespace walk
