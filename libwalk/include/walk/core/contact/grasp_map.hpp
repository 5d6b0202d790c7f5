#pragma once
/// \file
/// Grasp map: from contact forces to the net wrench about a reference point (seed 001, Ott).
///
/// Wrenches are 6-vectors [force (3); moment (3)] in world axes, the moment taken about the
/// reference point p_ref (e.g. the CoM). A point contact i at p_i with orientation R_i
/// (world_R_contact) and force f_i in contact axes contributes
///   w_i = G_i f_i,   G_i = [ R_i ; hat(p_i - p_ref) R_i ]        (6 x 3)
/// so sum_i G_i f_i = [sum f_W,i ; sum (p_i - p_ref) x f_W,i]. For forces already in world axes
/// pass R_i = I. A surface contact wrench [f_C; tau_C] (contact axes, moment about the contact
/// origin p_i) maps by the 6 x 6 G_i = [R_i 0; hat(p_i - p_ref) R_i  R_i].

#include <span>

#include <Eigen/Core>

#include "walk/core/contact/contact_point.hpp"
#include "walk/core/contact/surface_contact.hpp"

namespace walk {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix63d = Eigen::Matrix<double, 6, 3>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

/// G_i = [R; hat(p - p_ref) R] (6 x 3) for a point force at p [m] in the axes of R.
Matrix63d graspMap(const Eigen::Vector3d& p, const Eigen::Matrix3d& R,
                   const Eigen::Vector3d& p_ref);
/// G_i of a point contact (force in contact axes).
Matrix63d graspMap(const ContactPoint& contact, const Eigen::Vector3d& p_ref);
/// G_i = [I; hat(p - p_ref)] (6 x 3) for a force in world axes at p.
Matrix63d graspMapWorld(const Eigen::Vector3d& p, const Eigen::Vector3d& p_ref);

/// 6 x 6 map of a contact wrench [f; tau] (axes of R, moment about p) to the world wrench
/// about p_ref: [R 0; hat(p - p_ref) R  R].
Matrix6d wrenchGraspMap(const Eigen::Vector3d& p, const Eigen::Matrix3d& R,
                        const Eigen::Vector3d& p_ref);
/// 6 x 6 map of a surface contact's wrench (contact axes, about its origin).
Matrix6d wrenchGraspMap(const SurfaceContact& contact, const Eigen::Vector3d& p_ref);

/// Fills G = [G_1 ... G_k] (6 x 3k) for point contacts with forces in contact axes, or in world
/// axes if world_axes is true. Returns false (G untouched) unless G is 6 x 3k. Allocates nothing.
bool graspMatrix(std::span<const ContactPoint> contacts, const Eigen::Vector3d& p_ref,
                 Eigen::Ref<Eigen::MatrixXd> G, bool world_axes = false);

}  // namespace walk
