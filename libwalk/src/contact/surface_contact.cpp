#include "walk/core/contact/surface_contact.hpp"

namespace walk {

ContactPoint SurfaceContact::vertexContact(int i) const {
  ContactPoint c;
  c.position = vertexWorld(i);
  c.orientation = orientation;
  c.mu = mu;
  c.f_min = 0.0;
  c.f_max = f_max;
  return c;
}

Eigen::Matrix2Xd SurfaceContact::rectangle(double length, double width,
                                           const Eigen::Vector2d& centre) {
  const double hx = 0.5 * length, hy = 0.5 * width;
  Eigen::Matrix2Xd v(2, 4);
  v << hx, -hx, -hx, hx,
       hy, hy, -hy, -hy;
  v.colwise() += centre;
  return v;
}

}  // namespace walk
