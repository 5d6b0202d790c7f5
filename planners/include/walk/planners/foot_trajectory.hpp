#pragma once
/// \file
/// Trajectories of both feet over a footstep plan: fixed while in support, a SwingTrajectory
/// (swing_trajectory.hpp: apex height, zero velocity at lift-off and touch-down) while swinging,
/// with the yaw blended by the same quintic q(s) = 10 s^3 - 15 s^4 + 6 s^5 over the shortest
/// angle, s = (t - t_lift-off) / single_support.

#include <Eigen/Core>
#include <vector>

#include "walk/planners/step_schedule.hpp"
#include "walk/planners/swing_trajectory.hpp"

namespace walk {

/// Pose and its rates of one foot (world frame).
struct FootState {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();      ///< sole centre (3) [m]
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();      ///< (3) [m/s]
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();  ///< (3) [m/s^2]
  double yaw = 0.0;                                        ///< heading about world z [rad]
  double yaw_rate = 0.0;                                   ///< [rad/s]
  double yaw_acceleration = 0.0;                           ///< [rad/s^2]
};

/// The swing trajectories of a schedule (immutable).
class FootTrajectories {
 public:
  FootTrajectories(const StepSchedule& schedule, double swing_height);

  /// State of foot `foot` (0 right, 1 left) at time t in phase `phase_index` of the schedule.
  /// Never throws, allocates nothing.
  FootState evaluate(int foot, int phase_index, double t) const;

 private:
  const StepSchedule* schedule_;
  std::vector<SwingTrajectory> swings_;  ///< one per phase (used by the swing phases)
};

}  // namespace walk
