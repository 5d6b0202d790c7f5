#include "walk/runner/damped_torque_command.hpp"

namespace walk::runner {

void DampedTorqueCommand::reset(const std::string& controller, const Eigen::VectorXd& q,
                                const Eigen::VectorXd& effort_limits, double joint_damping,
                                double failure_damping) {
  controller_ = controller;
  effort_ = effort_limits;
  failure_damping_ = failure_damping;
  command_ = sim::JointCommand::zero(q);
  command_.kd.setConstant(joint_damping);
  failure_.clear();
  failed_ = false;
}

sim::ControlStatus DampedTorqueCommand::apply(const Eigen::VectorXd& tau, sim::JointCommand& out) {
  if (failed_) return fail("", out);
  if (!tau.allFinite()) return fail("non-finite joint torques", out);
  command_.tau = tau.cwiseMax(-effort_).cwiseMin(effort_);
  out = command_;
  return sim::ControlStatus::Ok;
}

sim::ControlStatus DampedTorqueCommand::fail(const char* why, sim::JointCommand& out) {
  if (!failed_) {
    failed_ = true;
    failure_ = "controller " + controller_ + ": " + why;  // once: allocation accepted
    command_.tau.setZero();
    command_.kp.setZero();
    command_.kd.setConstant(failure_damping_);
  }
  out = command_;
  return sim::ControlStatus::Failed;
}

}  // namespace walk::runner
