#include "walk/planners/zmp_reference.hpp"

#include <algorithm>

namespace walk {

Eigen::Vector2d zmpReferenceAt(const SchedulePhase& phase, double t) {
  const double s = std::clamp((t - phase.start) / phase.duration, 0.0, 1.0);
  return phase.zmp_start + s * (phase.zmp_end - phase.zmp_start);
}

void sampleZmpReference(const StepSchedule& schedule, double sample_period,
                        Eigen::Ref<Eigen::Matrix2Xd> zmp, SupportPhase* support) {
  int phase = 0;
  for (Eigen::Index k = 0; k < zmp.cols(); ++k) {
    const double t = static_cast<double>(k) * sample_period;
    phase = schedule.phaseAt(t, phase);
    const SchedulePhase& p = schedule.phases()[static_cast<std::size_t>(phase)];
    zmp.col(k) = zmpReferenceAt(p, t);
    if (support) support[k] = p.support;
  }
}

}  // namespace walk
