#include "walk/core/robot/whole_body_ik.hpp"

#include <algorithm>

#include "walk/core/robot/kinematics.hpp"

namespace walk {

WholeBodyIk::WholeBodyIk(const RobotModel& model, IkSettings settings) : model_(model), data_(model) {
  for (std::size_t leg = 0; leg < model.legs().size(); ++leg) {
    legs_.emplace_back(model, static_cast<int>(leg), settings);
  }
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
    forwardKinematics(model_, data_, base, q);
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
