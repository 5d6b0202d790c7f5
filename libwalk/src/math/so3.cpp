#include "walk/core/math/so3.hpp"

#include <cmath>

#include <Eigen/Geometry>
#include <Eigen/SVD>

#include "walk/core/math/skew.hpp"

namespace walk {

Eigen::Matrix3d so3Exp(const Eigen::Vector3d& w) {
  const double theta2 = w.squaredNorm();
  const double theta = std::sqrt(theta2);
  // a = sin(theta)/theta, b = (1 - cos(theta))/theta^2, by series below 1e-4 rad
  double a, b;
  if (theta < 1e-4) {
    a = 1.0 - theta2 / 6.0 * (1.0 - theta2 / 20.0);
    b = 0.5 - theta2 / 24.0 * (1.0 - theta2 / 30.0);
  } else {
    a = std::sin(theta) / theta;
    b = (1.0 - std::cos(theta)) / theta2;
  }
  const Eigen::Matrix3d W = skew(w);
  return Eigen::Matrix3d::Identity() + a * W + b * W * W;
}

Eigen::Vector3d so3Log(const Eigen::Matrix3d& R) {
  // unit quaternion q = (cos(theta/2), sin(theta/2) n) with the hemisphere q.w >= 0
  Eigen::Quaterniond q(R);
  q.normalize();
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  const Eigen::Vector3d v = q.vec();
  const double s = v.norm();  // sin(theta/2)
  const double c = q.w();     // cos(theta/2) >= 0
  // w = (theta / s) v with theta = 2 atan2(s, c); series of 2 atan(s/c)/s for small s
  double factor;
  if (s < 1e-6 * c) {
    const double r2 = (s / c) * (s / c);
    factor = 2.0 / c * (1.0 - r2 / 3.0);
  } else {
    factor = 2.0 * std::atan2(s, c) / s;
  }
  return factor * v;
}

Eigen::Vector3d rotationError(const Eigen::Matrix3d& R_desired, const Eigen::Matrix3d& R) {
  return so3Log(R_desired * R.transpose());
}

Eigen::Matrix3d projectToSO3(const Eigen::Matrix3d& M) {
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(M, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  if ((svd.matrixU() * svd.matrixV().transpose()).determinant() < 0.0) D(2, 2) = -1.0;
  return svd.matrixU() * D * svd.matrixV().transpose();
}

}  // namespace walk
