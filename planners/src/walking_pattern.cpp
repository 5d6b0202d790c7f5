#include "walk/planners/walking_pattern.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "walk/core/error.hpp"

#include "walk/planners/zmp_reference.hpp"

namespace walk {

namespace {

CartTableModel cartTable(const FootstepPlan& plan) {
  CartTableConfig config;
  config.com_height = plan.com_height;
  config.sample_period = plan.sample_period;
  config.gravity = plan.gravity;
  return CartTableModel(config);
}

PreviewControlConfig previewConfig(const FootstepPlan& plan) {
  PreviewControlConfig config;
  config.qe = plan.weights.qe;
  config.qx = plan.weights.qx;
  config.r = plan.weights.r;
  config.preview_samples = plan.previewSamples();
  return config;
}

const FootstepPlan& validated(const FootstepPlan& plan) {
  validate(plan);
  return plan;
}

}  // namespace

void WalkingPattern::resize(Eigen::Index n) {
  time.resize(n);
  com_position.resize(3, n);
  com_velocity.resize(3, n);
  com_acceleration.resize(3, n);
  zmp_reference.resize(2, n);
  zmp.resize(2, n);
  jerk_x.resize(n);
  jerk_y.resize(n);
  foot_pose[0].resize(4, n);
  foot_pose[1].resize(4, n);
  support.resize(static_cast<std::size_t>(n));
}

ZmpErrorStats zmpErrorStats(const WalkingPattern& pattern) {
  ZmpErrorStats stats;
  const Eigen::Index n = pattern.size();
  if (n == 0) return stats;
  double sum = 0.0;
  for (Eigen::Index k = 0; k < n; ++k) {
    const Eigen::Vector2d e = pattern.zmp.col(k) - pattern.zmp_reference.col(k);
    stats.max = std::max(stats.max, e.norm());
    stats.max_x = std::max(stats.max_x, std::abs(e.x()));
    stats.max_y = std::max(stats.max_y, std::abs(e.y()));
    sum += e.squaredNorm();
  }
  stats.rms = std::sqrt(sum / static_cast<double>(n));
  return stats;
}

WalkingPatternGenerator::WalkingPatternGenerator(const FootstepPlan& plan)
    : plan_(validated(plan)),
      schedule_(plan_),
      feet_(schedule_, plan_.swing_height),
      controller_(cartTable(plan_), previewConfig(plan_)) {
  const Eigen::Index n = schedule_.sampleCount(plan_.sample_period);
  pattern_.resize(n);
  reference_.resize(2, n);
  sums_.resize(2, n);
  states_[0].resize(3, n);
  states_[1].resize(3, n);
  zmp_.resize(2, n);
  jerk_.resize(2, n);
  // The pattern is a function of the plan alone: one run here tells whether it is finite.
  generate();
  requireFinite(pattern_, "preview");
}

void requireFinite(const WalkingPattern& p, const std::string& generator) {
  const char* axis[] = {"x", "y", "z", "yaw"};
  const Eigen::Index n = p.size();
  for (Eigen::Index k = 0; k < n; ++k) {
    std::string quantity;
    auto check = [&](const auto& column, const char* name) {
      for (Eigen::Index i = 0; i < column.size() && quantity.empty(); ++i) {
        if (!std::isfinite(column[i])) quantity = std::string(name) + " " + axis[i];
      }
    };
    if (!std::isfinite(p.time(k))) quantity = "time";
    check(p.com_position.col(k), "CoM position");
    check(p.com_velocity.col(k), "CoM velocity");
    check(p.com_acceleration.col(k), "CoM acceleration");
    check(p.zmp_reference.col(k), "ZMP reference");
    check(p.zmp.col(k), "ZMP");
    if (quantity.empty() && !std::isfinite(p.jerk_x(k))) quantity = "jerk x";
    if (quantity.empty() && !std::isfinite(p.jerk_y(k))) quantity = "jerk y";
    check(p.foot_pose[0].col(k), "right foot");
    check(p.foot_pose[1].col(k), "left foot");
    if (quantity.empty()) continue;
    std::ostringstream s;
    s << "footstep plan: the " << generator << " pattern generator gives a non-finite "
      << quantity << " at t = " << p.time(k)
      << " s (the plan's numbers overflow: check com_height against the phase durations, the "
         "weights and the step positions)";
    throw Error(s.str());
  }
}

void WalkingPatternGenerator::trackAxes() {
  const Eigen::Index n = pattern_.size();
  const double t = plan_.sample_period;
  for (Eigen::Index k = 0; k < n; ++k) pattern_.time(k) = static_cast<double>(k) * t;
  sampleZmpReference(schedule_, t, pattern_.zmp_reference, pattern_.support.data());
  // Relative to the initial reference (see the file comment).
  const Eigen::Vector2d origin = pattern_.zmp_reference.col(0);
  reference_ = pattern_.zmp_reference.colwise() - origin;
  controller_.previewSumsXY(reference_, sums_);
  controller_.trackXY(reference_, sums_, Eigen::Matrix<double, 3, 2>::Zero(), states_[0],
                      states_[1], zmp_, jerk_);
  for (int axis = 0; axis < 2; ++axis) {
    pattern_.com_position.row(axis) = states_[axis].row(0).array() + origin(axis);
    pattern_.com_velocity.row(axis) = states_[axis].row(1);
    pattern_.com_acceleration.row(axis) = states_[axis].row(2);
  }
  pattern_.zmp = zmp_.colwise() + origin;
  pattern_.jerk_x = jerk_.row(0).transpose();
  pattern_.jerk_y = jerk_.row(1).transpose();
  pattern_.com_position.row(2).setConstant(plan_.com_height);
  pattern_.com_velocity.row(2).setZero();
  pattern_.com_acceleration.row(2).setZero();
}

void WalkingPatternGenerator::generateCom() { trackAxes(); }

void WalkingPatternGenerator::generate() {
  trackAxes();
  sampleFootPoses(schedule_, feet_, pattern_);
}

void sampleFootPoses(const StepSchedule& schedule, const FootTrajectories& feet,
                     WalkingPattern& pattern) {
  int phase = 0;
  for (Eigen::Index k = 0; k < pattern.size(); ++k) {
    const double t = pattern.time(k);
    phase = schedule.phaseAt(t, phase);
    for (int foot = 0; foot < 2; ++foot) {
      const FootState s = feet.evaluate(foot, phase, t);
      pattern.foot_pose[foot].col(k) << s.position, s.yaw;
    }
    const SupportHeight h = feet.supportHeight(phase, t);
    pattern.com_position(2, k) += h.z;
    pattern.com_velocity(2, k) += h.rate;
    pattern.com_acceleration(2, k) += h.acceleration;
  }
}

}  // namespace walk
