#pragma once
/// \file
/// The LIPM capturability bound on a push: the largest impulse an ankle strategy can absorb.
///
/// A linear inverted pendulum of mass M and constant CoM height z_c (omega = sqrt(g / z_c))
/// whose ZMP may move up to a distance d ahead of the CoM's ground point recovers from a CoM
/// velocity jump Delta v as long as its capture point c + Delta v / omega stays within reach,
/// Delta v <= omega d, i.e. from an impulse
///
///   J_max = M omega d                                                        [N s]
///
/// (DESIGN.md section 9; planners_test_capture_point checks the same bound on the model). Here
/// d is measured in world x-y from the initial CoM's ground point p along the push's horizontal
/// direction u to the boundary of the initial support polygon {x : A x <= b}:
///
///   d = min over edges i with a_i . u > 0 of (b_i - a_i . p) / (a_i . u),
///
/// and 0 when p is outside the polygon or the polygon has no area (one foot's edge, a point).
/// z_c is the initial CoM height above the ground height.

#include <optional>
#include <string>

#include <Eigen/Core>

namespace walk::runner {

/// The bound and the quantities it is made of.
struct CapturabilityBound {
  double impulse = 0.0;   ///< M omega d [N s]
  double mass = 0.0;      ///< M [kg]
  double omega = 0.0;     ///< sqrt(g / z_c) [1/s]
  double distance = 0.0;  ///< d [m]
};

/// Distance d from p along the horizontal direction `direction` (need not be unit, must not be
/// zero) to the boundary of the convex hull of `polygon` (2 x k, world x-y [m]); 0 when p is
/// outside or the hull has fewer than 3 corners. std::nullopt for a zero or non-finite
/// direction or non-finite points.
std::optional<double> supportDistance(const Eigen::Matrix2Xd& polygon, const Eigen::Vector2d& p,
                                      const Eigen::Vector2d& direction);

/// The bound for a push along `push_direction` (world; its horizontal part is used) of a robot
/// of `mass` with its initial CoM `com` (world) over `polygon` on ground at `ground_height`,
/// gravity magnitude `gravity`. std::nullopt with `why` set when it does not exist: a vertical
/// push, a CoM not above the ground, a non-positive mass or gravity.
std::optional<CapturabilityBound> capturabilityBound(double mass, const Eigen::Vector3d& com,
                                                     const Eigen::Matrix2Xd& polygon,
                                                     double ground_height,
                                                     const Eigen::Vector3d& push_direction,
                                                     double gravity, std::string* why = nullptr);

}  // namespace walk::runner
