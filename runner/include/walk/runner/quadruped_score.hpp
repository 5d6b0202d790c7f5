#pragma once
/// \file
/// Scores a quadruped run from the simulator's ground truth against the controller's command
/// schedule (quadruped_command.hpp). For run summaries and tests; never given to a controller.
///
/// Per command segment [t_i, t_{i+1}) (the last ends with the run), over [t_i + settle, t_{i+1}):
///   measured velocity  v = mean of the true CoM velocity in the true yaw frame (x, y) and mean
///                      true yaw rate,
///   velocity error     |v_xy - v_cmd| / max(|v_cmd|, v_floor)  (relative; v_floor = 0.1 m/s),
///   yaw-rate error     |w_z - w_cmd| / max(|w_cmd|, w_floor)   (w_floor = 0.1 rad/s).
/// Over the whole run, every simulation step with the true state:
///   height error   rms of (c_z - mean z of the loaded feet's contact points) - h_cmd, with h_cmd
///                  the command's height or the CoM height above the feet at the start;
///   orientation    rms of roll and of pitch, the largest tilt (angle of the base z axis);
///   foot slip      the horizontal path of a loaded foot's contact point (the material point
///                  `foot_radius` below the foot frame origin, so rolling is not slip) summed
///                  over each stance; mean and largest per stance;
///   cost of transport  sum |tau . qd| h / (m g d), d the horizontal path length of the CoM
///                  (-1 when d < 1 cm).
/// A foot is loaded when the normal component of its contact force exceeds contact_force.

#include <array>
#include <vector>

#include <Eigen/Core>

#include "walk/runner/quadruped_command.hpp"
#include "walk/sim/robot.hpp"

namespace walk::runner {

/// The velocity score of one command segment.
struct VelocitySegment {
  double from = 0.0, to = 0.0;  ///< the measured window [s]
  Eigen::Vector3d commanded = Eigen::Vector3d::Zero();  ///< vx, vy [m/s], yaw rate [rad/s]
  Eigen::Vector3d measured = Eigen::Vector3d::Zero();   ///< means over the window
  double velocity_error = 0.0;  ///< relative (see the file comment)
  double yaw_rate_error = 0.0;  ///< relative
  long samples = 0;
};

class QuadrupedScore {
 public:
  /// `duration` of the run [s]; settle [s] left out at the start of each segment.
  QuadrupedScore(const QuadrupedCommandSchedule& commands, double duration, double settle = 1.0,
                 double foot_radius = 0.02, double contact_force = 8.0);
  /// Call after every simulation step, t since the start [s], h the step [s]. The first call
  /// takes the starting CoM height. Allocates nothing.
  void observe(double t, double h, const sim::Robot& robot);

  /// Segments with at least one sample.
  std::vector<VelocitySegment> segments() const;
  /// Largest relative velocity (or yaw-rate) error over the segments with samples (0 if none).
  double maxVelocityError() const;
  double maxYawRateError() const;
  double heightErrorRms() const;
  double rollRms() const;
  double pitchRms() const;
  double maxTilt() const { return max_tilt_; }
  double meanSlip() const;
  double maxSlip() const { return max_slip_; }
  int stances() const { return stances_; }
  double costOfTransport() const;
  double distance() const { return distance_; }

 private:
  QuadrupedCommandSchedule commands_;
  std::vector<VelocitySegment> segments_;
  std::vector<Eigen::Vector3d> sums_;
  double settle_, foot_radius_, contact_force_;
  bool started_ = false;
  double start_height_ = 0.0;
  long samples_ = 0, height_samples_ = 0;
  double height_sq_ = 0.0, roll_sq_ = 0.0, pitch_sq_ = 0.0, max_tilt_ = 0.0;
  std::array<bool, 4> loaded_{};
  std::array<double, 4> slip_{};
  double slip_total_ = 0.0, max_slip_ = 0.0;
  int stances_ = 0;
  double energy_ = 0.0, distance_ = 0.0, mass_ = 0.0;
  Eigen::Vector2d last_com_ = Eigen::Vector2d::Zero();
};

}  // namespace walk::runner
