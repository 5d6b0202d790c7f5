#pragma once
/// \file
/// Divergent component of motion (DCM) / capture point of the LIPM (Englsberger
/// 2011, seed 001).
///
/// The coordinate change (x, xd) -> (x, xi) with the DCM
///
///   xi = x + xd / w   (2 x 1, world x-y, m),   w = sqrt(g / z_c)  [1/s],
///
/// turns the LIPM xdd = w^2 (x - p) into the cascade
///
///   xd  = -w (x - xi)     (stable: the CoM follows the DCM),
///   xid =  w (xi - p)     (unstable: the DCM is pushed away from the ZMP p),
///
/// so that the ZMP realising a DCM trajectory is p = xi - xid / w. For a ZMP
/// held constant from t = 0 the cascade has the closed form
///
///   xi(t) = p + (xi0 - p) e^{w t},
///   x(t)  = p + (x0 - p) e^{-w t} + (xi0 - p) sinh(w t),
///
/// which equals the LIPM solution for xi0 = x0 + xd0 / w. All points are world
/// x-y [m].

#include <Eigen/Core>

#include "walk/models/lipm.hpp"

namespace walk {

/// State of the cascade (world x-y).
struct DcmState {
  Eigen::Vector2d com = Eigen::Vector2d::Zero();  ///< x (2) [m]
  Eigen::Vector2d dcm = Eigen::Vector2d::Zero();  ///< xi (2) [m]
};

/// Immutable DCM model built on the LIPM parameters.
class DcmModel {
 public:
  /// Throws walk::Error if the LIPM parameters are not valid (see Lipm).
  explicit DcmModel(const LipmConfig &config = {});

  const Lipm &lipm() const { return lipm_; }
  /// w = sqrt(g / z_c) [1/s].
  double omega() const { return omega_; }

  /// DCM xi = x + xd / w [m].
  Eigen::Vector2d dcm(const Eigen::Vector2d &com, const Eigen::Vector2d &com_velocity) const {
    return com + com_velocity / omega_;
  }
  /// CoM velocity xd = -w (x - xi) [m/s].
  Eigen::Vector2d comVelocity(const Eigen::Vector2d &com, const Eigen::Vector2d &dcm) const {
    return -omega_ * (com - dcm);
  }
  /// DCM velocity xid = w (xi - p) [m/s].
  Eigen::Vector2d dcmVelocity(const Eigen::Vector2d &dcm, const Eigen::Vector2d &zmp) const {
    return omega_ * (dcm - zmp);
  }
  /// ZMP that realises a DCM velocity: p = xi - xid / w [m].
  Eigen::Vector2d zmp(const Eigen::Vector2d &dcm, const Eigen::Vector2d &dcm_velocity) const {
    return dcm - dcm_velocity / omega_;
  }

  /// State after t >= 0 [s] with the ZMP held at `zmp` (closed form above).
  DcmState evolve(const DcmState &initial, const Eigen::Vector2d &zmp, double t) const;

  /// DCM at the start of a phase of duration t [s] with constant ZMP p that
  /// ends at xi_end: xi_start = p + (xi_end - p) e^{-w t} (the backward
  /// recursion of the DCM planner).
  Eigen::Vector2d dcmAtStart(const Eigen::Vector2d &zmp, const Eigen::Vector2d &dcm_end,
                             double t) const;

  /// The constant ZMP that moves the DCM from xi_start to xi_end in t > 0 [s]:
  /// p = (xi_end - xi_start e^{w t}) / (1 - e^{w t}).
  Eigen::Vector2d constantZmp(const Eigen::Vector2d &dcm_start, const Eigen::Vector2d &dcm_end,
                              double t) const;

  /// One exact step of xd = -w (x - xi) over dt > 0 [s] with xi linear from
  /// xi_start to xi_end within the step: x(dt) = e^{-w dt} x + (1 - e^{-w dt})
  /// xi_start
  ///                         + (xi_end - xi_start) (1 - (1 - e^{-w dt}) / (w
  ///                         dt)).
  Eigen::Vector2d comStep(const Eigen::Vector2d &com, const Eigen::Vector2d &dcm_start,
                          const Eigen::Vector2d &dcm_end, double dt) const;

 private:
  Lipm lipm_;
  double omega_ = 0.0;
};

}  // namespace walk
