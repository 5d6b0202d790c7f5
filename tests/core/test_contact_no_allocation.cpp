// The contact geometry used inside control loops allocates nothing once its objects exist:
// SupportPolygon::compute (all three overloads) and the queries on the hull.
#include <gtest/gtest.h>

#include <array>
#include <random>
#include <vector>

#include "support/allocation_counter.hpp"
#include "walk/core/contact/support_polygon.hpp"

namespace walk {
namespace {

TEST(ContactNoAllocation, CounterSeesAnAllocation) {
  test::AllocationCounter counter;
  SupportPolygon poly(8);  // its workspace is heap memory
  EXPECT_GT(counter.count(), 0);
}

TEST(ContactNoAllocation, SupportPolygonComputeAndQueries) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> U(-0.2, 0.2);
  SupportPolygon poly(64);
  Eigen::Matrix2Xd points(2, 40);
  std::vector<SurfaceContact> soles(2);
  for (int i = 0; i < 2; ++i) {
    soles[static_cast<std::size_t>(i)].position = Eigen::Vector3d(0.0, i == 0 ? -0.1 : 0.1, 0.0);
    soles[static_cast<std::size_t>(i)].vertices = SurfaceContact::rectangle(0.2, 0.1);
  }
  std::vector<ContactPoint> feet(4);
  for (std::size_t i = 0; i < feet.size(); ++i) {
    feet[i].position = Eigen::Vector3d(i < 2 ? 0.2 : -0.2, i % 2 == 0 ? -0.1 : 0.1, 0.0);
  }
  const std::array<bool, 2> one_sole = {true, false};
  const std::array<bool, 4> three_feet = {true, true, false, true};
  Eigen::MatrixXd A(64, 2);
  Eigen::VectorXd b(64);
  double sink = 0.0;
  {
    test::AllocationCounter counter;
    for (int round = 0; round < 50; ++round) {
      for (int j = 0; j < points.cols(); ++j) points.col(j) = Eigen::Vector2d(U(rng), U(rng));
      ASSERT_TRUE(poly.compute(points));
      ASSERT_GE(poly.size(), 3);
      const Eigen::Vector2d p(U(rng), U(rng));
      sink += poly.signedDistance(p) + poly.closestPoint(p).x() + poly.area();
      sink += poly.contains(p) ? 1.0 : 0.0;
      ASSERT_EQ(poly.inequalities(A, b), poly.size());
      ASSERT_TRUE(poly.compute(std::span<const SurfaceContact>(soles)));
      EXPECT_EQ(poly.size(), 4);  // the two soles' hull is a rectangle
      ASSERT_TRUE(poly.compute(std::span<const SurfaceContact>(soles), one_sole));
      ASSERT_TRUE(poly.compute(std::span<const ContactPoint>(feet), three_feet));
      EXPECT_EQ(poly.size(), 3);
    }
    EXPECT_EQ(counter.count(), 0);
  }
  EXPECT_TRUE(std::isfinite(sink));
}

}  // namespace
}  // namespace walk
