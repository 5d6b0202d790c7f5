#pragma once
/// \file
/// Exponential and logarithm of the rotation group SO(3), and the rotation error.
///
/// Rotation vector w = theta * n (axis n, |n| = 1, angle theta = |w| in rad).
///   so3Exp(w) = I + (sin theta / theta) [w]x + ((1 - cos theta) / theta^2) [w]x^2   (Rodrigues)
///   so3Log(R) = w with so3Exp(w) = R and |w| <= pi.
/// Both use Taylor series near theta = 0; so3Log goes through the unit quaternion of R, which is
/// well conditioned near theta = pi (where the axis from the antisymmetric part of R is not).
/// At exactly theta = pi both w and -w are valid logarithms; either may be returned.
/// These are pure functions without a status: non-finite input gives non-finite output.

#include <Eigen/Core>

namespace walk {

/// Rotation matrix exp([w]x) of the rotation vector w (rad, any length).
Eigen::Matrix3d so3Exp(const Eigen::Vector3d& w);

/// Rotation vector of R (|result| in [0, pi]). R must be a rotation matrix (orthonormal,
/// det +1) to rounding; the result is that of the nearest rotation's quaternion otherwise.
Eigen::Vector3d so3Log(const Eigen::Matrix3d& R);

/// Rotation error e = log(R_d R^T) (rad, world axes): the rotation vector, expressed in the
/// world frame, that rotates the current orientation R onto the desired orientation R_d, i.e.
/// so3Exp(e) R = R_d. A proportional angular-velocity command omega = K e (world axes) drives
/// R towards R_d. |e| <= pi.
Eigen::Vector3d rotationError(const Eigen::Matrix3d& R_desired, const Eigen::Matrix3d& R);

/// Nearest rotation matrix (in the Frobenius norm) to M, by SVD with the determinant fixed to +1;
/// for re-orthonormalising an integrated orientation.
Eigen::Matrix3d projectToSO3(const Eigen::Matrix3d& M);

}  // namespace walk
