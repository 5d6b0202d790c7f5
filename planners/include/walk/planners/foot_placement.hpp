#pragma once
/// \file
/// Foothold selection for quadruped swing legs: Raibert heuristic plus capture-point feedback
/// and the yaw-rate term (MIT Cheetah 3, seed 002), clamped to a reachable region.
///
/// For leg i touching down after t_sw (remaining swing time, s), with the hip at touch-down
///   p_hip = p + v_d t_sw + R_z(psi + psidot_d t_sw) h_i    (h_i: hip offset, body frame),
/// the step in the world frame (xy; z = ground height) is
///   p_step = p_hip + (T_stance / 2) v_d + sqrt(z0 / g) (v - v_d) + (1/2) sqrt(z0 / g) (v x w_d),
/// with p, v the CoM position and velocity, v_d the desired velocity, w_d = (0, 0, psidot_d),
/// z0 the CoM height, g gravity. The offset p_step - p_hip is clamped, in the yaw frame
/// R_z(psi + psidot_d t_sw), to the box |dx| <= max_offset.x, |dy| <= max_offset.y.

#include <Eigen/Core>

namespace walk {

/// Foot placement parameters (defaults: mini-cheetah-class robot).
struct FootPlacementConfig {
  /// Hip offsets from the CoM in the body frame, m, columns FR, FL, HR, HL (z ignored).
  Eigen::Matrix<double, 3, 4> hip_offsets =
      (Eigen::Matrix<double, 3, 4>() << 0.19, 0.19, -0.19, -0.19, -0.114, 0.114, -0.114, 0.114,
       0.0, 0.0, 0.0, 0.0)
          .finished();
  /// CoM height z0 used in the capture-point gain sqrt(z0/g), m (> 0).
  double com_height = 0.30;
  /// Gravity |g|, m/s^2 (> 0).
  double gravity = 9.81;
  /// Ground height of the footholds, m.
  double ground_height = 0.0;
  /// Half-sizes of the reachable box around the hip, yaw frame, m (x forward, y left; >= 0).
  Eigen::Vector2d max_offset = Eigen::Vector2d(0.15, 0.10);

  /// Throws walk::Error naming the field if a value is out of range.
  void validate() const;
};

/// Current and desired motion for a foothold query (world frame).
struct FootPlacementState {
  Eigen::Vector3d com_position = Eigen::Vector3d::Zero();     ///< p, m
  Eigen::Vector3d com_velocity = Eigen::Vector3d::Zero();     ///< v, m/s
  Eigen::Vector3d desired_velocity = Eigen::Vector3d::Zero(); ///< v_d, m/s (z ignored)
  double yaw = 0.0;                                           ///< psi, rad
  double desired_yaw_rate = 0.0;                              ///< psidot_d, rad/s
};

/// Stateless foothold planner.
class FootPlacement {
 public:
  /// Throws walk::Error if the configuration is invalid.
  explicit FootPlacement(const FootPlacementConfig& config = {});
  const FootPlacementConfig& config() const { return config_; }

  /// Foothold of `leg` (0..3) touching down after swing_remaining s, with stance duration
  /// stance_time s. World frame, m. Never throws.
  Eigen::Vector3d footstep(int leg, const FootPlacementState& state, double swing_remaining,
                           double stance_time) const;
  /// Hip position of `leg` at touch-down (world, z = CoM z), the centre of the reachable box.
  Eigen::Vector3d hipAtTouchdown(int leg, const FootPlacementState& state,
                                 double swing_remaining) const;

 private:
  FootPlacementConfig config_;
};

}  // namespace walk
