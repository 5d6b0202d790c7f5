#pragma once
/// \file
/// The joint command of a torque-controlled runner controller: the tick's torques saturated at
/// the effort limits with a constant joint damping, and, from the first failure on, a damping
/// command (zero torque and stiffness, failure damping on every joint) that lets the robot down
/// softly, with the reason kept for failureMessage(). Everything but the first failure's
/// message allocates nothing; nothing throws after reset().

#include <string>

#include <Eigen/Core>

#include "walk/sim/controller.hpp"

namespace walk::runner {

class DampedTorqueCommand {
 public:
  /// Zero torque at q with joint_damping on every joint; no failure. `controller` names the
  /// controller in the failure message.
  void reset(const std::string& controller, const Eigen::VectorXd& q,
             const Eigen::VectorXd& effort_limits, double joint_damping, double failure_damping);
  /// The tick's torques tau (n), saturated, into `out`: Ok; non-finite torques fail instead.
  sim::ControlStatus apply(const Eigen::VectorXd& tau, sim::JointCommand& out);
  /// Records "controller <name>: <why>" on the first failure and switches to the damping
  /// command; writes it into `out` and returns Failed.
  sim::ControlStatus fail(const char* why, sim::JointCommand& out);

  bool failed() const { return failed_; }
  const std::string& failure() const { return failure_; }
  /// The command of the last tick (the damping command after a failure).
  const sim::JointCommand& command() const { return command_; }

 private:
  std::string controller_;
  Eigen::VectorXd effort_;
  double failure_damping_ = 1.0;
  sim::JointCommand command_;
  std::string failure_;
  bool failed_ = false;
};

}  // namespace walk::runner
