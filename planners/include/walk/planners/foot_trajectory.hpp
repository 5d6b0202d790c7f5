#pragma once
/// \file
/// Trajectories of both feet over a footstep plan: fixed while in support, a SwingTrajectory
/// (swing_trajectory.hpp: apex height, zero velocity at lift-off and touch-down) while swinging,
/// with the yaw blended by the same quintic q(s) = 10 s^3 - 15 s^4 + 6 s^5 over the shortest
/// angle, s = (t - t_lift-off) / single_support. Soles at their planned heights (FootPose::z):
/// the swing apex lies swing_height above the higher of lift-off and touch-down.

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

/// Mean support height of a walk at one time and its rates (foot_trajectory.hpp).
struct SupportHeight {
  double z = 0.0;             ///< [m]
  double rate = 0.0;          ///< [m/s]
  double acceleration = 0.0;  ///< [m/s^2]
};

/// The swing trajectories of a schedule (immutable).
class FootTrajectories {
 public:
  FootTrajectories(const StepSchedule& schedule, double swing_height);

  /// State of foot `foot` (0 right, 1 left) at time t in phase `phase_index` of the schedule.
  /// Never throws, allocates nothing.
  FootState evaluate(int foot, int phase_index, double t) const;
  /// Mean support height: the mean of the two soles' planned heights (FootPose::z), the swing
  /// foot's counted as lift-off height blended to its landing height by the same quintic q(s)
  /// over the swing. Constant in double support, 0 throughout on flat plans. The CoM height of
  /// the patterns follows it. Never throws, allocates nothing.
  SupportHeight supportHeight(int phase_index, double t) const;

 private:
  const StepSchedule* schedule_;
  std::vector<SwingTrajectory> swings_;  ///< one per phase (used by the swing phases)
};

}  // namespace walk
