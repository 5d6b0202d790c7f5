#pragma once
/// \file
/// Scores a walk from the simulator's ground truth against its footstep plan: the plan is
/// anchored on the robot's true initial soles (alignPlan, walking_controller.hpp) and each
/// footprint is measured where the foot truly stands `settle` seconds after its planned landing
/// (the end of its swing phase, step_schedule.hpp):
///   landing error = |p_true - p_plan| (horizontal), |yaw_true - yaw_plan| (wrapped) and
///   |z_true - (z_0 + z_plan)| (height; z_0 the mean height of the true initial soles, z_plan
///   the step's planned height, Footstep::z) and |theta_true - theta_plan| (sole pitch about
///   its own lateral axis after its heading, Footstep::pitch),
///   final CoM error = |c_true(T) - m| (horizontal), m the midpoint of the plan's final feet;
/// and, when built with a pattern generator, the ZMP error |p - p_ref| of the ZMP measured by
/// the foot sensors at the true sole poses (GroundTruth::zmp) against the ZMP of the pattern's
/// CoM motion at the same time (the stabilizer's reference), rms and max over the walk.
/// For tests and run summaries; never given to a controller.

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "walk/planners/footstep_plan.hpp"
#include "walk/planners/pattern_generator.hpp"
#include "walk/planners/step_schedule.hpp"

namespace walk::runner {

struct FootprintError {
  int step = 0;            ///< plan step index
  int foot = 0;            ///< 0 right, 1 left
  double time = 0.0;       ///< when it was measured [s]
  double position = 0.0;   ///< horizontal landing error [m]
  double yaw = 0.0;        ///< |yaw error| [rad]
  double height = 0.0;     ///< |height error| [m]
  double pitch = 0.0;      ///< |sole pitch error| [rad]
};

class WalkingScore {
 public:
  /// `plan` as loaded; right/left the true initial sole poses; com_height any positive value
  /// (the schedule does not depend on it); settle [s] after each landing.
  WalkingScore(const FootstepPlan& plan, const Eigen::Isometry3d& right,
               const Eigen::Isometry3d& left, double settle = 0.1);
  /// As above, and the ZMP score against the pattern of `generator` ("preview", "dcm") for the
  /// plan at CoM height com_height (the controller's). Throws walk::Error for a bad generator.
  WalkingScore(const FootstepPlan& plan, const Eigen::Isometry3d& right,
               const Eigen::Isometry3d& left, const std::string& generator, double com_height,
               double settle = 0.1);
  ~WalkingScore();
  /// Adds the measured ZMP (world x-y) at time t to the ZMP score (no-op without a generator).
  void observeZmp(double t, const Eigen::Vector2d& zmp);
  /// ZMP error rms and max [m] (0 without samples), and the number of samples.
  double zmpErrorRms() const;
  double zmpErrorMax() const { return zmp_max_; }
  long zmpSamples() const { return zmp_samples_; }
  /// Call every step with the time since the walk started and the true sole poses.
  void observe(double t, const Eigen::Isometry3d& right, const Eigen::Isometry3d& left);
  /// The footprints measured so far (in landing order).
  const std::vector<FootprintError>& footprints() const { return footprints_; }
  /// Largest landing errors over the footprints measured so far.
  double maxPositionError() const;
  double maxYawError() const;
  double maxHeightError() const;
  double maxPitchError() const;
  /// Steps of the plan, and how many were measured.
  int plannedSteps() const { return static_cast<int>(plan_.steps.size()); }
  /// |c_xy - midpoint of the plan's final feet| [m].
  double finalComError(const Eigen::Vector3d& com) const;
  const FootstepPlan& plan() const { return plan_; }

 private:
  FootstepPlan plan_;
  StepSchedule schedule_;
  double settle_;
  double ground_ = 0.0;  ///< mean height of the true initial soles [m]
  std::vector<double> measure_at_;  ///< per plan step
  std::vector<FootprintError> footprints_;
  std::size_t next_ = 0;
  std::unique_ptr<PatternGenerator> generator_;
  double zmp_sum_sq_ = 0.0, zmp_max_ = 0.0;
  long zmp_samples_ = 0;
};

}  // namespace walk::runner
