#include "walk/runner/walking_score.hpp"

#include <algorithm>
#include <cmath>

#include "walk/runner/walking_controller.hpp"

namespace walk::runner {

WalkingScore::WalkingScore(const FootstepPlan& plan, const Eigen::Isometry3d& right,
                           const Eigen::Isometry3d& left, double settle)
    : plan_(alignPlan(plan, right, left, plan.com_height)), schedule_(plan_), settle_(settle) {
  ground_ = 0.5 * (right.translation().z() + left.translation().z());
  measure_at_.assign(plan_.steps.size(), -1.0);
  for (const SchedulePhase& phase : schedule_.phases()) {
    if (phase.swing >= 0 && phase.step >= 0) {
      measure_at_[static_cast<std::size_t>(phase.step)] = phase.start + phase.duration + settle_;
    }
  }
}

WalkingScore::WalkingScore(const FootstepPlan& plan, const Eigen::Isometry3d& right,
                           const Eigen::Isometry3d& left, const std::string& generator,
                           double com_height, double settle)
    : WalkingScore(plan, right, left, settle) {
  FootstepPlan reference = plan_;
  reference.com_height = com_height;
  generator_ = makePatternGenerator(generator, reference);
  generator_->generate();
}

WalkingScore::~WalkingScore() = default;

void WalkingScore::observeZmp(double t, const Eigen::Vector2d& zmp) {
  if (!generator_ || !zmp.allFinite()) return;
  const WalkingPattern& p = generator_->pattern();
  const double T = plan_.sample_period;
  const Eigen::Index n = p.size();
  const Eigen::Index k = std::clamp<Eigen::Index>(static_cast<Eigen::Index>(std::lround(t / T)), 0, n - 1);
  const double e = (zmp - p.zmp.col(k)).norm();
  zmp_sum_sq_ += e * e;
  zmp_max_ = std::max(zmp_max_, e);
  ++zmp_samples_;
}

double WalkingScore::zmpErrorRms() const {
  return zmp_samples_ > 0 ? std::sqrt(zmp_sum_sq_ / static_cast<double>(zmp_samples_)) : 0.0;
}

void WalkingScore::observe(double t, const Eigen::Isometry3d& right, const Eigen::Isometry3d& left) {
  while (next_ < measure_at_.size() && t >= measure_at_[next_]) {
    const Footstep& step = plan_.steps[next_];
    const int foot = step.foot == Foot::Right ? 0 : 1;
    const Eigen::Isometry3d& pose = foot == 0 ? right : left;
    FootprintError e;
    e.step = static_cast<int>(next_);
    e.foot = foot;
    e.time = t;
    e.position = (pose.translation().head<2>() - step.position).norm();
    const double yaw = std::atan2(pose.linear()(1, 0), pose.linear()(0, 0));
    e.yaw = std::abs(std::remainder(yaw - step.yaw, 2.0 * M_PI));
    e.height = std::abs(pose.translation().z() - (ground_ + step.z));
    // R = Rz(yaw) Ry(pitch): the sole x axis is (cos yaw cos pitch, sin yaw cos pitch, -sin pitch).
    const Eigen::Matrix3d& R = pose.linear();
    const double pitch = std::atan2(-R(2, 0), std::hypot(R(0, 0), R(1, 0)));
    e.pitch = std::abs(pitch - step.pitch);
    footprints_.push_back(e);
    ++next_;
  }
}

namespace {

// The largest of one error field over the footprints (0 with none).
double largest(const std::vector<FootprintError>& footprints, double FootprintError::*field) {
  double m = 0.0;
  for (const auto& f : footprints) m = std::max(m, f.*field);
  return m;
}

}  // namespace

double WalkingScore::maxPositionError() const {
  return largest(footprints_, &FootprintError::position);
}
double WalkingScore::maxYawError() const { return largest(footprints_, &FootprintError::yaw); }
double WalkingScore::maxHeightError() const {
  return largest(footprints_, &FootprintError::height);
}
double WalkingScore::maxPitchError() const { return largest(footprints_, &FootprintError::pitch); }

double WalkingScore::finalComError(const Eigen::Vector3d& com) const {
  const Eigen::Vector2d mid = 0.5 * (schedule_.finalFoot(0).position + schedule_.finalFoot(1).position);
  return (com.head<2>() - mid).norm();
}

}  // namespace walk::runner
