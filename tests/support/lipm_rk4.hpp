#pragma once
// Test support: the LIPM xdd = w^2 (x - p) with a constant ZMP p integrated by RK4
// (support/rk4.hpp), independent of the closed forms under test.
#include <Eigen/Core>

#include "support/rk4.hpp"
#include "walk/models/lipm.hpp"

namespace walk::test {

/// The LIPM state after `duration` [s] from `s` with the ZMP at p, in `steps` RK4 steps.
inline LipmState integrateLipm(const Lipm& lipm, LipmState s, const Eigen::Vector2d& p,
                               double duration, int steps) {
  auto f = [&](const Eigen::Vector4d& y, double) {
    Eigen::Vector4d d;
    d << y.tail<2>(), lipm.acceleration(y.head<2>(), p);
    return d;
  };
  Eigen::Vector4d y;  // (position, velocity)
  y << s.position, s.velocity;
  y = rk4(f, y, 0.0, duration, steps);
  s.position = y.head<2>();
  s.velocity = y.tail<2>();
  return s;
}

}  // namespace walk::test
