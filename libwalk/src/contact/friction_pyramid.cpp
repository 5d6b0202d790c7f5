#include "walk/core/contact/friction_pyramid.hpp"

#include <limits>

namespace walk {

Eigen::Matrix<double, 4, 3> frictionPyramidRows(double mu) {
  Eigen::Matrix<double, 4, 3> A;
  A << 1.0, 0.0, -mu,
       -1.0, 0.0, -mu,
       0.0, 1.0, -mu,
       0.0, -1.0, -mu;
  return A;
}

bool FrictionPyramid::contains(const Eigen::Vector3d& f, double tol) const {
  if (!f.allFinite()) return false;
  return ((A * f).array() <= b.array() + tol).all();
}

FrictionPyramid frictionPyramid(double mu, double f_min, double f_max) {
  FrictionPyramid p;
  p.A.topRows<4>() = frictionPyramidRows(mu);
  p.A.row(4) << 0.0, 0.0, -1.0;
  p.A.row(5) << 0.0, 0.0, 1.0;
  p.b << 0.0, 0.0, 0.0, 0.0, -f_min, f_max;
  return p;
}

namespace {

// rows in contact axes times R^T: A_C f_C = A_C R^T f_W
FrictionPyramid toWorld(FrictionPyramid p, const Eigen::Matrix3d& R) {
  p.A = (p.A * R.transpose()).eval();
  return p;
}

FrictionPyramidBounds toWorld(FrictionPyramidBounds p, const Eigen::Matrix3d& R) {
  p.C = (p.C * R.transpose()).eval();
  return p;
}

}  // namespace

FrictionPyramid frictionPyramid(const ContactPoint& contact) {
  return toWorld(frictionPyramid(contact.mu, contact.f_min, contact.f_max), contact.orientation);
}

FrictionPyramid frictionPyramid(const SurfaceContact& contact) {
  return toWorld(frictionPyramid(contact.mu, contact.f_min, contact.f_max), contact.orientation);
}

FrictionPyramidBounds frictionPyramidBounds(double mu, double f_min, double f_max) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  FrictionPyramidBounds p;
  p.C.topRows<4>() = frictionPyramidRows(mu);
  p.C.row(4) << 0.0, 0.0, 1.0;
  p.lb << -inf, -inf, -inf, -inf, f_min;
  p.ub << 0.0, 0.0, 0.0, 0.0, f_max;
  return p;
}

FrictionPyramidBounds frictionPyramidBounds(const ContactPoint& contact) {
  return toWorld(frictionPyramidBounds(contact.mu, contact.f_min, contact.f_max),
                 contact.orientation);
}

FrictionPyramidBounds frictionPyramidBounds(const SurfaceContact& contact) {
  return toWorld(frictionPyramidBounds(contact.mu, contact.f_min, contact.f_max),
                 contact.orientation);
}

}  // namespace walk
