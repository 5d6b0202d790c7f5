#include "walk/planners/capture_region.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

namespace walk {

namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

// Distance from p to the segment [a, b] and the closest point on it.
Eigen::Vector2d closestOnSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                                 const Eigen::Vector2d& b) {
  const Eigen::Vector2d d = b - a;
  const double len2 = d.squaredNorm();
  if (len2 <= 0.0) return a;
  const double s = std::clamp((p - a).dot(d) / len2, 0.0, 1.0);
  return a + s * d;
}

// Index of the lowest vertex (min y, then min x): the start of the Minkowski edge merge.
int lowest(const CaptureRegion::Vertices& v) {
  int best = 0;
  for (int i = 1; i < v.cols(); ++i) {
    if (v(1, i) < v(1, best) || (v(1, i) == v(1, best) && v(0, i) < v(0, best))) best = i;
  }
  return best;
}

}  // namespace

CaptureRegion CaptureRegion::rectangle(const Eigen::Vector2d& lower, const Eigen::Vector2d& upper) {
  CaptureRegion r;
  r.vertices_.resize(2, 4);
  r.vertices_.col(0) = lower;
  r.vertices_.col(1) << upper.x(), lower.y();
  r.vertices_.col(2) = upper;
  r.vertices_.col(3) << lower.x(), upper.y();
  r.clean(1e-15);
  return r;
}

CaptureRegion CaptureRegion::regularPolygon(const Eigen::Vector2d& centre, double radius,
                                            int vertices) {
  CaptureRegion r;
  vertices = std::clamp(vertices, 3, kMaxVertices);
  r.vertices_.resize(2, vertices);
  for (int i = 0; i < vertices; ++i) {
    const double a = 2.0 * M_PI * i / vertices;
    r.vertices_.col(i) = centre + radius * Eigen::Vector2d(std::cos(a), std::sin(a));
  }
  r.clean(1e-15);
  return r;
}

CaptureRegion CaptureRegion::fromCounterClockwise(
    const Eigen::Ref<const Eigen::Matrix2Xd>& vertices) {
  CaptureRegion r;
  if (vertices.cols() > kMaxVertices) {
    r.overflow_ = true;
    return r;
  }
  r.vertices_ = vertices;
  r.clean(1e-12);
  return r;
}

void CaptureRegion::clean(double tol) {
  // Drop repeated and collinear vertices in place (a convex, counter-clockwise input).
  int n = static_cast<int>(vertices_.cols());
  bool changed = true;
  while (changed && n > 1) {
    changed = false;
    for (int i = 0; i < n && n > 1; ++i) {
      const Eigen::Vector2d prev = vertices_.col((i + n - 1) % n);
      const Eigen::Vector2d cur = vertices_.col(i);
      const Eigen::Vector2d next = vertices_.col((i + 1) % n);
      const bool duplicate = (cur - prev).norm() <= tol;
      const double scale = std::max((next - prev).norm(), tol);
      const bool collinear = n > 2 && std::abs(cross(cur - prev, next - prev)) <= tol * scale &&
                             (cur - prev).dot(next - cur) >= 0.0;
      if (duplicate || collinear) {
        for (int j = i; j + 1 < n; ++j) vertices_.col(j) = vertices_.col(j + 1);
        --n;
        vertices_.conservativeResize(2, n);
        changed = true;
        --i;
      }
    }
  }
}

CaptureRegion CaptureRegion::minkowskiSum(const CaptureRegion& a, const CaptureRegion& b) {
  CaptureRegion r;
  const int n = a.size();
  const int m = b.size();
  if (n == 0 || m == 0) return r;
  if (n + m > kMaxVertices) {
    r.overflow_ = true;
    return r;
  }
  // Merge the edges of both polygons by angle, starting from the sum of the lowest vertices.
  const int i0 = lowest(a.vertices_);
  const int j0 = lowest(b.vertices_);
  r.vertices_.resize(2, n + m);
  int i = 0, j = 0, k = 0;
  while ((i < n || j < m) && k < n + m) {
    const Eigen::Vector2d va = a.vertices_.col((i0 + i) % n);
    const Eigen::Vector2d vb = b.vertices_.col((j0 + j) % m);
    r.vertices_.col(k++) = va + vb;
    const Eigen::Vector2d ea = a.vertices_.col((i0 + i + 1) % n) - va;
    const Eigen::Vector2d eb = b.vertices_.col((j0 + j + 1) % m) - vb;
    const double c = cross(ea, eb);
    if (j >= m || (i < n && c > 0.0)) {
      ++i;
    } else if (i >= n || c < 0.0) {
      ++j;
    } else {
      ++i;
      ++j;
    }
  }
  r.vertices_.conservativeResize(2, k);
  r.clean(1e-12);
  return r;
}

CaptureRegion CaptureRegion::intersection(const CaptureRegion& a, const CaptureRegion& b) {
  CaptureRegion r;
  if (a.empty() || b.empty()) return r;
  if (b.size() < 3) {  // degenerate clip region: keep the points of b that a contains
    for (int i = 0; i < b.size(); ++i) {
      if (a.contains(b.vertex(i), 1e-12)) {
        r.vertices_.conservativeResize(2, r.size() + 1);
        r.vertices_.col(r.size() - 1) = b.vertex(i);
      }
    }
    if (r.size() == 2 && b.size() == 2) return r;
    if (r.size() > 1) r.vertices_.conservativeResize(2, 1);
    return r;
  }
  // Sutherland-Hodgman: clip a by each edge (half-plane) of the convex, counter-clockwise b.
  Vertices in = a.vertices_;
  Vertices out;
  const int m = b.size();
  for (int e = 0; e < m && in.cols() > 0; ++e) {
    const Eigen::Vector2d p0 = b.vertices_.col(e);
    const Eigen::Vector2d d = b.vertices_.col((e + 1) % m) - p0;
    auto side = [&](const Eigen::Vector2d& q) { return cross(d, q - p0); };  // >= 0 inside
    const int n = static_cast<int>(in.cols());
    out.resize(2, 0);
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector2d cur = in.col(i);
      const Eigen::Vector2d next = in.col((i + 1) % n);
      const double sc = side(cur);
      const double sn = side(next);
      if (out.cols() + 2 > kMaxVertices) {
        r.overflow_ = true;
        return r;
      }
      if (sc >= 0.0) {
        out.conservativeResize(2, out.cols() + 1);
        out.col(out.cols() - 1) = cur;
      }
      if ((sc >= 0.0) != (sn >= 0.0) && n > 1) {
        const double s = sc / (sc - sn);
        out.conservativeResize(2, out.cols() + 1);
        out.col(out.cols() - 1) = cur + s * (next - cur);
      }
    }
    in = out;
  }
  r.vertices_ = in;
  r.clean(1e-12);
  return r;
}

CaptureRegion CaptureRegion::scaled(double k) const {
  CaptureRegion r = *this;
  r.vertices_ *= k;
  if (k == 0.0 && !empty()) r.vertices_.conservativeResize(2, 1);
  return r;
}

CaptureRegion CaptureRegion::translated(const Eigen::Vector2d& offset) const {
  CaptureRegion r = *this;
  r.vertices_.colwise() += offset;
  return r;
}

CaptureRegion CaptureRegion::transformed(double angle, const Eigen::Vector2d& offset) const {
  CaptureRegion r = *this;
  const Eigen::Matrix2d rot = Eigen::Rotation2Dd(angle).toRotationMatrix();
  for (int i = 0; i < size(); ++i) r.vertices_.col(i) = rot * vertices_.col(i) + offset;
  return r;
}

bool CaptureRegion::contains(const Eigen::Vector2d& p, double tol) const {
  return signedDistance(p) <= tol;
}

double CaptureRegion::signedDistance(const Eigen::Vector2d& p) const {
  const int n = size();
  if (n == 0) return std::numeric_limits<double>::infinity();
  if (n == 1) return (p - vertices_.col(0)).norm();
  double best = std::numeric_limits<double>::infinity();
  bool inside = n >= 3;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d a = vertices_.col(i);
    const Eigen::Vector2d b = vertices_.col((i + 1) % n);
    best = std::min(best, (p - closestOnSegment(p, a, b)).norm());
    if (n >= 3 && cross(b - a, p - a) < 0.0) inside = false;
  }
  return inside ? -best : best;
}

double CaptureRegion::support(const Eigen::Vector2d& direction) const {
  double best = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < size(); ++i) best = std::max(best, direction.dot(vertices_.col(i)));
  return best;
}

double CaptureRegion::area() const {
  const int n = size();
  if (n < 3) return 0.0;
  double a = 0.0;
  for (int i = 0; i < n; ++i) a += cross(vertices_.col(i), vertices_.col((i + 1) % n));
  return 0.5 * a;
}

Eigen::Vector2d CaptureRegion::centroid() const {
  const int n = size();
  if (n == 0) return Eigen::Vector2d::Zero();
  const Eigen::Vector2d mean = vertices_.rowwise().mean();
  const double a = area();
  if (n < 3 || a <= 1e-18) return mean;
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (int i = 0; i < n; ++i) {
    // Relative to the mean for accuracy far from the origin.
    const Eigen::Vector2d u = vertices_.col(i) - mean;
    const Eigen::Vector2d v = vertices_.col((i + 1) % n) - mean;
    c += (u + v) * cross(u, v);
  }
  return mean + c / (6.0 * a);
}

Eigen::Vector2d CaptureRegion::closestPoint(const Eigen::Vector2d& p) const {
  const int n = size();
  if (n == 0) return p;
  if (n == 1) return vertices_.col(0);
  if (n >= 3 && signedDistance(p) <= 0.0) return p;
  Eigen::Vector2d best = vertices_.col(0);
  double dist = std::numeric_limits<double>::infinity();
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d q = closestOnSegment(p, vertices_.col(i), vertices_.col((i + 1) % n));
    if ((q - p).norm() < dist) {
      dist = (q - p).norm();
      best = q;
    }
  }
  return best;
}

}  // namespace walk
