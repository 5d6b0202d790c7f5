#pragma once
/// \file
/// Centroidal moment pivot (CMP) on the ground plane z = p_z.
///
/// The CMP is the point where the line through the CoM c parallel to the ground reaction force
/// F meets the ground:
///   cmp = c - ((c_z - p_z) / F_z) F           (x, y; z = p_z)
/// It coincides with the ZMP when the moment about the CoM vanishes. With a rate of angular
/// momentum about the CoM Ldot (world axes) the two differ by
///   cmp_x = zmp_x + Ldot_y / F_z,   cmp_y = zmp_y - Ldot_x / F_z,
/// which is the seed's CMP = p - tau / F_z with the planar "hip torque" tau = (-Ldot_y, Ldot_x)
/// (sagittal plane: tau = -Ldot_y, positive tau pushing the CoM forward:
///  xdd = (g + zdd)/z (x - p) + tau/(M z)).
/// nullopt if F_z <= min_normal_force [N] or an input is not finite, never NaN.

#include <optional>

#include <Eigen/Core>

#include "walk/core/contact/zmp.hpp"

namespace walk {

/// CMP from the CoM c [m] and the total ground reaction force F [N] (world axes).
std::optional<Eigen::Vector3d> cmp(const Eigen::Vector3d& com,
                                   const Eigen::Vector3d& ground_reaction_force,
                                   double ground_height,
                                   double min_normal_force = kMinZmpNormalForce);

/// CMP from the ZMP (on the ground plane, z is kept), the normal ground reaction F_z [N] and
/// the rate of angular momentum about the CoM Ldot [N m] (world axes).
std::optional<Eigen::Vector3d> cmpFromZmp(const Eigen::Vector3d& zmp, double normal_force,
                                          const Eigen::Vector3d& angular_momentum_rate,
                                          double min_normal_force = kMinZmpNormalForce);

}  // namespace walk
