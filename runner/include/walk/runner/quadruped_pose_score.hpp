#pragma once
/// \file
/// Scores a standing quadruped's body-pose tracking (quadruped_balance) from the simulator's
/// ground truth against the command schedule (quadruped_command.hpp). For run summaries and
/// tests; never given to a controller.
///
/// At the first sample: the start heading psi_0 (true base yaw), the start CoM height c_z,0 and
/// the ground z_g, the mean of the feet's lowest points (foot frame origins foot_radius below).
/// Command i asks for roll r_i, pitch p_i, yaw psi_0 + y_i and CoM height
/// (h_i > 0 ? z_g + h_i : c_z,0) + offset_z,i. Over the last `window` seconds of each command's
/// span, the largest |error| of the true base roll, pitch and yaw (ZYX angles, wrapped) and of
/// the true CoM height. The window lets the reference (rate-limited and filtered by the
/// controller) arrive first.

#include <vector>

#include <Eigen/Core>

#include "walk/runner/quadruped_command.hpp"
#include "walk/sim/robot.hpp"

namespace walk::runner {

struct PoseSegment {
  double from = 0.0, to = 0.0;                                  ///< the window [s]
  Eigen::Vector3d commanded_rpy = Eigen::Vector3d::Zero();      ///< [rad] (yaw absolute)
  double commanded_height = 0.0;                                ///< CoM z [m]
  Eigen::Vector3d max_rpy_error = Eigen::Vector3d::Zero();      ///< [rad]
  double max_height_error = 0.0;                                ///< [m]
  long samples = 0;
};

class QuadrupedPoseScore {
 public:
  QuadrupedPoseScore(const QuadrupedCommandSchedule& commands, double duration,
                     double window = 0.4, double foot_radius = 0.02);
  /// After every simulation step, t since the start [s]. Allocates nothing.
  void observe(double t, const sim::Robot& robot);
  /// The segments with samples.
  std::vector<PoseSegment> segments() const;
  /// Largest errors over the segments: roll or pitch, yaw [rad], height [m].
  double maxRollPitchError() const;
  double maxYawError() const;
  double maxHeightError() const;

 private:
  QuadrupedCommandSchedule commands_;
  std::vector<PoseSegment> segments_;
  double window_, foot_radius_;
  bool started_ = false;
};

}  // namespace walk::runner
