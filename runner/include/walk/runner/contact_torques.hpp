#pragma once
/// \file
/// Joint torques that balance gravity against given contact wrenches (the quasi-static joint
/// rows of the floating-base equation of motion M vd + h = S^T tau + sum_i J_i^T w_i):
///
///   tau = g_q(q) - sum_i J_i,q^T w_i,
///
/// g_q the joint rows of the gravity vector (dynamics.hpp, kGravity), J_i,q the joint columns of
/// the 6 x nv Jacobian of contact frame i (kinematics.hpp: rows [linear; angular], world axes),
/// w_i = [f_i; tau_i] the ground-on-robot wrench at the frame's origin (world axes). With the
/// measured foot wrenches this is the gravity feed-forward of a position-controlled robot
/// (the servos then only correct the motion, not the load); with the desired contact forces of
/// a balance QP it is the torque command of a torque-controlled one. Call after
/// forwardKinematics(); allocates nothing (buffers sized at construction), never throws.

#include <span>
#include <vector>

#include <Eigen/Core>

#include "walk/core/contact/zmp.hpp"
#include "walk/core/robot/kinematics.hpp"

namespace walk::runner {

class ContactTorques {
 public:
  explicit ContactTorques(const RobotModel& model);
  /// tau (n) for the frames `frames` carrying the wrenches `wrenches` (same length; a wrench's
  /// moment is about the frame origin: wrench.point is not used). `data` holds the forward
  /// kinematics of the configuration.
  void compute(RobotData& data, std::span<const int> frames,
               std::span<const ContactWrench> wrenches, Eigen::Ref<Eigen::VectorXd> tau);

 private:
  const RobotModel* model_;
  Eigen::VectorXd gravity_;  ///< (nv)
  Matrix6X jacobian_;        ///< 6 x nv
};

}  // namespace walk::runner
