#pragma once
/// \file
/// Landing compliance of a position-controlled biped: while a foot settles after touch-down
/// (from its touch-down until the other foot lifts off), its sole target turns to the ground it
/// has found, so that on uneven ground the sole rests on it instead of pressing one rim and
/// tipping the robot over its stiff ankle once it carries the robot alone.
///
/// Per tick of a settling foot with normal force above min_force, from its centre of pressure
/// c (sole frame x, y; filtered wrench) and the half sole h (half length, half width):
///  - resting on a rim or an edge, c outside the dead band d h: the target turns about c
///    towards the side that hangs, until that side touches and c moves inward again,
///      d(theta_y)/dt = -K e_x,   d(theta_x)/dt = K e_y,   e = c - clamp(c, -d h, d h);
///  - resting on its face (c inside the band): the target follows the sole's measured tilt
///    relative to its target (IMU and encoders: the ground's tilt) with time constant T,
///      d(theta)/dt = (theta_measured - theta) / T.
/// Every increment turns the sole about c, so that the point it rests on stays where it is:
/// the sole origin moves by dz = c_x d(theta_y) - c_y d(theta_x). The offsets (theta_x,
/// theta_y, dz), limited to +-max_rotation, are applied in the target's own axes,
///   R = R_target R_y(theta_y) R_x(theta_x),   z = z_target + dz,
/// held through the stance, and turned back over the first half of the next swing (swing()),
/// so that the foot lands level again. A measured tilt within follow_dead_band counts as level
/// ground (goal 0): the estimator's own tilt error while walking, a few mrad, followed, would
/// tilt the robot on flat ground (the final CoM of 5 steps of 0.3 m 6.5 mm off with a band of
/// 3 mrad, 3.9 mm with 10 mrad, 2.2 mm without the compliance).
/// Allocation-free, never throws; a non-finite wrench or pose leaves the offsets unchanged.

#include <array>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "walk/stabilizers/stabilizer.hpp"

namespace walk {

class ConfigNode;

namespace runner {

/// Centre of pressure of a foot's wrench (world axes, moment about wrench.point) in the sole
/// frame `sole` (x, y); NaN without a positive normal force.
Eigen::Vector2d soleCop(const StabilizerFoot& foot, const Eigen::Isometry3d& sole);

/// Key controller.config.sole_compliance of the `walking` controller.
struct SoleComplianceConfig {
  bool enabled = true;
  double gain = 30.0;         ///< K [rad/(s m)] (>= 0)
  double dead_band = 0.5;     ///< d, fraction of the half sole (0..1)
  double follow_time = 0.2;   ///< T [s] (> 0)
  double follow_dead_band = 0.01;  ///< [rad] (>= 0)
  double max_rotation = 0.2;  ///< [rad] (> 0)
  double min_force = 40.0;    ///< [N] (> 0)
};

/// Strict loading, every key optional.
void load(const ConfigNode& node, SoleComplianceConfig& config);

class SoleCompliance {
 public:
  static constexpr int kFeet = 2;
  /// Throws walk::Error for a config outside the ranges above.
  explicit SoleCompliance(const SoleComplianceConfig& config = {});
  void reset();
  /// One period dt of settling foot i: its wrench (world axes, moment about wrench.point) and
  /// contact, its estimated sole pose, its sole size (length, width) and its target (without
  /// the offsets).
  void settle(int foot, const StabilizerFoot& state, const Eigen::Isometry3d& sole,
              const Eigen::Vector2d& sole_size, const Eigen::Isometry3d& target, double dt);
  /// Foot i lifts off: its offsets at lift-off are kept for swing().
  void liftOff(int foot);
  /// Foot i in the air: its lift-off offsets times fade (clamped to 0..1).
  void swing(int foot, double fade);
  /// Foot i's sole target with its offsets.
  Eigen::Isometry3d apply(int foot, const Eigen::Isometry3d& target) const;
  /// (theta_x, theta_y) [rad] and dz [m] of foot i.
  const Eigen::Vector3d& offset(int foot) const { return offset_[static_cast<std::size_t>(foot)]; }
  const SoleComplianceConfig& config() const { return config_; }

 private:
  SoleComplianceConfig config_;
  std::array<Eigen::Vector3d, kFeet> offset_{}, liftoff_{};
};

}  // namespace runner
}  // namespace walk
