#pragma once
/// \file
/// Centroidal moment pivot (CMP) model: the LIPM with a hip torque (seed 001).
///
/// A point mass M at height z above the ground, vertical acceleration zdd, ZMP
/// p, and a hip torque tau that pushes the CoM horizontally (planar "push"
/// components, not moment axes: in the sagittal plane tau = -Ldot_y with Ldot
/// the rate of angular momentum about the CoM, as in
/// walk/core/contact/cmp.hpp). Per horizontal axis (world x-y, m):
///
///   xdd = (g + zdd) / z (x - p) + tau / (M z),
///
/// and with the normal force F_z = M (g + zdd) [N] and the CMP
///
///   cmp = p - tau / F_z,
///
/// this is the LIPM about the CMP: xdd = (g + zdd) / z (x - cmp). The ZMP
/// cannot leave the support polygon, the CMP can: its distance from the ZMP
/// measures the angular momentum about the CoM (hip strategy). Units: x, p, cmp
/// [m]; tau [N m]; M [kg]; z [m]; zdd [m/s^2].

#include <Eigen/Core>

namespace walk {

/// Parameters of the CMP model.
struct CmpModelConfig {
  /// Total mass M [kg], finite and > 0.
  double mass = 60.0;
  /// Magnitude of gravity g [m/s^2], finite and > 0.
  double gravity = 9.81;
};

/// Immutable CMP model.
class CmpModel {
 public:
  /// Throws walk::Error naming the parameter if mass or gravity is not finite
  /// and > 0.
  explicit CmpModel(const CmpModelConfig &config = {});

  const CmpModelConfig &config() const { return config_; }
  double mass() const { return config_.mass; }
  double gravity() const { return config_.gravity; }

  /// Normal ground reaction F_z = M (g + zdd) [N].
  double normalForce(double com_vertical_acceleration) const {
    return config_.mass * (config_.gravity + com_vertical_acceleration);
  }

  /// Horizontal CoM acceleration xdd = (g + zdd)/z (x - p) + tau/(M z) (2)
  /// [m/s^2] for the CoM x (2) at height z > 0 with vertical acceleration zdd,
  /// ZMP p (2) and hip torque tau (2).
  Eigen::Vector2d acceleration(const Eigen::Vector2d &com, double height,
                               double vertical_acceleration, const Eigen::Vector2d &zmp,
                               const Eigen::Vector2d &hip_torque) const;

  /// CMP = p - tau / F_z (2) [m].
  Eigen::Vector2d cmp(const Eigen::Vector2d &zmp, const Eigen::Vector2d &hip_torque,
                      double vertical_acceleration) const {
    return zmp - hip_torque / normalForce(vertical_acceleration);
  }

  /// Hip torque that places the CMP at `cmp` for the ZMP p: tau = F_z (p - cmp)
  /// (2) [N m].
  Eigen::Vector2d hipTorque(const Eigen::Vector2d &zmp, const Eigen::Vector2d &cmp,
                            double vertical_acceleration) const {
    return normalForce(vertical_acceleration) * (zmp - cmp);
  }

 private:
  CmpModelConfig config_;
};

}  // namespace walk
