// Surface contact: sole vertices in world coordinates, vertex point contacts, and the net
// wrench of admissible vertex forces (its force lies in the pyramid, its CoP in the sole).
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include <Eigen/Geometry>

#include "walk/core/contact/friction_pyramid.hpp"
#include "walk/core/contact/grasp_map.hpp"
#include "walk/core/contact/support_polygon.hpp"
#include "walk/core/contact/surface_contact.hpp"
#include "walk/core/contact/zmp.hpp"

namespace {

TEST(SurfaceContact, RectangleIsCounterClockwiseAndCentred) {
  const Eigen::Matrix2Xd v = walk::SurfaceContact::rectangle(0.19, 0.095, {0.02, -0.01});
  ASSERT_EQ(v.cols(), 4);
  EXPECT_LT((v.rowwise().mean() - Eigen::Vector2d(0.02, -0.01)).norm(), 1e-15);
  double twice_area = 0.0;
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector2d a = v.col(i), b = v.col((i + 1) % 4);
    twice_area += a.x() * b.y() - a.y() * b.x();
  }
  EXPECT_NEAR(0.5 * twice_area, 0.19 * 0.095, 1e-15);  // positive: counter-clockwise
}

TEST(SurfaceContact, VertexWorldAndVertexContact) {
  walk::SurfaceContact sole;
  sole.position = Eigen::Vector3d(0.3, -0.1, 0.05);
  sole.orientation = (Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()) *
                      Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX())).toRotationMatrix();
  sole.mu = 0.5;
  sole.f_max = 800.0;
  sole.vertices = walk::SurfaceContact::rectangle(0.2, 0.1);
  for (int i = 0; i < sole.vertexCount(); ++i) {
    const Eigen::Vector3d local(sole.vertices(0, i), sole.vertices(1, i), 0.0);
    EXPECT_LT((sole.vertexWorld(i) - (sole.position + sole.orientation * local)).norm(), 1e-15);
    // vertices lie in the contact plane
    EXPECT_NEAR(sole.normal().dot(sole.vertexWorld(i) - sole.position), 0.0, 1e-15);
    const walk::ContactPoint c = sole.vertexContact(i);
    EXPECT_EQ(c.position, sole.vertexWorld(i));
    EXPECT_EQ(c.orientation, sole.orientation);
    EXPECT_EQ(c.mu, sole.mu);
    EXPECT_EQ(c.f_min, 0.0);
    EXPECT_EQ(c.f_max, sole.f_max);
  }
}

TEST(SurfaceContact, AdmissibleVertexForcesGiveAnAdmissibleNetWrench) {
  // the pyramid is a convex cone, so the sum of admissible vertex forces is admissible, and the
  // CoP of the net wrench lies in the sole (flat sole on the ground)
  std::mt19937 rng(90);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  walk::SurfaceContact sole;
  sole.position = Eigen::Vector3d(0.1, 0.2, 0.0);
  sole.orientation = Eigen::AngleAxisd(-0.7, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  sole.mu = 0.6;
  sole.vertices = walk::SurfaceContact::rectangle(0.19, 0.095);
  std::vector<walk::SurfaceContact> one{sole};
  walk::SupportPolygon poly;
  ASSERT_TRUE(poly.compute(std::span<const walk::SurfaceContact>(one)));
  const auto net_pyramid = walk::frictionPyramid(sole);
  for (int trial = 0; trial < 200; ++trial) {
    walk::Vector6d wrench_about_origin = walk::Vector6d::Zero();
    for (int i = 0; i < sole.vertexCount(); ++i) {
      const walk::ContactPoint c = sole.vertexContact(i);
      const double fz = 100.0 * u(rng);
      const Eigen::Vector3d f_local(sole.mu * fz * (2 * u(rng) - 1), sole.mu * fz * (2 * u(rng) - 1), fz);
      ASSERT_TRUE(walk::frictionPyramid(c).contains(c.orientation * f_local, 1e-12));
      wrench_about_origin += walk::graspMap(c, sole.position) * f_local;
    }
    EXPECT_TRUE(net_pyramid.contains(wrench_about_origin.head<3>(), 1e-9));
    const walk::ContactWrench w{sole.position, wrench_about_origin.head<3>(),
                                wrench_about_origin.tail<3>()};
    const auto cop = walk::zmp(w, 0.0);
    ASSERT_TRUE(cop.has_value());
    EXPECT_LE(poly.signedDistance(cop->head<2>()), 1e-12);
  }
}

}  // namespace
