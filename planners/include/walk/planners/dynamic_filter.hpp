#pragma once
/// \file
/// Kajita's dynamic filter: a second preview-control stage that corrects the cart-table CoM
/// pattern for the ZMP error of the full multibody robot.
///
/// 1. The pattern (walking_pattern.hpp) gives the CoM c(k) and the feet; whole-body IK
///    (walk/core/robot/whole_body_ik.hpp) gives the robot's motion with its CoM at c(k), the
///    soles at the feet poses and the pelvis upright, heading the mean of the feet yaws.
/// 2. The multibody ZMP of that motion on the ground z = 0 (world frame) from the rates of the
///    linear momentum P and of the angular momentum L about the world origin:
///      P = sum_i m_i cd_i,   L = sum_i (m_i c_i x cd_i + R_i I_i R_i' w_i),
///      F = Pd - M g0,   N = Ld - M c x g0,   p_x = -N_y / F_z,   p_y = N_x / F_z,
///    with c_i, R_i the CoM and orientation of body i, I_i its inertia about its CoM (body
///    axes), g0 = (0, 0, -g), and cd_i, w_i, Pd, Ld central finite differences of the IK-ed
///    motion at the sample period T.
/// 3. The ZMP error dp(k) = p_ref(k) - p_mb(k) is the reference of a second preview controller
///    (same gains) that starts at rest at zero; its CoM dx(k) is added to the CoM of the
///    pattern. The multibody ZMP of c + dx is then p_mb + (cart-table ZMP of dx) ~ p_ref, up to
///    the difference between the robot's response and the cart table's.
///
/// Measured with models/robots/biped.urdf (tests/planners/test_preview_dynamic_filter.cpp):
/// on the default plan one pass lowers the peak multibody ZMP error from 45.4 to 13.5 mm and
/// the rms from 21.0 to 3.2 mm. The remaining peak is the start-up of the second stage, which
/// starts at rest while the error already varies within its horizon (t = 0.01 s); with an
/// initial stand of 3.2 s instead of 1.6 s the peak falls to 7.7 mm (at swing lift-off).
/// Further passes lower the rms (0.76 mm after two) but not the peak.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "walk/core/robot/robot_model.hpp"
#include "walk/core/robot/whole_body_ik.hpp"
#include "walk/planners/walking_pattern.hpp"

namespace walk {

/// Settings of the dynamic filter.
struct DynamicFilterConfig {
  /// Sole frame of the right foot in the robot model (the plan's foot position is its origin).
  std::string right_sole_frame = "r_sole";
  /// Sole frame of the left foot.
  std::string left_sole_frame = "l_sole";
  /// Number of correction passes (each one recomputes the multibody ZMP), >= 1.
  int passes = 1;
};

/// Outcome of a multibody-ZMP evaluation.
struct MultibodyZmpStatus {
  bool ok = false;           ///< IK converged at every sample
  int failed_sample = -1;    ///< first sample where IK did not converge (-1 if none)
  double max_com_error = 0;  ///< largest |c* - c| left by the IK [m]
};

/// Multibody ZMP of a motion given as base poses and joint angles at the sample period T
/// (columns of q are samples, n_q x n). Fills zmp (2 x n); allocates only its buffers.
class MultibodyZmp {
 public:
  MultibodyZmp(const RobotModel& model, double sample_period);

  /// ZMP of the motion (base[k], q.col(k)), k = 0..n-1 (see the file comment for the
  /// equations; one-sided differences at the two ends).
  void compute(const std::vector<Eigen::Isometry3d>& base, const Eigen::MatrixXd& q,
               Eigen::Ref<Eigen::Matrix2Xd> zmp);

  /// Linear momentum (3 x n) and angular momentum about the world origin (3 x n) of the last
  /// compute() [kg m/s, kg m^2/s].
  const Eigen::Matrix3Xd& linearMomentum() const { return linear_; }
  const Eigen::Matrix3Xd& angularMomentum() const { return angular_; }

 private:
  const RobotModel& model_;
  double sample_period_;
  RobotData data_;
  std::vector<Eigen::Matrix3Xd> body_com_;                   ///< per body (3 x n)
  std::vector<std::vector<Eigen::Matrix3d>> body_rotation_;  ///< per body, per sample
  Eigen::Matrix3Xd linear_, angular_, com_;
};

/// The dynamic filter on a walking pattern (see the file comment).
class DynamicFilter {
 public:
  /// `initial_joints` (n_q) is the IK guess at the first sample (e.g. a knees-bent stance);
  /// `sample_period` the pattern's T. Throws walk::Error when a sole frame is not in the
  /// model or the guess has the wrong size.
  DynamicFilter(const RobotModel& model, const Eigen::VectorXd& initial_joints,
                double sample_period, const DynamicFilterConfig& config = {});

  /// Whole-body IK of the pattern: base poses and joints at every sample. Returns the status.
  MultibodyZmpStatus solveMotion(const WalkingPattern& pattern,
                                 std::vector<Eigen::Isometry3d>& base, Eigen::MatrixXd& q);

  /// Multibody ZMP (2 x n) of a pattern through solveMotion().
  MultibodyZmpStatus multibodyZmp(const WalkingPattern& pattern, Eigen::Matrix2Xd& zmp);

  /// Filters `pattern` in place with the controller of `generator` (the pattern's own
  /// generator): CoM, velocity, acceleration corrected; `zmp` keeps the cart-table ZMP of the
  /// corrected CoM. `before` and `after` receive the multibody ZMP of the input and of the
  /// output. Returns the status of the last evaluation.
  MultibodyZmpStatus filter(const WalkingPatternGenerator& generator, WalkingPattern& pattern,
                            Eigen::Matrix2Xd& before, Eigen::Matrix2Xd& after);

 private:
  const RobotModel& model_;
  DynamicFilterConfig config_;
  WholeBodyIk ik_;
  int leg_of_foot_[2] = {0, 1};     ///< robot leg index of the right (0) and left (1) foot
  Eigen::VectorXd initial_joints_;  ///< IK guess at the first sample (n_q)
  MultibodyZmp zmp_;
  std::vector<Eigen::Isometry3d> base_;
  Eigen::MatrixXd q_;
};

/// Peak |p_mb - p_ref| (Euclidean, x-y) over the samples [m].
double peakZmpError(const Eigen::Matrix2Xd& zmp, const Eigen::Matrix2Xd& reference);

}  // namespace walk
