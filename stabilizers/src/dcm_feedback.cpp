#include "walk/stabilizers/dcm_feedback.hpp"

#include <cmath>

#include "walk/core/config/config_node.hpp"
#include "walk/core/config/number_check.hpp"
#include "walk/core/contact/support_polygon.hpp"
#include "walk/core/error.hpp"

namespace walk {

void load(const ConfigNode& node, DcmFeedbackConfig& config) {
  const NumberCheck positive = NumberCheck::positive();
  node.required("com_height", config.com_height, positive);
  node.required("gravity", config.gravity, positive);
  node.required("control_period", config.control_period, positive);
  node.required("k_p", config.k_p, positive);
  node.required("k_i", config.k_i, NumberCheck::nonNegative());
  node.required("integral_limit", config.integral_limit, NumberCheck::nonNegative());
}

DcmFeedback::DcmFeedback(const DcmFeedbackConfig& config) { configure(config); }

void DcmFeedback::configure(const DcmFeedbackConfig& config) {
  requirePositive(config.com_height, "DcmFeedbackConfig.com_height");
  requirePositive(config.gravity, "DcmFeedbackConfig.gravity");
  requirePositive(config.control_period, "DcmFeedbackConfig.control_period");
  requirePositive(config.k_p, "DcmFeedbackConfig.k_p");
  require(std::isfinite(config.k_i) && config.k_i >= 0.0, "DcmFeedbackConfig.k_i",
          "a finite number >= 0", config.k_i);
  require(std::isfinite(config.integral_limit) && config.integral_limit >= 0.0,
          "DcmFeedbackConfig.integral_limit", "a finite number >= 0", config.integral_limit);
  config_ = config;
  omega_ = std::sqrt(config.gravity / config.com_height);
  reset();
}

void DcmFeedback::reset() {
  integral_.setZero();
  has_last_ = false;
}

StabilizerStatus DcmFeedback::update(const StabilizerInput& input, StabilizerOutput& output) {
  StabilizerFailure failure = checkStabilizerInput(input);
  if (failure == StabilizerFailure::None &&
      (input.support_polygon == nullptr || input.support_polygon->empty())) {
    failure = StabilizerFailure::MissingSupportPolygon;
  }
  if (failure != StabilizerFailure::None) {
    holdStabilizerOutput(has_last_ ? &last_ : nullptr, input, failure, output);
    return output.status;
  }
  const StabilizerReference& r = input.reference;
  const StabilizerEstimate& e = input.estimate;
  const Eigen::Vector2d dcm = e.com_position.head<2>() + e.com_velocity.head<2>() / omega_;
  const Eigen::Vector2d error = dcm - r.dcm;
  const Eigen::Vector2d unclamped =
      r.zmp + (1.0 + config_.k_p / omega_) * error + config_.k_i * integral_;
  const Eigen::Vector2d zmp = input.support_polygon->closestPoint(unclamped);
  const bool clamped = (zmp - unclamped).squaredNorm() > 1e-24;
  if (!clamped) {
    const double limit = config_.integral_limit;
    integral_ = (integral_ + config_.control_period * error).cwiseMax(-limit).cwiseMin(limit);
  }
  output.com_position = r.com_position;
  output.com_velocity = r.com_velocity;
  output.zmp = zmp;
  Eigen::Vector2d measured;
  output.measured_zmp = measuredZmp(input, measured) ? measured : r.zmp;
  output.has_foot_wrenches = false;
  output.zmp_clamped = clamped;
  output.unclamped_zmp = unclamped;
  output.cmp = zmp;
  output.has_trunk_tilt = false;
  output.status = StabilizerStatus::Ok;
  output.failure = StabilizerFailure::None;
  last_ = output;
  has_last_ = true;
  return output.status;
}

}  // namespace walk
