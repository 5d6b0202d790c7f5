#pragma once
/// \file
/// A point contact: a single force (no moment) at a point of the robot touching the environment,
/// e.g. a quadruped's spherical foot.
///
/// Frames: the contact frame C has origin `position` and axes the columns of `orientation`
/// (world_R_contact, 3 x 3); its z axis is the contact normal, pointing from the environment into
/// the robot. A force f_C in contact axes is f_W = R f_C in world axes. The force is the one the
/// environment exerts on the robot; it is admissible if it lies in the friction pyramid with
/// coefficient mu and its normal component f_n = n . f is within [f_min, f_max].

#include <limits>

#include <Eigen/Core>

namespace walk {

struct ContactPoint {
  /// Contact point in world coordinates [m].
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  /// world_R_contact; its third column is the unit contact normal (world axes).
  Eigen::Matrix3d orientation = Eigen::Matrix3d::Identity();
  /// Coulomb friction coefficient (tangential <= mu * normal), > 0.
  double mu = 0.7;
  /// Lower bound of the normal force [N], >= 0 (unilateral contact).
  double f_min = 0.0;
  /// Upper bound of the normal force [N]; +infinity for no bound.
  double f_max = std::numeric_limits<double>::infinity();

  /// Unit contact normal in world axes (third column of orientation).
  Eigen::Vector3d normal() const { return orientation.col(2); }
};

/// Contact orientation (world_R_contact) with z axis along the given normal (normalised here)
/// and x axis the projection of the world x axis (or world y when the normal is along x).
/// A zero or non-finite normal gives the identity.
Eigen::Matrix3d contactOrientationFromNormal(const Eigen::Vector3d& normal);

}  // namespace walk
