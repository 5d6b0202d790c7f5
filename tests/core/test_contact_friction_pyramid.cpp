// Friction pyramid rows: forces inside the pyramid satisfy the rows, forces outside violate at
// least one, in contact axes and rotated into world axes; the two-sided and one-sided forms
// agree; the inner pyramid lies inside the Coulomb cone.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <Eigen/Geometry>

#include "walk/core/contact/contact_point.hpp"
#include "walk/core/contact/friction_pyramid.hpp"

namespace {

Eigen::Matrix3d randomRotation(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
}

// the defining conditions, written out in contact axes
bool admissible(const Eigen::Vector3d& f, double mu, double f_min, double f_max) {
  return std::abs(f.x()) <= mu * f.z() && std::abs(f.y()) <= mu * f.z() && f.z() >= f_min &&
         f.z() <= f_max;
}

TEST(FrictionPyramid, RowsAreTheMitPyramid) {
  const double mu = 0.4;
  const auto A = walk::frictionPyramidRows(mu);
  // a force on the x face (f_x = mu f_z) makes row 0 active, on the -x face row 1, etc.
  const double fz = 10.0;
  EXPECT_NEAR((A * Eigen::Vector3d(mu * fz, 0, fz))(0), 0.0, 1e-14);
  EXPECT_NEAR((A * Eigen::Vector3d(-mu * fz, 0, fz))(1), 0.0, 1e-14);
  EXPECT_NEAR((A * Eigen::Vector3d(0, mu * fz, fz))(2), 0.0, 1e-14);
  EXPECT_NEAR((A * Eigen::Vector3d(0, -mu * fz, fz))(3), 0.0, 1e-14);
  EXPECT_TRUE(((A * Eigen::Vector3d(0, 0, fz)).array() < 0).all());
}

TEST(FrictionPyramid, ContainsAgreesWithTheDefinitionInContactAndWorldAxes) {
  std::mt19937 rng(40);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int inside = 0, outside = 0;
  for (int k = 0; k < 4000; ++k) {
    walk::ContactPoint c;
    c.position = Eigen::Vector3d(u(rng), u(rng), u(rng));
    c.orientation = randomRotation(rng);
    c.mu = 0.2 + 0.8 * (0.5 + 0.5 * u(rng));
    c.f_min = 5.0;
    c.f_max = 150.0;
    const Eigen::Vector3d f_local(100 * u(rng), 100 * u(rng), 100 + 100 * u(rng));
    // skip forces within rounding of a face
    const double margin = std::min({c.mu * f_local.z() - std::abs(f_local.x()),
                                    c.mu * f_local.z() - std::abs(f_local.y()),
                                    f_local.z() - c.f_min, c.f_max - f_local.z()});
    if (std::abs(margin) < 1e-9) continue;
    const bool expected = admissible(f_local, c.mu, c.f_min, c.f_max);
    (expected ? inside : outside)++;
    EXPECT_EQ(walk::frictionPyramid(c.mu, c.f_min, c.f_max).contains(f_local), expected);
    EXPECT_EQ(walk::frictionPyramid(c).contains(c.orientation * f_local), expected);
    // two-sided form
    const auto bounds = walk::frictionPyramidBounds(c);
    const Eigen::Matrix<double, 5, 1> Cf = bounds.C * (c.orientation * f_local);
    const bool in_bounds = (Cf.array() >= bounds.lb.array()).all() &&
                           (Cf.array() <= bounds.ub.array()).all();
    EXPECT_EQ(in_bounds, expected);
  }
  EXPECT_GT(inside, 500);
  EXPECT_GT(outside, 500);
}

TEST(FrictionPyramid, UnboundedNormalForce) {
  const auto p = walk::frictionPyramid(0.5, 0.0, std::numeric_limits<double>::infinity());
  EXPECT_TRUE(p.contains(Eigen::Vector3d(1e6, -1e6, 3e6)));
  EXPECT_FALSE(p.contains(Eigen::Vector3d(0, 0, -1)));   // pulling is not admissible
  EXPECT_FALSE(p.contains(Eigen::Vector3d(0, 0, std::nan(""))));
}

TEST(FrictionPyramid, InnerPyramidLiesInsideTheCoulombCone) {
  std::mt19937 rng(41);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double mu = 0.6;
  const auto inner = walk::frictionPyramid(walk::innerPyramidMu(mu), 0.0, 1e9);
  const auto outer = walk::frictionPyramid(mu, 0.0, 1e9);
  bool outer_exceeds_cone = false;
  for (int k = 0; k < 5000; ++k) {
    const Eigen::Vector3d f(u(rng), u(rng), 0.5 + 0.5 * u(rng));
    const double tangential = f.head<2>().norm();
    if (inner.contains(f)) EXPECT_LE(tangential, mu * f.z() + 1e-12);
    if (outer.contains(f) && tangential > mu * f.z()) outer_exceeds_cone = true;
  }
  EXPECT_TRUE(outer_exceeds_cone);  // the MIT pyramid circumscribes the cone
}

TEST(ContactPoint, OrientationFromNormalHasNormalAsZAxis) {
  std::mt19937 rng(42);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int k = 0; k < 100; ++k) {
    const Eigen::Vector3d normal(n(rng), n(rng), n(rng));
    const Eigen::Matrix3d R = walk::contactOrientationFromNormal(normal);
    EXPECT_LT((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 1e-14);
    EXPECT_NEAR(R.determinant(), 1.0, 1e-14);
    EXPECT_LT((R.col(2) - normal.normalized()).norm(), 1e-14);
  }
  EXPECT_TRUE(walk::contactOrientationFromNormal(Eigen::Vector3d::Zero()).isIdentity());
}

}  // namespace
