#pragma once
/// \file
/// Whole-body inverse kinematics of a legged robot: base pose (or CoM) and foot poses to joints.
///
/// The legs are independent chains from the base, so for a given base pose the problem splits
/// into one LegIk per leg. solveCom() also finds the base position that puts the whole-body CoM
/// at a target: a fixed-point iteration p_B <- p_B + (c* - c(q)) around the leg solves, which
/// converges because the CoM moves almost rigidly with the base.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <span>
#include <vector>

#include "walk/core/robot/leg_ik.hpp"
#include "walk/core/robot/robot_data.hpp"

namespace walk {

class WholeBodyIk {
 public:
  explicit WholeBodyIk(const RobotModel& model, IkSettings settings = {});

  /// Feet: one target pose per leg, in the order of RobotModel::legs(). `q` (n) is the initial
  /// guess on entry and the solution on return. Returns the worst leg's result. Never throws.
  IkResult solve(const Eigen::Isometry3d& base, std::span<const Eigen::Isometry3d> feet,
                 Eigen::Ref<Eigen::VectorXd> q);

  /// As solve(), with the base position unknown: `base` gives the base orientation and the
  /// initial base position on entry, and the base pose that puts the CoM at `com` on return.
  IkResult solveCom(const Eigen::Vector3d& com, Eigen::Isometry3d& base,
                    std::span<const Eigen::Isometry3d> feet, Eigen::Ref<Eigen::VectorXd> q,
                    double com_tolerance = 1e-10, int max_iterations = 50);

  /// Remaining |c* - c| of the last solveCom() [m].
  double comError() const { return com_error_; }

 private:
  // data_'s forward kinematics for base and q after solve() converged: the legs' bodies from
  // the leg solvers' chains (the same arithmetic as forwardKinematics()), the others computed.
  void kinematics(const Eigen::Isometry3d& base, const Eigen::Ref<const Eigen::VectorXd>& q);

  const RobotModel& model_;
  std::vector<LegIk> legs_;
  std::vector<int> chain_leg_;    ///< per body: the leg whose chain holds it, -1 for none
  std::vector<int> chain_index_;  ///< per body: its index in that chain
  bool legs_disjoint_ = true;     ///< no body is in two legs' chains
  RobotData data_;
  double com_error_ = 0.0;
};

}  // namespace walk
