#pragma once
/// \file
/// The phases of a footstep plan in time: standing, weight transfers, single supports.
///
/// From a FootstepPlan (footstep_plan.hpp) the walk is the sequence
///   stand (initial_double_support) | for each step: transfer (double_support), swing
///   (single_support) | transfer (double_support) | stand (final_double_support),
/// each phase with its support (double, or the stance foot), the ZMP reference at its start
/// and end (linear in between, world frame, m), the poses of both feet at its start and, for a
/// swing, the pose the swing foot lands at.

#include <Eigen/Core>
#include <vector>

#include "walk/planners/footstep_plan.hpp"

namespace walk {

/// Which feet support the robot.
enum class SupportPhase {
  Double = 0,  ///< both feet on the ground
  Right = 1,   ///< single support on the right foot (the left foot swings)
  Left = 2,    ///< single support on the left foot (the right foot swings)
};

/// Name of a support phase in output: "double", "right", "left" (the stance foot).
const char* supportName(SupportPhase support);

/// One phase of the walk.
struct SchedulePhase {
  double start = 0.0;     ///< start time [s]
  double duration = 0.0;  ///< duration [s], > 0
  SupportPhase support = SupportPhase::Double;
  Eigen::Vector2d zmp_start = Eigen::Vector2d::Zero();  ///< ZMP reference at start (x, y) [m]
  Eigen::Vector2d zmp_end = Eigen::Vector2d::Zero();    ///< ZMP reference at end (x, y) [m]
  FootPose feet[2];  ///< poses of the right (0) and left (1) foot at the start
  int swing = -1;    ///< swinging foot (0 right, 1 left), -1 in double support
  /// Where the swing foot lands (swing >= 0). Its yaw is unwrapped: the plan's yaw plus the
  /// multiple of 2 pi nearest the foot's yaw before the step (the foot turns by the shorter
  /// angle, and the yaws along the schedule are continuous).
  FootPose landing;
  int step = -1;     ///< index of the plan step this phase belongs to, -1 stand / final
};

/// The phases of a plan (immutable).
class StepSchedule {
 public:
  /// Builds the phases; validates the plan first (walk::Error naming the key).
  explicit StepSchedule(const FootstepPlan& plan);

  const std::vector<SchedulePhase>& phases() const { return phases_; }
  /// Total duration [s].
  double duration() const { return duration_; }
  /// Number of samples of period `sample_period` covering [0, duration]: floor(D/T) + 1.
  int sampleCount(double sample_period) const;
  /// Index of the phase containing t (the last one for t >= duration), searching forward
  /// from `hint` (pass the previous result when t grows). Never throws.
  int phaseAt(double t, int hint = 0) const;
  /// Feet at the end of the walk.
  const FootPose& finalFoot(int foot) const { return final_feet_[foot]; }

 private:
  std::vector<SchedulePhase> phases_;
  FootPose final_feet_[2];
  double duration_ = 0.0;
};

}  // namespace walk
