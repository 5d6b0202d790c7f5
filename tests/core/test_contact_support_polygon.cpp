// Support polygon: the hull against a brute-force extreme-point test (a point is a hull vertex
// iff it is not in the convex hull of the other points) on random clouds with duplicates and
// collinear points; signed distance on a square; inequality rows; contacts; degenerate hulls.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "walk/core/contact/support_polygon.hpp"

namespace {

double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
}

// q on the closed segment [a, b] (exact arithmetic on integer coordinates)
bool onSegment(const Eigen::Vector2d& q, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return cross(a, b, q) == 0.0 && q.x() >= std::min(a.x(), b.x()) &&
         q.x() <= std::max(a.x(), b.x()) && q.y() >= std::min(a.y(), b.y()) &&
         q.y() <= std::max(a.y(), b.y());
}

// q in the closed non-degenerate triangle abc
bool inTriangle(const Eigen::Vector2d& q, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                const Eigen::Vector2d& c) {
  const double d = cross(a, b, c);
  if (d == 0.0) return false;
  const double s1 = cross(a, b, q), s2 = cross(b, c, q), s3 = cross(c, a, q);
  return d > 0 ? (s1 >= 0 && s2 >= 0 && s3 >= 0) : (s1 <= 0 && s2 <= 0 && s3 <= 0);
}

// extreme points of the distinct positions, by Caratheodory: q is not extreme iff it lies in
// a triangle or on a segment of the other distinct points
std::set<std::pair<double, double>> bruteForceHull(const Eigen::Matrix2Xd& pts) {
  std::vector<Eigen::Vector2d> u;
  for (int i = 0; i < pts.cols(); ++i) {
    const Eigen::Vector2d p = pts.col(i);
    if (std::none_of(u.begin(), u.end(), [&](const Eigen::Vector2d& q) { return q == p; }))
      u.push_back(p);
  }
  std::set<std::pair<double, double>> hull;
  const std::size_t n = u.size();
  for (std::size_t q = 0; q < n; ++q) {
    bool inside = false;
    for (std::size_t a = 0; a < n && !inside; ++a) {
      if (a == q) continue;
      for (std::size_t b = a + 1; b < n && !inside; ++b) {
        if (b == q) continue;
        if (onSegment(u[q], u[a], u[b])) inside = true;
        for (std::size_t c = b + 1; c < n && !inside; ++c) {
          if (c == q) continue;
          if (inTriangle(u[q], u[a], u[b], u[c])) inside = true;
        }
      }
    }
    if (!inside) hull.insert({u[q].x(), u[q].y()});
  }
  return hull;
}

std::set<std::pair<double, double>> hullSet(const walk::SupportPolygon& poly) {
  std::set<std::pair<double, double>> s;
  for (int i = 0; i < poly.size(); ++i) s.insert({poly.vertex(i).x(), poly.vertex(i).y()});
  return s;
}

TEST(SupportPolygon, MatchesBruteForceHullOnIntegerCloudsWithDuplicatesAndCollinearPoints) {
  std::mt19937 rng(60);
  walk::SupportPolygon poly(64);
  for (int trial = 0; trial < 300; ++trial) {
    const int k = 1 + trial % 25;
    const int range = 1 + trial % 4;  // small grids: many duplicates and collinear triples
    std::uniform_int_distribution<int> c(-range, range);
    Eigen::Matrix2Xd pts(2, k);
    for (int i = 0; i < k; ++i) pts.col(i) = Eigen::Vector2d(c(rng), c(rng));
    if (trial % 7 == 0) pts.row(1).setConstant(1.0);  // all collinear
    ASSERT_TRUE(poly.compute(pts));
    const auto expected = bruteForceHull(pts);
    EXPECT_EQ(hullSet(poly), expected) << "trial " << trial;
    EXPECT_EQ(poly.size(), static_cast<int>(expected.size()));
    // counter-clockwise strict corners, every input point contained
    if (poly.size() >= 3) {
      for (int i = 0; i < poly.size(); ++i) {
        EXPECT_GT(cross(poly.vertex(i), poly.vertex((i + 1) % poly.size()),
                        poly.vertex((i + 2) % poly.size())), 0.0);
      }
    }
    for (int i = 0; i < k; ++i) EXPECT_TRUE(poly.contains(pts.col(i), 1e-12));
  }
}

TEST(SupportPolygon, MatchesBruteForceHullOnRandomRealClouds) {
  std::mt19937 rng(61);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  walk::SupportPolygon poly(64);
  for (int trial = 0; trial < 100; ++trial) {
    const int k = 3 + trial % 30;
    Eigen::Matrix2Xd pts(2, k);
    for (int i = 0; i < k; ++i) pts.col(i) = Eigen::Vector2d(u(rng), u(rng));
    pts.col(k - 1) = pts.col(0);  // a duplicate
    ASSERT_TRUE(poly.compute(pts));
    EXPECT_EQ(hullSet(poly), bruteForceHull(pts)) << "trial " << trial;
  }
}

TEST(SupportPolygon, SignedDistanceOnUnitSquare) {
  Eigen::Matrix2Xd sq(2, 5);
  sq << 0, 1, 1, 0, 0.5,
        0, 0, 1, 1, 0.5;
  walk::SupportPolygon poly;
  ASSERT_TRUE(poly.compute(sq));
  ASSERT_EQ(poly.size(), 4);
  EXPECT_NEAR(poly.area(), 1.0, 1e-15);
  EXPECT_LT((poly.centroid() - Eigen::Vector2d(0.5, 0.5)).norm(), 1e-15);
  EXPECT_NEAR(poly.signedDistance({0.5, 0.5}), -0.5, 1e-15);
  EXPECT_NEAR(poly.signedDistance({0.5, 0.1}), -0.1, 1e-15);
  EXPECT_NEAR(poly.signedDistance({0.9, 0.7}), -0.1, 1e-15);
  EXPECT_NEAR(poly.signedDistance({1.0, 0.3}), 0.0, 1e-15);
  EXPECT_NEAR(poly.signedDistance({2.0, 0.5}), 1.0, 1e-15);
  EXPECT_NEAR(poly.signedDistance({-0.5, 0.5}), 0.5, 1e-15);
  EXPECT_NEAR(poly.signedDistance({2.0, 2.0}), std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(poly.signedDistance({-3.0, -4.0}), 5.0, 1e-15);
  EXPECT_TRUE(poly.contains({0.2, 0.9}));
  EXPECT_TRUE(poly.contains({1.0, 1.0}));
  EXPECT_FALSE(poly.contains({1.0 + 1e-9, 0.5}));
  EXPECT_LT((poly.closestPoint({2.0, 2.0}) - Eigen::Vector2d(1, 1)).norm(), 1e-15);
  EXPECT_LT((poly.closestPoint({0.5, -2.0}) - Eigen::Vector2d(0.5, 0)).norm(), 1e-15);
}

TEST(SupportPolygon, InequalityRowsAgreeWithSignedDistance) {
  // inside: A p <= b and -signedDistance = min_i (b_i - a_i p) (distance to the nearest edge
  // line); outside: some row violated and signedDistance = |p - closestPoint(p)|
  std::mt19937 rng(62);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  walk::SupportPolygon poly(32);
  for (int trial = 0; trial < 30; ++trial) {
    Eigen::Matrix2Xd pts(2, 12);
    for (int i = 0; i < 12; ++i) pts.col(i) = Eigen::Vector2d(u(rng), 0.5 * u(rng));
    ASSERT_TRUE(poly.compute(pts));
    const int m = poly.inequalityCount();
    Eigen::MatrixXd A(m, 2);
    Eigen::VectorXd b(m);
    ASSERT_EQ(poly.inequalities(A, b), m);
    for (int k = 0; k < 200; ++k) {
      const Eigen::Vector2d p(1.5 * u(rng), 1.5 * u(rng));
      const Eigen::VectorXd slack = b - A * p;
      const double sd = poly.signedDistance(p);
      if (sd < 0) {
        EXPECT_GE(slack.minCoeff(), 0.0);
        EXPECT_NEAR(-sd, slack.minCoeff(), 1e-12);
        EXPECT_LT((poly.closestPoint(p) - p).norm(), 1e-15);
      } else {
        EXPECT_LE(slack.minCoeff(), 1e-12);
        EXPECT_NEAR(sd, (p - poly.closestPoint(p)).norm(), 1e-12);
        EXPECT_LE(poly.signedDistance(poly.closestPoint(p)), 1e-12);
      }
    }
  }
}

TEST(SupportPolygon, DegenerateHulls) {
  walk::SupportPolygon poly;
  // empty
  ASSERT_TRUE(poly.compute(Eigen::Matrix2Xd(2, 0)));
  EXPECT_TRUE(poly.empty());
  EXPECT_EQ(poly.signedDistance({0, 0}), std::numeric_limits<double>::infinity());
  EXPECT_FALSE(poly.contains({0, 0}));
  EXPECT_EQ(poly.inequalityCount(), 0);
  // one point repeated
  Eigen::Matrix2Xd one(2, 3);
  one << 0.3, 0.3, 0.3, -0.2, -0.2, -0.2;
  ASSERT_TRUE(poly.compute(one));
  ASSERT_EQ(poly.size(), 1);
  EXPECT_NEAR(poly.signedDistance({0.3, 0.8}), 1.0, 1e-15);
  EXPECT_TRUE(poly.contains({0.3, -0.2}));
  Eigen::MatrixXd A(4, 2);
  Eigen::VectorXd b(4);
  ASSERT_EQ(poly.inequalities(A, b), 4);
  EXPECT_LE((A * Eigen::Vector2d(0.3, -0.2) - b).maxCoeff(), 1e-15);
  EXPECT_GT((A * Eigen::Vector2d(0.3, -0.1) - b).maxCoeff(), 0.05);
  // collinear points: the segment between the extremes
  Eigen::Matrix2Xd line(2, 4);
  line << 0, 2, 1, 3, 0, 2, 1, 3;
  ASSERT_TRUE(poly.compute(line));
  ASSERT_EQ(poly.size(), 2);
  EXPECT_NEAR(poly.signedDistance({1.5, 1.5}), 0.0, 1e-15);
  EXPECT_NEAR(poly.signedDistance({0, 2}), std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(poly.signedDistance({4, 3}), 1.0, 1e-15);
  ASSERT_EQ(poly.inequalities(A, b), 4);
  EXPECT_LE((A * Eigen::Vector2d(2.5, 2.5) - b).maxCoeff(), 1e-15);
  EXPECT_GT((A * Eigen::Vector2d(3.5, 3.5) - b).maxCoeff(), 0.1);
  EXPECT_GT((A * Eigen::Vector2d(1.0, 1.5) - b).maxCoeff(), 0.1);
}

TEST(SupportPolygon, RoundedCollinearPointsGiveTheSegment) {
  // points on the line y = 0.3 x + 0.1, rounded to double: a segment, not a sliver polygon
  std::mt19937 rng(63);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::Matrix2Xd pts(2, 20);
  for (int i = 0; i < 20; ++i) {
    const double x = u(rng);
    pts.col(i) = Eigen::Vector2d(x, 0.3 * x + 0.1);
  }
  walk::SupportPolygon poly;
  ASSERT_TRUE(poly.compute(pts));
  ASSERT_EQ(poly.size(), 2);
  const double xmin = pts.row(0).minCoeff(), xmax = pts.row(0).maxCoeff();
  EXPECT_NEAR(std::min(poly.vertex(0).x(), poly.vertex(1).x()), xmin, 1e-15);
  EXPECT_NEAR(std::max(poly.vertex(0).x(), poly.vertex(1).x()), xmax, 1e-15);
  EXPECT_EQ(poly.area(), 0.0);
}

TEST(SupportPolygon, RejectsNonFiniteAndOverCapacity) {
  walk::SupportPolygon poly(4);
  Eigen::Matrix2Xd pts = Eigen::Matrix2Xd::Zero(2, 3);
  pts(0, 1) = std::nan("");
  EXPECT_FALSE(poly.compute(pts));
  EXPECT_TRUE(poly.empty());
  EXPECT_FALSE(poly.compute(Eigen::Matrix2Xd::Random(2, 5)));
}

TEST(SupportPolygon, TwoFeetDoubleSupport) {
  // two 0.19 x 0.095 soles at y = +-0.1: hull is the 0.19 x 0.295 rectangle
  walk::SurfaceContact right, left;
  right.vertices = left.vertices = walk::SurfaceContact::rectangle(0.19, 0.095);
  right.position = Eigen::Vector3d(0.0, -0.1, 0.0);
  left.position = Eigen::Vector3d(0.0, 0.1, 0.0);
  std::vector<walk::SurfaceContact> feet{right, left};
  walk::SupportPolygon poly;
  ASSERT_TRUE(poly.compute(std::span<const walk::SurfaceContact>(feet)));
  EXPECT_EQ(poly.size(), 4);
  EXPECT_NEAR(poly.area(), 0.19 * 0.295, 1e-15);
  EXPECT_NEAR(poly.signedDistance({0.0, 0.0}), -0.095, 1e-15);
  // single support on the left foot only
  const bool active[] = {false, true};
  ASSERT_TRUE(poly.compute(std::span<const walk::SurfaceContact>(feet), active));
  EXPECT_NEAR(poly.area(), 0.19 * 0.095, 1e-15);
  EXPECT_NEAR(poly.signedDistance({0.0, 0.0}), 0.1 - 0.0475, 1e-15);
  EXPECT_TRUE(poly.contains({0.09, 0.14}));
  // a yawed foot: the hull corners are the rotated sole corners
  walk::SurfaceContact yawed = left;
  yawed.orientation = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  std::vector<walk::SurfaceContact> one{yawed};
  ASSERT_TRUE(poly.compute(std::span<const walk::SurfaceContact>(one)));
  EXPECT_NEAR(poly.area(), 0.19 * 0.095, 1e-15);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(poly.signedDistance(yawed.vertexWorld(i).head<2>()), 0.0, 1e-15);
  // point contacts (quadruped feet)
  std::vector<walk::ContactPoint> quad(4);
  quad[0].position = {0.2, -0.1, 0};
  quad[1].position = {0.2, 0.1, 0};
  quad[2].position = {-0.2, -0.1, 0};
  quad[3].position = {-0.2, 0.1, 0};
  const bool trot[] = {true, false, false, true};
  ASSERT_TRUE(poly.compute(std::span<const walk::ContactPoint>(quad), trot));
  EXPECT_EQ(poly.size(), 2);
  EXPECT_NEAR(poly.signedDistance({0.0, 0.0}), 0.0, 1e-15);
  const bool wrong_size[] = {true};
  EXPECT_FALSE(poly.compute(std::span<const walk::ContactPoint>(quad), wrong_size));
}

}  // namespace
