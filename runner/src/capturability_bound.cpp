#include "walk/runner/capturability_bound.hpp"

#include <cmath>
#include <limits>

#include <Eigen/Dense>

#include "walk/core/contact/support_polygon.hpp"

namespace walk::runner {

std::optional<double> supportDistance(const Eigen::Matrix2Xd& polygon, const Eigen::Vector2d& p,
                                      const Eigen::Vector2d& direction) {
  const double norm = direction.norm();
  if (!std::isfinite(norm) || norm == 0.0 || !p.allFinite() || !polygon.allFinite()) {
    return std::nullopt;
  }
  const Eigen::Vector2d u = direction / norm;
  SupportPolygon hull(static_cast<int>(std::max<Eigen::Index>(polygon.cols(), 1)));
  if (!hull.compute(polygon, 1e-9)) return std::nullopt;
  if (hull.size() < 3 || hull.signedDistance(p) > 0.0) return 0.0;
  Eigen::MatrixXd A(hull.inequalityCount(), 2);
  Eigen::VectorXd b(hull.inequalityCount());
  const int rows = hull.inequalities(A, b);
  double d = std::numeric_limits<double>::infinity();
  for (int i = 0; i < rows; ++i) {
    const double along = A.row(i).dot(u);
    if (along > 1e-12) d = std::min(d, (b(i) - A.row(i).dot(p)) / along);
  }
  return std::isfinite(d) ? std::max(d, 0.0) : 0.0;
}

std::optional<CapturabilityBound> capturabilityBound(double mass, const Eigen::Vector3d& com,
                                                     const Eigen::Matrix2Xd& polygon,
                                                     double ground_height,
                                                     const Eigen::Vector3d& push_direction,
                                                     double gravity, std::string* why) {
  const auto fail = [why](const std::string& reason) -> std::optional<CapturabilityBound> {
    if (why != nullptr) *why = reason;
    return std::nullopt;
  };
  if (!(mass > 0) || !std::isfinite(mass)) return fail("the mass is not positive");
  if (!(gravity > 0) || !std::isfinite(gravity)) return fail("gravity is not positive");
  const double z_c = com.z() - ground_height;
  if (!(z_c > 0) || !std::isfinite(z_c)) return fail("the CoM is not above the ground");
  if (!(push_direction.head<2>().norm() > 1e-12)) {
    return fail("the push has no horizontal direction");
  }
  const auto d = supportDistance(polygon, com.head<2>(), push_direction.head<2>());
  if (!d) return fail("the support polygon or the CoM is not finite");
  CapturabilityBound bound;
  bound.mass = mass;
  bound.omega = std::sqrt(gravity / z_c);
  bound.distance = *d;
  bound.impulse = mass * bound.omega * *d;
  return bound;
}

}  // namespace walk::runner
