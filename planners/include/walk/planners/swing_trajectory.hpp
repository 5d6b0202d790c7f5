#pragma once
/// \file
/// Swing-foot trajectory between lift-off and touch-down, in the world frame.

#include <Eigen/Core>

namespace walk {

/// Swing-foot trajectory from `start` (lift-off) to `end` (touch-down) over `duration` seconds.
///
/// With s = t / T in [0, 1] (T = duration):
/// - horizontal (x, y): quintic blend  p_xy(s) = a + (b - a) q(s),  q(s) = 10 s^3 - 15 s^4 + 6 s^5,
///   so velocity and acceleration are zero at lift-off and touch-down;
/// - vertical (z): two quintic blends that meet at mid-swing at the apex
///   z_apex = max(a_z, b_z) + apex_height:
///     z(s) = a_z + (z_apex - a_z) q(2 s)          for s <= 1/2,
///     z(s) = z_apex + (b_z - z_apex) q(2 s - 1)   for s >  1/2,
///   so vertical velocity is zero at lift-off, at the apex and at touch-down, and position,
///   velocity and acceleration are continuous (the acceleration is zero at the apex junction).
/// Positions in m, velocities in m/s, accelerations in m/s^2, all in the world frame.
class SwingTrajectory {
 public:
  /// Position, velocity and acceleration of the foot at one time (world frame).
  struct Sample {
    Eigen::Vector3d position = Eigen::Vector3d::Zero();      ///< (3) m
    Eigen::Vector3d velocity = Eigen::Vector3d::Zero();      ///< (3) m/s
    Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();  ///< (3) m/s^2
  };

  /// A trajectory that stays at the origin for 1 s (placeholder, e.g. in containers).
  SwingTrajectory() = default;

  /// \param start lift-off position (3), m, world frame
  /// \param end touch-down position (3), m, world frame
  /// \param apex_height height of the apex above the higher of start.z and end.z, m
  /// \param duration swing duration T, s; must be > 0 and finite (throws walk::Error otherwise)
  SwingTrajectory(const Eigen::Vector3d& start, const Eigen::Vector3d& end, double apex_height,
                  double duration);

  /// Sample at time t since lift-off (s); t is clamped to [0, duration]. Never throws.
  Sample evaluate(double t) const;

  const Eigen::Vector3d& start() const { return start_; }
  const Eigen::Vector3d& end() const { return end_; }
  double apexHeight() const { return apex_height_; }
  /// Absolute apex height max(start.z, end.z) + apex_height, m.
  double apexZ() const { return apex_z_; }
  double duration() const { return duration_; }

 private:
  Eigen::Vector3d start_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d end_ = Eigen::Vector3d::Zero();
  double apex_height_ = 0.0;
  double apex_z_ = 0.0;
  double duration_ = 1.0;
};

}  // namespace walk
