#include "walk/core/contact/cmp.hpp"

#include <cmath>

namespace walk {

std::optional<Eigen::Vector3d> cmp(const Eigen::Vector3d& com,
                                   const Eigen::Vector3d& ground_reaction_force,
                                   double ground_height, double min_normal_force) {
  if (!com.allFinite() || !ground_reaction_force.allFinite() || !std::isfinite(ground_height)) {
    return std::nullopt;
  }
  const double fz = ground_reaction_force.z();
  if (!(fz > min_normal_force)) return std::nullopt;
  // line c + s F meets z = p_z at s = -(c_z - p_z) / F_z
  const double s = -(com.z() - ground_height) / fz;
  return Eigen::Vector3d(com.x() + s * ground_reaction_force.x(),
                         com.y() + s * ground_reaction_force.y(), ground_height);
}

std::optional<Eigen::Vector3d> cmpFromZmp(const Eigen::Vector3d& zmp, double normal_force,
                                          const Eigen::Vector3d& angular_momentum_rate,
                                          double min_normal_force) {
  if (!zmp.allFinite() || !std::isfinite(normal_force) || !angular_momentum_rate.allFinite()) {
    return std::nullopt;
  }
  if (!(normal_force > min_normal_force)) return std::nullopt;
  return Eigen::Vector3d(zmp.x() + angular_momentum_rate.y() / normal_force,
                         zmp.y() - angular_momentum_rate.x() / normal_force, zmp.z());
}

}  // namespace walk
