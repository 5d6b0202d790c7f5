// CaptureRegion: convex-polygon operations against their defining properties.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "walk/planners/capture_region.hpp"

namespace {

using walk::CaptureRegion;

CaptureRegion randomPolygon(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<int> n(3, 9);
  const Eigen::Vector2d centre(u(rng), u(rng));
  const double radius = 0.2 + 0.5 * std::abs(u(rng));
  return CaptureRegion::regularPolygon(Eigen::Vector2d::Zero(), radius, n(rng))
      .transformed(M_PI * u(rng), centre);
}

// h_{A+B}(u) = h_A(u) + h_B(u) for every direction u: the defining property of the sum.
TEST(CaptureRegion, MinkowskiSumAddsSupportFunctions) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 50; ++trial) {
    const CaptureRegion a = randomPolygon(rng);
    const CaptureRegion b = randomPolygon(rng);
    const CaptureRegion s = CaptureRegion::minkowskiSum(a, b);
    ASSERT_FALSE(s.empty());
    EXPECT_LE(s.size(), a.size() + b.size());
    EXPECT_GT(s.area(), a.area() + b.area());  // Brunn-Minkowski: strictly larger
    for (int k = 0; k < 90; ++k) {
      const Eigen::Vector2d u(std::cos(0.07 * k), std::sin(0.07 * k));
      EXPECT_NEAR(s.support(u), a.support(u) + b.support(u), 1e-12) << trial << " " << k;
    }
  }
  // Rectangles: the sum is the rectangle of summed extents.
  const CaptureRegion r = CaptureRegion::minkowskiSum(CaptureRegion::rectangle({-1, -2}, {3, 4}),
                                                      CaptureRegion::rectangle({-0.5, 0}, {0, 1}));
  EXPECT_EQ(r.size(), 4);
  EXPECT_NEAR(r.area(), 4.5 * 7.0, 1e-12);
  EXPECT_NEAR(r.support({1, 0}), 3.0, 1e-15);
  EXPECT_NEAR(r.support({0, -1}), 2.0, 1e-15);
}

// A point is in A n B iff it is in both (sampled), and the intersection is convex and CCW.
TEST(CaptureRegion, IntersectionIsTheCommonPart) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  for (int trial = 0; trial < 50; ++trial) {
    const CaptureRegion a = randomPolygon(rng);
    const CaptureRegion b = randomPolygon(rng);
    const CaptureRegion c = CaptureRegion::intersection(a, b);
    EXPECT_GE(c.area(), 0.0);
    for (int k = 0; k < 200; ++k) {
      const Eigen::Vector2d p(u(rng), u(rng));
      const double margin = std::min(std::abs(a.signedDistance(p)), std::abs(b.signedDistance(p)));
      if (margin < 1e-9) continue;
      EXPECT_EQ(c.contains(p), a.contains(p) && b.contains(p)) << trial;
    }
  }
  EXPECT_TRUE(CaptureRegion::intersection(CaptureRegion::rectangle({0, 0}, {1, 1}),
                                          CaptureRegion::rectangle({2, 2}, {3, 3}))
                  .empty());
  const CaptureRegion overlap = CaptureRegion::intersection(
      CaptureRegion::rectangle({0, 0}, {2, 2}), CaptureRegion::rectangle({1, -1}, {3, 1}));
  EXPECT_NEAR(overlap.area(), 1.0, 1e-14);
  EXPECT_LT((overlap.centroid() - Eigen::Vector2d(1.5, 0.5)).norm(), 1e-14);
}

TEST(CaptureRegion, ScalingDistanceAndClosestPoint) {
  const CaptureRegion r = CaptureRegion::rectangle({-0.1, -0.05}, {0.1, 0.05});
  const CaptureRegion m = r.translated({1.0, 0.0}).scaled(-2.0);  // reflected and doubled
  EXPECT_NEAR(m.area(), 4.0 * r.area(), 1e-14);
  EXPECT_LT((m.centroid() - Eigen::Vector2d(-2.0, 0.0)).norm(), 1e-14);
  EXPECT_GT(m.area(), 0.0);  // still counter-clockwise
  EXPECT_NEAR(r.signedDistance({0.0, 0.0}), -0.05, 1e-15);
  EXPECT_NEAR(r.signedDistance({0.3, 0.0}), 0.2, 1e-15);
  EXPECT_NEAR(r.signedDistance({0.13, 0.09}), 0.05, 1e-15);
  EXPECT_LT((r.closestPoint({0.3, 0.2}) - Eigen::Vector2d(0.1, 0.05)).norm(), 1e-15);
  EXPECT_TRUE(CaptureRegion().empty());
  EXPECT_TRUE(std::isinf(CaptureRegion().signedDistance({0, 0})));
  // Regular polygon inscribed in the circle: vertices on it, extents exact on the axes.
  const CaptureRegion disk = CaptureRegion::regularPolygon({0, 0}, 0.4, 32);
  EXPECT_EQ(disk.size(), 32);
  EXPECT_NEAR(disk.support({1, 0}), 0.4, 1e-15);
  EXPECT_NEAR(disk.support({0, 1}), 0.4, 1e-15);
  EXPECT_NEAR(disk.area(), 0.5 * 32 * 0.16 * std::sin(2 * M_PI / 32), 1e-14);
}

}  // namespace
