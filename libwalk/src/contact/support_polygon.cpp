#include "walk/core/contact/support_polygon.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace walk {

namespace {

// z component of (a - o) x (b - o): > 0 if o -> a -> b turns counter-clockwise
double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

// closest point of segment [a, b] to p
Eigen::Vector2d closestOnSegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                 const Eigen::Vector2d& p) {
  const Eigen::Vector2d e = b - a;
  const double len2 = e.squaredNorm();
  if (len2 <= 0.0) return a;
  const double t = std::clamp((p - a).dot(e) / len2, 0.0, 1.0);
  return a + t * e;
}

}  // namespace

SupportPolygon::SupportPolygon(int capacity)
    : capacity_(std::max(capacity, 0)),
      points_(2, capacity_),
      order_(static_cast<std::size_t>(capacity_)),
      chain_(static_cast<std::size_t>(2 * capacity_ + 1)),
      hull_(2, capacity_) {}

bool SupportPolygon::compute(const Eigen::Ref<const Eigen::Matrix2Xd>& points, double tol) {
  size_ = 0;
  const Eigen::Index count = points.cols();
  if (count > capacity_ || !points.allFinite()) return false;
  points_.leftCols(count) = points;
  return build(static_cast<int>(count), tol);
}

bool SupportPolygon::compute(std::span<const SurfaceContact> contacts,
                             std::span<const bool> active, double tol) {
  size_ = 0;
  if (!active.empty() && active.size() != contacts.size()) return false;
  int count = 0;
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    if (!active.empty() && !active[c]) continue;
    const SurfaceContact& sc = contacts[c];
    const int nv = sc.vertexCount();
    if (count + std::max(nv, 1) > capacity_) return false;
    if (nv == 0) {
      points_.col(count++) = sc.position.head<2>();
    } else {
      for (int i = 0; i < nv; ++i) points_.col(count++) = sc.vertexWorld(i).head<2>();
    }
  }
  if (!points_.leftCols(count).allFinite()) return false;
  return build(count, tol);
}

bool SupportPolygon::compute(std::span<const ContactPoint> contacts, std::span<const bool> active,
                             double tol) {
  size_ = 0;
  if (!active.empty() && active.size() != contacts.size()) return false;
  int count = 0;
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    if (!active.empty() && !active[c]) continue;
    if (count + 1 > capacity_) return false;
    points_.col(count++) = contacts[c].position.head<2>();
  }
  if (!points_.leftCols(count).allFinite()) return false;
  return build(count, tol);
}

bool SupportPolygon::build(int count, double tol) {
  size_ = 0;
  if (count == 0) return true;
  // sort indices lexicographically by (x, y)
  for (int i = 0; i < count; ++i) order_[static_cast<std::size_t>(i)] = i;
  std::sort(order_.begin(), order_.begin() + count, [this](int a, int b) {
    const double ax = points_(0, a), bx = points_(0, b);
    return ax < bx || (ax == bx && points_(1, a) < points_(1, b));
  });
  // drop duplicates (adjacent after sorting, to tol)
  int unique = 1;
  for (int i = 1; i < count; ++i) {
    const int idx = order_[static_cast<std::size_t>(i)];
    const int last = order_[static_cast<std::size_t>(unique - 1)];
    if ((points_.col(idx) - points_.col(last)).norm() > tol) {
      order_[static_cast<std::size_t>(unique++)] = idx;
    }
  }
  if (unique == 1) {
    hull_.col(0) = points_.col(order_[0]);
    size_ = 1;
    return true;
  }
  // Andrew's monotone chain: pop the last chain point while it is not a strict left turn
  // (cross <= tol |b - o|: within tol of the line o-b, or to its right)
  auto keepsLeftTurn = [&](int o, int a, int b) {
    const Eigen::Vector2d po = points_.col(o), pa = points_.col(a), pb = points_.col(b);
    return cross(po, pa, pb) > tol * (pb - po).norm();
  };
  int k = 0;
  // lower hull, left to right
  for (int i = 0; i < unique; ++i) {
    const int idx = order_[static_cast<std::size_t>(i)];
    while (k >= 2 && !keepsLeftTurn(chain_[static_cast<std::size_t>(k - 2)],
                                    chain_[static_cast<std::size_t>(k - 1)], idx)) {
      --k;
    }
    chain_[static_cast<std::size_t>(k++)] = idx;
  }
  // upper hull, right to left
  const int lower_size = k + 1;
  for (int i = unique - 2; i >= 0; --i) {
    const int idx = order_[static_cast<std::size_t>(i)];
    while (k >= lower_size && !keepsLeftTurn(chain_[static_cast<std::size_t>(k - 2)],
                                             chain_[static_cast<std::size_t>(k - 1)], idx)) {
      --k;
    }
    chain_[static_cast<std::size_t>(k++)] = idx;
  }
  // the last chain point repeats the first
  const int n = k - 1;
  for (int i = 0; i < n; ++i) hull_.col(i) = points_.col(chain_[static_cast<std::size_t>(i)]);
  size_ = n;
  return true;
}

double SupportPolygon::signedDistance(const Eigen::Vector2d& p) const {
  if (size_ == 0) return std::numeric_limits<double>::infinity();
  if (size_ == 1) return (p - hull_.col(0)).norm();
  if (size_ == 2) return (p - closestOnSegment(hull_.col(0), hull_.col(1), p)).norm();
  double d2 = std::numeric_limits<double>::infinity();
  bool inside = true;
  for (int i = 0; i < size_; ++i) {
    const Eigen::Vector2d a = hull_.col(i);
    const Eigen::Vector2d b = hull_.col((i + 1) % size_);
    d2 = std::min(d2, (p - closestOnSegment(a, b, p)).squaredNorm());
    if (cross(a, b, p) < 0.0) inside = false;
  }
  const double d = std::sqrt(d2);
  return inside ? -d : d;
}

bool SupportPolygon::contains(const Eigen::Vector2d& p, double tol) const {
  return p.allFinite() && signedDistance(p) <= tol;
}

Eigen::Vector2d SupportPolygon::closestPoint(const Eigen::Vector2d& p) const {
  if (size_ == 0) return p;
  if (size_ == 1) return hull_.col(0);
  if (size_ == 2) return closestOnSegment(hull_.col(0), hull_.col(1), p);
  if (signedDistance(p) <= 0.0) return p;
  Eigen::Vector2d best = hull_.col(0);
  double d2 = std::numeric_limits<double>::infinity();
  for (int i = 0; i < size_; ++i) {
    const Eigen::Vector2d q = closestOnSegment(hull_.col(i), hull_.col((i + 1) % size_), p);
    const double qd2 = (p - q).squaredNorm();
    if (qd2 < d2) {
      d2 = qd2;
      best = q;
    }
  }
  return best;
}

int SupportPolygon::inequalityCount() const {
  if (size_ == 0) return 0;
  if (size_ <= 2) return 4;
  return size_;
}

int SupportPolygon::inequalities(Eigen::Ref<Eigen::MatrixXd> A,
                                 Eigen::Ref<Eigen::VectorXd> b) const {
  const int rows = inequalityCount();
  if (A.cols() != 2 || A.rows() < rows || b.size() < rows) return -1;
  if (size_ == 1) {
    const Eigen::Vector2d v = hull_.col(0);
    A.topRows(4) << 1.0, 0.0, -1.0, 0.0, 0.0, 1.0, 0.0, -1.0;
    b.head(4) << v.x(), -v.x(), v.y(), -v.y();
  } else if (size_ == 2) {
    const Eigen::Vector2d a = hull_.col(0), c = hull_.col(1);
    const Eigen::Vector2d u = (c - a).normalized();
    const Eigen::Vector2d n(u.y(), -u.x());
    A.row(0) = n.transpose();
    b(0) = n.dot(a);
    A.row(1) = -n.transpose();
    b(1) = -n.dot(a);
    A.row(2) = u.transpose();
    b(2) = u.dot(c);
    A.row(3) = -u.transpose();
    b(3) = -u.dot(a);
  } else {
    for (int i = 0; i < size_; ++i) {
      const Eigen::Vector2d a = hull_.col(i);
      const Eigen::Vector2d e = (hull_.col((i + 1) % size_) - a).normalized();
      const Eigen::Vector2d n(e.y(), -e.x());  // outward for a counter-clockwise polygon
      A.row(i) = n.transpose();
      b(i) = n.dot(a);
    }
  }
  return rows;
}

double SupportPolygon::area() const {
  if (size_ < 3) return 0.0;
  double twice = 0.0;
  for (int i = 0; i < size_; ++i) {
    twice += cross(Eigen::Vector2d::Zero(), hull_.col(i), hull_.col((i + 1) % size_));
  }
  return 0.5 * twice;
}

Eigen::Vector2d SupportPolygon::centroid() const {
  if (size_ == 0) return Eigen::Vector2d::Zero();
  if (size_ < 3) return hull_.leftCols(size_).rowwise().mean();
  // area-weighted centroid of the fan of triangles from vertex 0
  const Eigen::Vector2d o = hull_.col(0);
  double twice_area = 0.0;
  Eigen::Vector2d weighted = Eigen::Vector2d::Zero();
  for (int i = 1; i + 1 < size_; ++i) {
    const double w = cross(o, hull_.col(i), hull_.col(i + 1));
    twice_area += w;
    weighted += w * (o + hull_.col(i) + hull_.col(i + 1)) / 3.0;
  }
  return weighted / twice_area;
}

}  // namespace walk
