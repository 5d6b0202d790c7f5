#include "walk/core/robot/whole_body_ik.hpp"

#include <algorithm>

#include "walk/core/robot/kinematics.hpp"

namespace walk {

WholeBodyIk::WholeBodyIk(const RobotModel& model, IkSettings settings)
    : model_(model),
      chain_leg_(model.bodies().size(), -1),
      chain_index_(model.bodies().size(), -1),
      data_(model) {
  for (std::size_t leg = 0; leg < model.legs().size(); ++leg) {
    legs_.emplace_back(model, static_cast<int>(leg), settings);
    const std::vector<int>& chain = model.legs()[leg].bodies;
    for (std::size_t c = 0; c < chain.size(); ++c) {
      const auto b = static_cast<std::size_t>(chain[c]);
      if (chain_leg_[b] >= 0) legs_disjoint_ = false;
      chain_leg_[b] = static_cast<int>(leg);
      chain_index_[b] = static_cast<int>(c);
    }
  }
}

void WholeBodyIk::kinematics(const Eigen::Isometry3d& base,
                             const Eigen::Ref<const Eigen::VectorXd>& q) {
  bool from_legs = legs_disjoint_;
  for (const LegIk& leg : legs_) from_legs = from_legs && !leg.solvedChainPoses().empty();
  if (!from_legs) {
    forwardKinematics(model_, data_, base, q);
    return;
  }
  const auto& bodies = model_.bodies();
  data_.body_pose[0] = model_.floatingBase() ? base : Eigen::Isometry3d::Identity();
  data_.body_com[0] = data_.body_pose[0] * bodies[0].com;
  for (std::size_t b = 1; b < bodies.size(); ++b) {
    const Body& body = bodies[b];
    Eigen::Isometry3d& pose = data_.body_pose[b];
    if (chain_leg_[b] >= 0) {
      const LegIk& leg = legs_[static_cast<std::size_t>(chain_leg_[b])];
      const auto c = static_cast<std::size_t>(chain_index_[b]);
      pose = leg.solvedChainPoses()[c];
      data_.joint_axis[b] = leg.solvedChainAxes()[c];
    } else {  // as forwardKinematics()
      bodyPose(body, data_.body_pose[static_cast<std::size_t>(body.parent)], q(body.joint), pose,
               data_.joint_axis[b]);
    }
    data_.body_com[b] = pose * body.com;
  }
  data_.com_valid = false;
}

IkResult WholeBodyIk::solve(const Eigen::Isometry3d& base, std::span<const Eigen::Isometry3d> feet,
                            Eigen::Ref<Eigen::VectorXd> q) {
  IkResult worst;
  if (feet.size() != legs_.size()) {
    return worst;  // InvalidInput
  }
  worst.status = IkStatus::Converged;
  for (std::size_t leg = 0; leg < legs_.size(); ++leg) {
    const IkResult r = legs_[leg].solve(base, feet[leg], q);
    worst.iterations += r.iterations;
    worst.within_limits = worst.within_limits && r.within_limits;
    worst.position_error = std::max(worst.position_error, r.position_error);
    worst.orientation_error = std::max(worst.orientation_error, r.orientation_error);
    if (r.status != IkStatus::Converged) {
      worst.status = r.status;
    }
  }
  return worst;
}

IkResult WholeBodyIk::solveCom(const Eigen::Vector3d& com, Eigen::Isometry3d& base,
                               std::span<const Eigen::Isometry3d> feet,
                               Eigen::Ref<Eigen::VectorXd> q, double com_tolerance,
                               int max_iterations) {
  IkResult result;
  com_error_ = std::numeric_limits<double>::infinity();
  if (!com.allFinite()) {
    return result;
  }
  for (int it = 0; it < max_iterations; ++it) {
    result = solve(base, feet, q);
    if (result.status != IkStatus::Converged) {
      return result;
    }
    kinematics(base, q);
    const Eigen::Vector3d error = com - centerOfMass(model_, data_);
    com_error_ = error.norm();
    if (com_error_ <= com_tolerance) {
      return result;
    }
    base.translation() += error;
  }
  result.status = IkStatus::Unreachable;
  return result;
}

}  // namespace walk
