#pragma once
/// \file
/// The hat (skew) map R^3 -> so(3) and its inverse, the vee (unskew) map.
///
///   skew(a) = [  0   -a_z   a_y ]        skew(a) b = a x b   for all b in R^3
///             [ a_z    0   -a_x ]
///             [-a_y   a_x    0  ]
///
///   unskew(S) = (S_32, S_13, S_21) of the antisymmetric part (S - S^T)/2, so that
///   unskew(skew(a)) = a, and for a matrix that is not exactly antisymmetric unskew returns the
///   vee of its nearest antisymmetric matrix.

#include <Eigen/Core>

namespace walk {

/// Hat map: the 3 x 3 antisymmetric matrix with skew(a) b = a x b.
inline Eigen::Matrix3d skew(const Eigen::Vector3d& a) {
  Eigen::Matrix3d S;
  S << 0.0, -a.z(), a.y(),
       a.z(), 0.0, -a.x(),
       -a.y(), a.x(), 0.0;
  return S;
}

/// Vee map: the 3-vector of the antisymmetric part of S (inverse of skew on so(3)).
inline Eigen::Vector3d unskew(const Eigen::Matrix3d& S) {
  return Eigen::Vector3d(0.5 * (S(2, 1) - S(1, 2)), 0.5 * (S(0, 2) - S(2, 0)),
                         0.5 * (S(1, 0) - S(0, 1)));
}

}  // namespace walk
