#include "walk/planners/step_schedule.hpp"

#include <cmath>

namespace walk {

const char* supportName(SupportPhase support) {
  switch (support) {
    case SupportPhase::Right:
      return "right";
    case SupportPhase::Left:
      return "left";
    default:
      return "double";
  }
}

StepSchedule::StepSchedule(const FootstepPlan& plan) {
  validate(plan);
  FootPose feet[2] = {plan.initial_right, plan.initial_left};
  double t = 0.0;
  auto push = [&](double duration, SupportPhase support, const Eigen::Vector2d& from,
                  const Eigen::Vector2d& to, int step) {
    SchedulePhase p;
    p.start = t;
    p.duration = duration;
    p.support = support;
    p.zmp_start = from;
    p.zmp_end = to;
    p.feet[0] = feet[0];
    p.feet[1] = feet[1];
    p.step = step;
    phases_.push_back(p);
    t += duration;
    return &phases_.back();
  };
  const auto& timing = plan.timing;
  Eigen::Vector2d zmp = 0.5 * (feet[0].position + feet[1].position);
  phases_.reserve(2 * plan.steps.size() + 3);
  push(timing.initial_double_support, SupportPhase::Double, zmp, zmp, -1);
  for (std::size_t i = 0; i < plan.steps.size(); ++i) {
    const Footstep& s = plan.steps[i];
    const int swing = static_cast<int>(s.foot);
    const int stance = 1 - swing;
    const Eigen::Vector2d target = feet[stance].position;
    const int step = static_cast<int>(i);
    push(timing.double_support, SupportPhase::Double, zmp, target, step);
    SchedulePhase* single =
        push(timing.single_support, stance == 0 ? SupportPhase::Right : SupportPhase::Left, target,
             target, step);
    single->swing = swing;
    // Unwrapped landing yaw: the plan's yaw plus the multiple of 2 pi nearest the foot's yaw
    // before the step, so the foot turns by the shorter angle and its yaw stays continuous.
    const double turn = std::remainder(s.yaw - feet[swing].yaw, 2.0 * M_PI);
    single->landing = FootPose{s.position, feet[swing].yaw + turn, s.z, s.pitch};
    feet[swing] = single->landing;
    zmp = target;
  }
  const Eigen::Vector2d centre = 0.5 * (feet[0].position + feet[1].position);
  push(timing.double_support, SupportPhase::Double, zmp, centre, -1);
  push(timing.final_double_support, SupportPhase::Double, centre, centre, -1);
  final_feet_[0] = feet[0];
  final_feet_[1] = feet[1];
  duration_ = t;
}

int StepSchedule::sampleCount(double sample_period) const {
  return static_cast<int>(std::floor(duration_ / sample_period + 1e-9)) + 1;
}

int StepSchedule::phaseAt(double t, int hint) const {
  const int n = static_cast<int>(phases_.size());
  int i = (hint >= 0 && hint < n && phases_[hint].start <= t) ? hint : 0;
  while (i + 1 < n && t >= phases_[i + 1].start) ++i;
  return i;
}

}  // namespace walk
