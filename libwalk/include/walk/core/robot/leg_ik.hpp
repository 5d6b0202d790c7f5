#pragma once
/// \file
/// Inverse kinematics of one leg: the leg's joint angles that put its foot frame at a target.
///
/// Damped Gauss-Newton (Levenberg-Marquardt) on the leg's joints with the base pose held:
///   e = [p* - p(q); log(R* R(q)^T)],   dq = J^T (J J^T + lambda E)^-1 e,
/// with J the foot Jacobian restricted to the leg's joints. A leg with six or more joints
/// matches the full pose (6 rows); a shorter leg (a quadruped's three) matches the position only.
/// Each iteration updates only the leg's own chain (base -> foot), not the whole robot: the
/// other bodies move neither the foot nor J.
/// When the start fails it restarts from the middle of the joint ranges and from seeded random
/// configurations; a target no start reaches is reported Unreachable (never silently clamped),
/// with q left at the closest configuration found.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <span>
#include <vector>

#include "walk/core/robot/robot_model.hpp"

namespace walk {

/// Settings of the leg and whole-body IK.
struct IkSettings {
  int max_iterations = 60;          ///< Gauss-Newton iterations per start
  int restarts = 12;                ///< extra starts after the given guess fails
  double position_tolerance = 1e-10;     ///< [m] on |p* - p|
  double orientation_tolerance = 1e-10;  ///< [rad] on |log(R* R^T)|
  double max_step = 0.5;            ///< [rad or m] largest joint change per iteration
};

enum class IkStatus {
  Converged,    ///< the foot is at the target within the tolerances
  Unreachable,  ///< no start reached the target; q holds the closest configuration found
  InvalidInput  ///< non-finite target or configuration
};

/// Outcome of an IK solve.
struct IkResult {
  IkStatus status = IkStatus::InvalidInput;
  double position_error = 0.0;     ///< [m] remaining |p* - p|
  double orientation_error = 0.0;  ///< [rad] remaining rotation angle (0 for position-only legs)
  int iterations = 0;              ///< total over all starts
  bool within_limits = true;       ///< the solution respects the URDF position limits
};

/// IK of one leg of a RobotModel; owns its workspace (allocates only in the constructor).
class LegIk {
 public:
  LegIk(const RobotModel& model, int leg, IkSettings settings = {});

  /// Solve for the leg's joints. `q` (n) is the initial guess on entry; on return its leg entries
  /// hold the solution and all other entries are unchanged. Never throws.
  IkResult solve(const Eigen::Isometry3d& base, const Eigen::Isometry3d& foot_target,
                 Eigen::Ref<Eigen::VectorXd> q);

  /// Rows matched: 6 (pose) or 3 (position).
  int taskRows() const { return rows_; }

  /// World poses and joint axes of Leg::bodies for the base and the leg joints the last solve()
  /// returned, as forwardKinematics() computes them (the same arithmetic); empty when that
  /// solve() left none (invalid input, or its answer came from an earlier start than the last).
  std::span<const Eigen::Isometry3d> solvedChainPoses() const;
  std::span<const Eigen::Vector3d> solvedChainAxes() const;

 private:
  // One Gauss-Newton run from the current q_; returns the final task-error norms.
  IkResult run(const Eigen::Isometry3d& base, const Eigen::Isometry3d& target);
  // Poses and world axes of the chain's bodies and the foot pose for q_ (forwardKinematics()
  // restricted to the chain, same arithmetic). When the base orientation and the leg joints
  // are those of the previous call (bit for bit), the orientations and axes are that call's
  // and only the positions are computed again (the same operations on the same values).
  void chainKinematics(const Eigen::Isometry3d& base);
  // j_leg_ from the chain's poses and axes (frameJacobian() restricted to the leg's columns).
  void chainJacobian();
  void error(const Eigen::Isometry3d& target, Eigen::Matrix<double, 6, 1>& e) const;
  bool withinLimits(const Eigen::VectorXd& q) const;

  const RobotModel& model_;
  int leg_;
  IkSettings settings_;
  int rows_;
  std::vector<Eigen::Isometry3d> chain_pose_;  ///< (k) world pose of each of Leg::bodies
  std::vector<Eigen::Vector3d> chain_axis_;    ///< (k) world axis of each chain body's joint
  Eigen::Isometry3d foot_ = Eigen::Isometry3d::Identity();  ///< world pose of the foot frame
  Eigen::VectorXd q_;      ///< (n) working configuration
  Eigen::VectorXd best_;   ///< (n) closest configuration found so far
  Eigen::VectorXd lower_, upper_;  ///< (n) position limits (finite stand-ins for continuous)
  Eigen::MatrixXd j_leg_;  ///< (rows x k) foot Jacobian on the leg's k joints
  Eigen::VectorXd dq_;     ///< (k) joint step
  Eigen::VectorXd chain_q_;              ///< (k) leg joints of the last chainKinematics()
  Eigen::Matrix3d chain_base_linear_;    ///< base orientation of the last chainKinematics()
  bool chain_cached_ = false;            ///< chain_q_ and chain_base_linear_ are set
  bool solved_chain_ = false;            ///< chain_pose_ is of the last solve()'s answer
  unsigned random_state_ = 12345u;
};

}  // namespace walk
