#include "walk/planners/foot_placement.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "walk/core/error.hpp"

namespace walk {

void FootPlacementConfig::validate() const {
  std::ostringstream msg;
  msg << "FootPlacementConfig: ";
  if (!hip_offsets.allFinite()) {
    msg << "hip_offsets must be finite";
  } else if (!(com_height > 0.0) || !std::isfinite(com_height)) {
    msg << "com_height must be finite and > 0 m, got " << com_height;
  } else if (!(gravity > 0.0) || !std::isfinite(gravity)) {
    msg << "gravity must be finite and > 0 m/s^2, got " << gravity;
  } else if (!std::isfinite(ground_height)) {
    msg << "ground_height must be finite";
  } else if (!max_offset.allFinite() || (max_offset.array() < 0.0).any()) {
    msg << "max_offset must be finite and >= 0 m, got [" << max_offset.transpose() << "]";
  } else {
    return;
  }
  throw Error(msg.str());
}

FootPlacement::FootPlacement(const FootPlacementConfig& config) : config_(config) {
  config_.validate();
}

Eigen::Vector3d FootPlacement::hipAtTouchdown(int leg, const FootPlacementState& s,
                                              double swing_remaining) const {
  const double t = std::max(0.0, swing_remaining);
  const double yaw = s.yaw + s.desired_yaw_rate * t;
  const double c = std::cos(yaw), sn = std::sin(yaw);
  const Eigen::Vector3d h = config_.hip_offsets.col(leg);
  Eigen::Vector3d p = s.com_position;
  p.x() += s.desired_velocity.x() * t + c * h.x() - sn * h.y();
  p.y() += s.desired_velocity.y() * t + sn * h.x() + c * h.y();
  return p;
}

Eigen::Vector3d FootPlacement::footstep(int leg, const FootPlacementState& s,
                                        double swing_remaining, double stance_time) const {
  const Eigen::Vector3d hip = hipAtTouchdown(leg, s, swing_remaining);
  const double k = std::sqrt(config_.com_height / config_.gravity);
  const Eigen::Vector2d v = s.com_velocity.head<2>(), vd = s.desired_velocity.head<2>();
  const double wz = s.desired_yaw_rate;
  // Raibert + capture point + yaw-rate (v x w_d = (v_y wz, -v_x wz)).
  Eigen::Vector2d d = 0.5 * stance_time * vd + k * (v - vd) +
                      0.5 * k * Eigen::Vector2d(v.y() * wz, -v.x() * wz);
  // Clamp in the yaw frame at touch-down.
  const double yaw = s.yaw + wz * std::max(0.0, swing_remaining);
  const double c = std::cos(yaw), sn = std::sin(yaw);
  Eigen::Vector2d local(c * d.x() + sn * d.y(), -sn * d.x() + c * d.y());
  local.x() = std::clamp(local.x(), -config_.max_offset.x(), config_.max_offset.x());
  local.y() = std::clamp(local.y(), -config_.max_offset.y(), config_.max_offset.y());
  d << c * local.x() - sn * local.y(), sn * local.x() + c * local.y();
  return Eigen::Vector3d(hip.x() + d.x(), hip.y() + d.y(), config_.ground_height);
}

}  // namespace walk
