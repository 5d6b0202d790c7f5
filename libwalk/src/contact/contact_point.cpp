#include "walk/core/contact/contact_point.hpp"

#include <cmath>

#include <Eigen/Geometry>

namespace walk {

Eigen::Matrix3d contactOrientationFromNormal(const Eigen::Vector3d& normal) {
  const double len = normal.norm();
  if (!std::isfinite(len) || len <= 0.0) return Eigen::Matrix3d::Identity();
  const Eigen::Vector3d z = normal / len;
  // x: world x (or world y when the normal is nearly along x) minus its normal component
  Eigen::Vector3d x = std::abs(z.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  x = (x - x.dot(z) * z).normalized();
  Eigen::Matrix3d R;
  R.col(0) = x;
  R.col(1) = z.cross(x);
  R.col(2) = z;
  return R;
}

}  // namespace walk
