#pragma once
/// \file
/// ZMP reference of a footstep plan: at the stance-foot centre in single support, at the
/// centre of the feet while standing, linear hand-over in each double support.
///
///   p_ref(t) = p_start + (t - t_start) / duration (p_end - p_start)   within a phase,
/// world frame (x, y) in m (StepSchedule gives p_start, p_end of every phase).

#include <Eigen/Core>

#include "walk/planners/step_schedule.hpp"

namespace walk {

/// ZMP reference (x, y) [m] at time t [s] inside `phase` (clamped to the phase).
Eigen::Vector2d zmpReferenceAt(const SchedulePhase& phase, double t);

/// ZMP reference at the samples t_k = k T, k = 0..n-1 (n = zmp.cols()), with the support
/// phase of each sample when `support` is not null (array of n). Allocates nothing.
void sampleZmpReference(const StepSchedule& schedule, double sample_period,
                        Eigen::Ref<Eigen::Matrix2Xd> zmp, SupportPhase* support = nullptr);

}  // namespace walk
