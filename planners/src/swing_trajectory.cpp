#include "walk/planners/swing_trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "walk/core/error.hpp"

namespace walk {

namespace {

/// Quintic blend q(s) = 10 s^3 - 15 s^4 + 6 s^5 and its first two derivatives in s.
struct Blend {
  double q, dq, ddq;
};

Blend quinticBlend(double s) {
  const double s2 = s * s;
  const double s3 = s2 * s;
  return {s3 * (10.0 - 15.0 * s + 6.0 * s2), 30.0 * s2 * (1.0 - 2.0 * s + s2),
          60.0 * s * (1.0 - 3.0 * s + 2.0 * s2)};
}

}  // namespace

SwingTrajectory::SwingTrajectory(const Eigen::Vector3d& start, const Eigen::Vector3d& end,
                                 double apex_height, double duration)
    : start_(start), end_(end), apex_height_(apex_height), duration_(duration) {
  if (!(duration > 0.0) || !std::isfinite(duration)) {
    std::ostringstream msg;
    msg << "SwingTrajectory: duration must be finite and > 0 s, got " << duration;
    throw Error(msg.str());
  }
  if (!std::isfinite(apex_height) || !start.allFinite() || !end.allFinite()) {
    throw Error("SwingTrajectory: start, end and apex_height must be finite");
  }
  apex_z_ = std::max(start.z(), end.z()) + apex_height;
}

SwingTrajectory::Sample SwingTrajectory::evaluate(double t) const {
  Sample out;
  const double T = duration_;
  const double tc = std::clamp(t, 0.0, T);
  const double s = tc / T;

  // Horizontal: one quintic over the whole swing; d/dt = (1/T) d/ds.
  const Blend h = quinticBlend(s);
  const Eigen::Vector2d dxy = end_.head<2>() - start_.head<2>();
  out.position.head<2>() = start_.head<2>() + dxy * h.q;
  out.velocity.head<2>() = dxy * (h.dq / T);
  out.acceleration.head<2>() = dxy * (h.ddq / (T * T));

  // Vertical: two quintics of half the duration each, meeting at the apex; d/dt = (2/T) d/ds'.
  const double half = 0.5 * T;
  double z0, dz, sh;
  if (s <= 0.5) {
    z0 = start_.z();
    dz = apex_z_ - start_.z();
    sh = 2.0 * s;
  } else {
    z0 = apex_z_;
    dz = end_.z() - apex_z_;
    sh = 2.0 * s - 1.0;
  }
  const Blend v = quinticBlend(sh);
  out.position.z() = z0 + dz * v.q;
  out.velocity.z() = dz * v.dq / half;
  out.acceleration.z() = dz * v.ddq / (half * half);
  return out;
}

}  // namespace walk
