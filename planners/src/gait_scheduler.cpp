#include "walk/planners/gait_scheduler.hpp"

#include <cmath>

namespace walk {

GaitScheduler::GaitScheduler(const Gait& gait) : gait_(gait), next_(gait) { gait_.validate(); }

void GaitScheduler::advance(double dt) {
  if (!(dt > 0.0)) return;
  time_ += dt;
  const double T = gait_.period();
  if (time_ >= T - 1e-12 * T) {
    time_ -= T * std::floor((time_ + 1e-12 * T) / T);
    if (time_ < 0.0) time_ = 0.0;
    if (pending_) {
      gait_ = next_;
      pending_ = false;
      if (time_ >= gait_.period()) time_ = std::fmod(time_, gait_.period());
    }
  }
}

void GaitScheduler::requestGait(const Gait& next) {
  next.validate();
  if (time_ == 0.0) {
    gait_ = next;
    pending_ = false;
    return;
  }
  next_ = next;
  pending_ = true;
}

double GaitScheduler::stancePhase(int leg) const {
  if (!inStance(leg)) return 0.0;
  return gait_.progress(leg, time_) / gait_.durations[leg];
}

double GaitScheduler::swingPhase(int leg) const {
  if (inStance(leg)) return 0.0;
  const double p = gait_.progress(leg, time_);
  return (p - gait_.durations[leg]) / (gait_.segments - gait_.durations[leg]);
}

double GaitScheduler::remainingStance(int leg) const {
  if (!inStance(leg)) return 0.0;
  return (gait_.durations[leg] - gait_.progress(leg, time_)) * gait_.segment_duration;
}

double GaitScheduler::remainingSwing(int leg) const {
  if (inStance(leg)) return 0.0;
  return (gait_.segments - gait_.progress(leg, time_)) * gait_.segment_duration;
}

void GaitScheduler::contactTable(double dt, Eigen::Ref<ContactTable> table) const {
  const double T = gait_.period();
  for (Eigen::Index k = 0; k < table.cols(); ++k) {
    const double t = time_ + k * dt;
    const bool use_next = pending_ && t >= T - 1e-12 * T;
    const Gait& g = use_next ? next_ : gait_;
    const double tg = use_next ? t - T : t;
    for (int leg = 0; leg < 4; ++leg) table(leg, k) = g.inStance(leg, tg) ? 1 : 0;
  }
}

}  // namespace walk
