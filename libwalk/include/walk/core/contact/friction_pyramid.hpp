#pragma once
/// \file
/// Linearised friction cone (four-sided pyramid) and normal-force bounds of a contact force.
///
/// In the contact frame (z = normal) a force f = (f_x, f_y, f_z) is admissible if
///   |f_x| <= mu f_z,  |f_y| <= mu f_z,  f_min <= f_z <= f_max,
/// i.e. the pyramid rows (MIT Cheetah convention, seed 000, written as A f <= 0)
///   [ 1  0 -mu ]
///   [-1  0 -mu ] f <= 0
///   [ 0  1 -mu ]
///   [ 0 -1 -mu ]
/// plus -f_z <= -f_min and f_z <= f_max. In world axes (f_W = R f_C) the rows become A R^T.
/// The MIT two-sided rows [1 0 mu; 1 0 -mu; 0 1 mu; 0 1 -mu; 0 0 1] with bounds
/// [0, inf], [-inf, 0], [0, inf], [-inf, 0], [f_min, f_max] describe the same set (row
/// [1 0 mu] f >= 0 is row [-1 0 -mu] f <= 0); frictionPyramidBounds() uses the rows above.
/// This pyramid circumscribes the Coulomb cone |f_t| <= mu f_z (it admits tangential forces up
/// to sqrt(2) mu f_z along the diagonals); use innerPyramidMu(mu) = mu / sqrt(2) for the
/// inscribed pyramid when the true cone must not be exceeded.

#include <cmath>

#include <Eigen/Core>

#include "walk/core/contact/contact_point.hpp"
#include "walk/core/contact/surface_contact.hpp"

namespace walk {

/// The four pyramid rows [1 0 -mu; -1 0 -mu; 0 1 -mu; 0 -1 -mu] (4 x 3, contact axes): A f <= 0.
Eigen::Matrix<double, 4, 3> frictionPyramidRows(double mu);

/// One-sided form A f <= b, 6 rows: 0..3 the pyramid (b = 0), 4: -n^T f <= -f_min,
/// 5: n^T f <= f_max (b = +infinity without an upper bound). f is (3 x 1) in the axes the rows
/// were built for (contact or world, see the builders).
struct FrictionPyramid {
  Eigen::Matrix<double, 6, 3> A;  ///< (6 x 3) inequality rows
  Eigen::Matrix<double, 6, 1> b;  ///< (6 x 1) right-hand sides

  /// True if A f <= b + tol holds row-wise (and f is finite).
  bool contains(const Eigen::Vector3d& f, double tol = 0.0) const;
};

/// Two-sided form lb <= C f <= ub for the QP (walk/core/qp), 5 rows: 0..3 the pyramid rows with
/// lb = -infinity, ub = 0; row 4 the normal n^T with [f_min, f_max].
struct FrictionPyramidBounds {
  Eigen::Matrix<double, 5, 3> C;   ///< (5 x 3)
  Eigen::Matrix<double, 5, 1> lb;  ///< (5 x 1)
  Eigen::Matrix<double, 5, 1> ub;  ///< (5 x 1)
};

/// Rows in contact axes for friction coefficient mu and normal bounds [f_min, f_max] [N].
FrictionPyramid frictionPyramid(double mu, double f_min, double f_max);
/// Rows in world axes for the force of a point contact (A_W = A_C R^T).
FrictionPyramid frictionPyramid(const ContactPoint& contact);
/// Rows in world axes for the net force of a surface contact (mu, total normal-force bounds).
FrictionPyramid frictionPyramid(const SurfaceContact& contact);

/// Two-sided rows in contact axes.
FrictionPyramidBounds frictionPyramidBounds(double mu, double f_min, double f_max);
/// Two-sided rows in world axes for a point contact.
FrictionPyramidBounds frictionPyramidBounds(const ContactPoint& contact);
/// Two-sided rows in world axes for the net force of a surface contact.
FrictionPyramidBounds frictionPyramidBounds(const SurfaceContact& contact);

/// Coefficient of the pyramid inscribed in the Coulomb cone of coefficient mu.
inline double innerPyramidMu(double mu) { return mu / std::sqrt(2.0); }

}  // namespace walk
