#pragma once
/// \file
/// A capture region: a convex polygon in the ground plane (x-y, m), with the set operations the
/// capturability analysis of the LIPM needs (Koolen et al. 2012): Minkowski sum, scaling about
/// the origin (a negative factor is the point reflection), rigid motion, intersection.
///
/// Vertices are stored counter-clockwise without repetition in fixed-size storage of at most
/// kMaxVertices points, so no operation allocates. A region can be empty (0 vertices) or
/// degenerate (1 vertex: a point, 2: a segment). An operation whose result would need more
/// than kMaxVertices vertices returns an empty region with overflow() set.

#include <Eigen/Core>

namespace walk {

class CaptureRegion {
 public:
  static constexpr int kMaxVertices = 160;
  /// (2 x k) vertex storage, k <= kMaxVertices, never on the heap.
  using Vertices = Eigen::Matrix<double, 2, Eigen::Dynamic, Eigen::ColMajor, 2, kMaxVertices>;

  /// The empty region.
  CaptureRegion() = default;

  /// Axis-aligned rectangle [lower.x, upper.x] x [lower.y, upper.y] (lower <= upper).
  static CaptureRegion rectangle(const Eigen::Vector2d& lower, const Eigen::Vector2d& upper);
  /// Regular polygon inscribed in the circle of `radius` about `centre`, with `vertices`
  /// (3..kMaxVertices) corners, the first on the +x axis; an inner approximation of the disk.
  static CaptureRegion regularPolygon(const Eigen::Vector2d& centre, double radius, int vertices);
  /// Convex polygon from counter-clockwise vertices (2 x k); duplicates and collinear vertices
  /// are dropped. The caller guarantees convexity and order.
  static CaptureRegion fromCounterClockwise(const Eigen::Ref<const Eigen::Matrix2Xd>& vertices);

  /// Minkowski sum a + b = {u + v : u in a, v in b} (empty if either is empty).
  static CaptureRegion minkowskiSum(const CaptureRegion& a, const CaptureRegion& b);
  /// Intersection of two convex regions (empty if they do not meet).
  static CaptureRegion intersection(const CaptureRegion& a, const CaptureRegion& b);

  /// {k u : u in this} for any real k (k < 0 reflects through the origin; k = 0 gives a point).
  CaptureRegion scaled(double k) const;
  /// {u + offset : u in this}.
  CaptureRegion translated(const Eigen::Vector2d& offset) const;
  /// {R(angle) u + offset : u in this}.
  CaptureRegion transformed(double angle, const Eigen::Vector2d& offset) const;

  int size() const { return static_cast<int>(vertices_.cols()); }
  bool empty() const { return vertices_.cols() == 0; }
  bool overflow() const { return overflow_; }
  Eigen::Vector2d vertex(int i) const { return vertices_.col(i); }
  const Vertices& vertices() const { return vertices_; }

  /// True if p is inside or within tol [m] of the region.
  bool contains(const Eigen::Vector2d& p, double tol = 1e-12) const;
  /// Signed distance from p to the boundary [m]: negative inside, positive outside; +infinity
  /// for the empty region (degenerate regions: distance to the point or segment).
  double signedDistance(const Eigen::Vector2d& p) const;
  /// Support function h(u) = max over the region of u . v (u need not be unit).
  double support(const Eigen::Vector2d& direction) const;
  /// Area [m^2] (0 if degenerate).
  double area() const;
  /// Area centroid (vertex mean for a degenerate region; zero if empty).
  Eigen::Vector2d centroid() const;
  /// Closest point of the region to p (p itself if inside; p if empty).
  Eigen::Vector2d closestPoint(const Eigen::Vector2d& p) const;

 private:
  void clean(double tol);
  Vertices vertices_;
  bool overflow_ = false;
};

}  // namespace walk
