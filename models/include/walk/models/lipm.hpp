#pragma once
/// \file
/// Linear inverted pendulum model (LIPM) of a walking robot, both horizontal
/// axes.
///
/// A point mass at constant height z_c above the ground, on a massless
/// telescopic leg whose foot is the ZMP p. The horizontal CoM x (2 x 1, world
/// x-y, m) obeys
///
///   xdd = w^2 (x - p),   w = sqrt(g / z_c)  [1/s],
///
/// each axis independently. For a ZMP held constant from t = 0 the solution is
/// closed form:
///
///   x(t)  = p + (x0 - p) cosh(w t) + (xd0 / w) sinh(w t),
///   xd(t) = w (x0 - p) sinh(w t) + xd0 cosh(w t).
///
/// The orbital energy E = xd^2 / 2 - w^2 (x - p)^2 / 2 (per axis, m^2/s^2) is
/// conserved for a constant p; E = 0 with x moving towards p is the one
/// solution that comes to rest over p.

#include <Eigen/Core>

namespace walk {

/// Parameters of the LIPM.
struct LipmConfig {
  /// Constant CoM height z_c above the ground [m], finite and > 0.
  double com_height = 0.8;
  /// Magnitude of gravity g [m/s^2], finite and > 0.
  double gravity = 9.81;
};

/// Horizontal CoM state of the LIPM (world x-y).
struct LipmState {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  ///< x (2) [m]
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  ///< xd (2) [m/s]
};

/// Immutable LIPM: dynamics, closed-form solution, capture point and orbital
/// energy.
class Lipm {
 public:
  /// Throws walk::Error naming the parameter if com_height or gravity is not
  /// finite and > 0.
  explicit Lipm(const LipmConfig &config = {});

  const LipmConfig &config() const { return config_; }
  double comHeight() const { return config_.com_height; }
  double gravity() const { return config_.gravity; }
  /// Natural frequency w = sqrt(g / z_c) [1/s].
  double omega() const { return omega_; }

  /// CoM acceleration xdd = w^2 (x - p) (2) [m/s^2] for the ZMP p (2) [m].
  Eigen::Vector2d acceleration(const Eigen::Vector2d &position, const Eigen::Vector2d &zmp) const {
    return omega_ * omega_ * (position - zmp);
  }

  /// State at time t >= 0 [s] from `initial` with the ZMP held at `zmp` (closed
  /// form above).
  LipmState evolve(const LipmState &initial, const Eigen::Vector2d &zmp, double t) const;

  /// Instantaneous capture point xi = x + xd / w (2) [m]: stepping onto it (ZMP
  /// held there) brings the LIPM to rest over it.
  Eigen::Vector2d capturePoint(const LipmState &state) const {
    return state.position + state.velocity / omega_;
  }

  /// Orbital energy per axis E = xd^2 / 2 - w^2 (x - p)^2 / 2 (2) [m^2/s^2]
  /// about the ZMP p.
  Eigen::Vector2d orbitalEnergy(const LipmState &state, const Eigen::Vector2d &zmp) const;

 private:
  LipmConfig config_;
  double omega_ = 0.0;
};

}  // namespace walk
