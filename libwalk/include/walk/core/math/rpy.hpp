#pragma once
/// \file
/// Roll-pitch-yaw angles and their rates.
///
/// Convention (Z-Y-X, intrinsic yaw, then pitch, then roll; the same as extrinsic X-Y-Z):
///   rpy = (roll phi, pitch theta, yaw psi) [rad]
///   R(rpy) = Rz(psi) Ry(theta) Rx(phi)                 (body-to-world rotation)
/// rotationToRpy returns pitch in [-pi/2, pi/2] and roll, yaw in (-pi, pi]. At the gimbal lock
/// (|cos pitch| ~ 0) only roll -/+ yaw is defined; roll is then set to 0.
///
/// Rates: the angular velocity is linear in the rpy rates,
///   omega_world = E_w(rpy) rpy_dot,   E_w = [ c_psi c_th  -s_psi  0 ]
///                                            [ s_psi c_th   c_psi  0 ]
///                                            [   -s_th        0    1 ]
///   omega_body  = E_b(rpy) rpy_dot = R^T E_w rpy_dot,
///                                     E_b = [ 1     0       -s_th     ]
///                                            [ 0   c_phi   s_phi c_th ]
///                                            [ 0  -s_phi   c_phi c_th ]
/// Both are singular at cos(pitch) = 0; their inverses are returned as std::nullopt there.

#include <optional>

#include <Eigen/Core>

namespace walk {

/// Elementary rotations about x, y, z by angle a [rad].
Eigen::Matrix3d rotationX(double a);
Eigen::Matrix3d rotationY(double a);
Eigen::Matrix3d rotationZ(double a);

/// R = Rz(yaw) Ry(pitch) Rx(roll) for rpy = (roll, pitch, yaw) [rad].
Eigen::Matrix3d rpyToRotation(const Eigen::Vector3d& rpy);

/// (roll, pitch, yaw) of a rotation matrix, pitch in [-pi/2, pi/2]; see the file comment.
Eigen::Vector3d rotationToRpy(const Eigen::Matrix3d& R);

/// E_w(rpy): omega_world = E_w rpy_dot (3 x 3).
Eigen::Matrix3d rpyRateToWorldAngularVelocity(const Eigen::Vector3d& rpy);

/// E_b(rpy): omega_body = E_b rpy_dot (3 x 3).
Eigen::Matrix3d rpyRateToBodyAngularVelocity(const Eigen::Vector3d& rpy);

/// E_w^-1: rpy_dot = E_w^-1 omega_world; nullopt if |cos pitch| < min_cos_pitch.
std::optional<Eigen::Matrix3d> worldAngularVelocityToRpyRate(const Eigen::Vector3d& rpy,
                                                             double min_cos_pitch = 1e-9);

/// E_b^-1: rpy_dot = E_b^-1 omega_body; nullopt if |cos pitch| < min_cos_pitch.
std::optional<Eigen::Matrix3d> bodyAngularVelocityToRpyRate(const Eigen::Vector3d& rpy,
                                                            double min_cos_pitch = 1e-9);

}  // namespace walk
