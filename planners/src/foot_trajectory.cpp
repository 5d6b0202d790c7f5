#include "walk/planners/foot_trajectory.hpp"

#include <algorithm>
#include <cmath>

namespace walk {

namespace {

Eigen::Vector3d onGround(const FootPose& p) { return Eigen::Vector3d(p.position.x(), p.position.y(), p.z); }

/// Angle wrapped to (-pi, pi].
double wrapAngle(double a) { return std::remainder(a, 2.0 * M_PI); }

}  // namespace

FootTrajectories::FootTrajectories(const StepSchedule& schedule, double swing_height)
    : schedule_(&schedule) {
  swings_.resize(schedule.phases().size());
  for (std::size_t i = 0; i < swings_.size(); ++i) {
    const SchedulePhase& p = schedule.phases()[i];
    if (p.swing < 0) continue;
    swings_[i] = SwingTrajectory(onGround(p.feet[p.swing]), onGround(p.landing),
                                 swing_height, p.duration);
  }
}

FootState FootTrajectories::evaluate(int foot, int phase_index, double t) const {
  const SchedulePhase& p = schedule_->phases()[static_cast<std::size_t>(phase_index)];
  FootState state;
  if (p.swing != foot) {
    state.position = onGround(p.feet[foot]);
    state.yaw = p.feet[foot].yaw;
    return state;
  }
  const double tau = std::clamp(t - p.start, 0.0, p.duration);
  const SwingTrajectory::Sample sample =
      swings_[static_cast<std::size_t>(phase_index)].evaluate(tau);
  state.position = sample.position;
  state.velocity = sample.velocity;
  state.acceleration = sample.acceleration;
  // Quintic blend of the yaw over the shortest angle.
  const double s = tau / p.duration;
  const double q = s * s * s * (10.0 + s * (-15.0 + 6.0 * s));
  const double dq = 30.0 * s * s * (1.0 - s) * (1.0 - s) / p.duration;
  const double ddq = 60.0 * s * (1.0 - s) * (1.0 - 2.0 * s) / (p.duration * p.duration);
  const double delta = wrapAngle(p.landing.yaw - p.feet[foot].yaw);
  state.yaw = p.feet[foot].yaw + q * delta;
  state.yaw_rate = dq * delta;
  state.yaw_acceleration = ddq * delta;
  return state;
}

SupportHeight FootTrajectories::supportHeight(int phase_index, double t) const {
  const SchedulePhase& p = schedule_->phases()[static_cast<std::size_t>(phase_index)];
  SupportHeight h;
  h.z = 0.5 * (p.feet[0].z + p.feet[1].z);
  if (p.swing < 0) return h;
  const double tau = std::clamp(t - p.start, 0.0, p.duration);
  const double s = tau / p.duration;
  const double q = s * s * s * (10.0 + s * (-15.0 + 6.0 * s));
  const double dq = 30.0 * s * s * (1.0 - s) * (1.0 - s) / p.duration;
  const double ddq = 60.0 * s * (1.0 - s) * (1.0 - 2.0 * s) / (p.duration * p.duration);
  const double rise = 0.5 * (p.landing.z - p.feet[p.swing].z);
  h.z += q * rise;
  h.rate = dq * rise;
  h.acceleration = ddq * rise;
  return h;
}

}  // namespace walk
