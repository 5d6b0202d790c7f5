#pragma once
/// \file
/// Support polygon: the 2-D convex hull, in world x-y, of the vertices of the active contacts.
///
/// The hull is computed by Andrew's monotone chain; duplicate and collinear points are dropped,
/// so the vertices are the strict corners, counter-clockwise, without repetition. Degenerate
/// hulls are kept as such: 0 vertices (no points), 1 (all points coincide, to tolerance) or
/// 2 (all points collinear: the segment's end points).
///
/// Signed distance of a point p (world x-y) [m]: the Euclidean distance from p to the polygon's
/// boundary, NEGATIVE if p is strictly inside, positive outside, zero on the boundary. For a
/// degenerate hull (point, segment) it is the distance to that point or segment (never negative).
/// For an empty polygon it is +infinity.
///
/// Inequality form: the polygon is { p : A p <= b } with unit outward normals as rows of A
/// (one row per edge, counter-clockwise); b_i = a_i . v_i is then the distance of the edge's
/// line from the origin along a_i. A point is pinned by 4 rows (+-x, +-y), a segment by 4 rows
/// (both sides of its line and both end caps).
///
/// compute() allocates nothing once the polygon was constructed with enough capacity.

#include <span>
#include <vector>

#include <Eigen/Core>

#include "walk/core/contact/contact_point.hpp"
#include "walk/core/contact/surface_contact.hpp"

namespace walk {

class SupportPolygon {
 public:
  /// capacity: maximum number of input points compute() accepts without allocating.
  explicit SupportPolygon(int capacity = 64);

  /// Hull of the columns of points (2 x k, world x-y [m]). Returns false, leaving the polygon
  /// empty, if a point is not finite or k exceeds the capacity. Points closer than tol [m] count
  /// as duplicates; a point within tol of the line through its neighbours counts as collinear.
  bool compute(const Eigen::Ref<const Eigen::Matrix2Xd>& points, double tol = 1e-12);

  /// Hull of the world x-y projections of the vertices of the active surface contacts
  /// (active empty = all active; otherwise active.size() must equal contacts.size()). A surface
  /// contact without vertices contributes its origin.
  bool compute(std::span<const SurfaceContact> contacts, std::span<const bool> active = {},
               double tol = 1e-12);

  /// Hull of the world x-y positions of the active point contacts (same rules for active).
  bool compute(std::span<const ContactPoint> contacts, std::span<const bool> active = {},
               double tol = 1e-12);

  /// Number of hull vertices.
  int size() const { return size_; }
  bool empty() const { return size_ == 0; }
  /// Hull vertex i (0 <= i < size()), counter-clockwise.
  Eigen::Vector2d vertex(int i) const { return hull_.col(i); }
  /// The hull vertices (2 x size()), counter-clockwise.
  auto vertices() const { return hull_.leftCols(size_); }

  /// True if p is inside or on the boundary, to tolerance tol [m] (signedDistance(p) <= tol).
  bool contains(const Eigen::Vector2d& p, double tol = 1e-12) const;

  /// Signed distance [m], negative inside (see the file comment).
  double signedDistance(const Eigen::Vector2d& p) const;

  /// Closest point of the polygon (the region, not only the boundary) to p; p itself if inside.
  /// Returns p for an empty polygon.
  Eigen::Vector2d closestPoint(const Eigen::Vector2d& p) const;

  /// Number of inequality rows: size() edges for size() >= 3, 4 for a point or a segment, 0 if
  /// empty.
  int inequalityCount() const;

  /// Writes the rows A p <= b (A: inequalityCount() x 2, b: inequalityCount()); extra rows of A
  /// and b, if they are larger, are left untouched. Returns the number of rows written, or -1
  /// (nothing written) if A or b has too few rows or A does not have 2 columns.
  int inequalities(Eigen::Ref<Eigen::MatrixXd> A, Eigen::Ref<Eigen::VectorXd> b) const;

  /// Area [m^2] (0 for degenerate hulls) and area centroid (vertex mean for degenerate hulls).
  double area() const;
  Eigen::Vector2d centroid() const;

 private:
  int capacity_;
  int size_ = 0;
  Eigen::Matrix2Xd points_;     ///< (2 x capacity) scratch copy of the input
  std::vector<int> order_;      ///< (capacity) sorted point indices
  std::vector<int> chain_;      ///< (capacity + 1) monotone chain indices
  Eigen::Matrix2Xd hull_;       ///< (2 x capacity) hull vertices, first size_ valid
  bool build(int count, double tol);
};

}  // namespace walk
