#pragma once
/// \file
/// Walking pattern of a footstep plan by ZMP preview control of the cart-table model.
///
/// From a FootstepPlan: the StepSchedule, the sampled ZMP reference p_ref(k) (x and y), the
/// preview controller (preview_control.hpp) run on each axis, the swing-foot trajectories and
/// the support phase, at t_k = k T, k = 0..n-1. The CoM height is constant (z_c).
///
/// Both axes are computed relative to the initial reference o = p_ref(0): the control law
/// tracks p_ref(k) - o and o is added back, which makes the pattern exactly invariant to
/// where the plan is (the truncated preview gains do not sum exactly to -K_x[0], so the law
/// in absolute coordinates would push a robot standing far from the origin).

#include <Eigen/Core>
#include <vector>

#include "walk/planners/foot_trajectory.hpp"
#include "walk/planners/footstep_plan.hpp"
#include "walk/planners/preview_control.hpp"
#include "walk/planners/step_schedule.hpp"

namespace walk {

/// A sampled walking pattern (n samples; columns are samples; world frame, SI units).
struct WalkingPattern {
  Eigen::VectorXd time;               ///< t_k = k T (n) [s]
  Eigen::Matrix3Xd com_position;      ///< CoM (3 x n) [m], z = z_c
  Eigen::Matrix3Xd com_velocity;      ///< (3 x n) [m/s]
  Eigen::Matrix3Xd com_acceleration;  ///< (3 x n) [m/s^2]
  Eigen::Matrix2Xd zmp_reference;     ///< p_ref (2 x n) [m]
  Eigen::Matrix2Xd zmp;               ///< cart-table ZMP p = x - (z_c/g) xdd (2 x n) [m]
  Eigen::VectorXd jerk_x, jerk_y;     ///< control input u (n) [m/s^3]
  /// Foot poses [x, y, z, yaw] (4 x n) of the right (0) and left (1) foot [m, rad].
  Eigen::Matrix<double, 4, Eigen::Dynamic> foot_pose[2];
  std::vector<SupportPhase> support;  ///< support phase of each sample (n)

  /// Number of samples n.
  Eigen::Index size() const { return time.size(); }
  /// Allocates every array for n samples.
  void resize(Eigen::Index n);
};

/// ZMP error statistics of a pattern: |p - p_ref| over all samples (Euclidean in x, y).
struct ZmpErrorStats {
  double max = 0.0;    ///< max_k |p(k) - p_ref(k)| [m]
  double rms = 0.0;    ///< root mean square [m]
  double max_x = 0.0;  ///< max_k |p_x - p_ref,x| [m]
  double max_y = 0.0;  ///< max_k |p_y - p_ref,y| [m]
};

/// Statistics of p - p_ref of a pattern.
ZmpErrorStats zmpErrorStats(const WalkingPattern& pattern);

/// Throws walk::Error "footstep plan: the <generator> pattern generator gives a non-finite
/// <quantity> at t = <time> s ..." for the first sample of `pattern` with a NaN or infinite
/// entry (time, CoM, ZMP, jerk, feet). The generators call it once at construction, so that a
/// plan whose numbers overflow (weights, CoM height against the phase durations) is rejected
/// before any pattern is used.
void requireFinite(const WalkingPattern& pattern, const std::string& generator);

/// Fills pattern.foot_pose at the pattern's sample times from the feet's trajectories over the
/// schedule, and adds the mean support height (FootTrajectories::supportHeight) and its rates
/// to the CoM's z rows (call it once after the CoM was computed at constant height).
/// Allocates nothing, never throws.
void sampleFootPoses(const StepSchedule& schedule, const FootTrajectories& feet,
                     WalkingPattern& pattern);

/// The generator: built once for a plan (allocates), then generate() allocates nothing.
class WalkingPatternGenerator {
 public:
  /// Validates the plan (walk::Error naming the key), builds the model, gains and workspace,
  /// and generates the pattern once: walk::Error if a sample is not finite (requireFinite).
  explicit WalkingPatternGenerator(const FootstepPlan& plan);

  /// Fills pattern(): ZMP reference, preview control on x and y, feet, support. Never throws.
  void generate();
  /// The same with the CoM only (ZMP reference and preview control; no feet), for timing.
  void generateCom();

  const WalkingPattern& pattern() const { return pattern_; }
  const FootstepPlan& plan() const { return plan_; }
  const StepSchedule& schedule() const { return schedule_; }
  const PreviewController& controller() const { return controller_; }
  const FootTrajectories& feet() const { return feet_; }
  Eigen::Index samples() const { return pattern_.size(); }

 private:
  void trackAxes();

  FootstepPlan plan_;
  StepSchedule schedule_;
  FootTrajectories feet_;
  PreviewController controller_;
  WalkingPattern pattern_;
  // Workspace (n samples): relative references and preview sums (2 x n), states per axis
  // (3 x n), ZMP and jerk (2 x n).
  Eigen::Matrix2Xd reference_;
  Eigen::Matrix2Xd sums_;
  Eigen::Matrix3Xd states_[2];
  Eigen::Matrix2Xd zmp_;
  Eigen::Matrix2Xd jerk_;
};

}  // namespace walk
