#pragma once
/// \file
/// Forward kinematics, frame Jacobians, centre of mass and its Jacobian.
///
/// All functions take (model, data, ...) and allocate nothing. Jacobians map the generalised
/// velocity v = [v_B; omega_B; qd] (see robot_model.hpp) to the world-aligned twist of a frame,
/// rows [linear velocity of the frame origin (3); angular velocity (3)], both in world axes.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "walk/core/robot/robot_data.hpp"
#include "walk/core/robot/robot_model.hpp"

namespace walk {

/// 6 x nv Jacobian type.
using Matrix6X = Eigen::Matrix<double, 6, Eigen::Dynamic>;

/// Body poses and joint axes for base pose `base` (ignored with a fixed base) and joints q (n).
void forwardKinematics(const RobotModel& model, RobotData& data, const Eigen::Isometry3d& base,
                       const Eigen::Ref<const Eigen::VectorXd>& q);

/// One step of forwardKinematics(): the world pose of `body` from its parent's world pose and
/// its joint position qj (pose = parent * origin * joint motion about / along the axis; the
/// joint frame is the body frame) and its joint axis in world axes. The leg and whole-body IK
/// use it on their chains, so that they compute the same poses bit for bit.
inline void bodyPose(const Body& body, const Eigen::Isometry3d& parent, double qj,
                     Eigen::Isometry3d& pose, Eigen::Vector3d& axis) {
  pose = parent * body.origin;
  if (body.type == JointType::Prismatic) {
    pose.translation() += pose.linear() * (body.axis * qj);
  } else {
    pose.linear() = pose.linear() * Eigen::AngleAxisd(qj, body.axis).toRotationMatrix();
  }
  axis = pose.linear() * body.axis;
}

/// World pose of frame `frame` (index from RobotModel::frameIndex) after forwardKinematics().
Eigen::Isometry3d framePose(const RobotModel& model, const RobotData& data, int frame);

/// 6 x nv world-aligned Jacobian of the point `offset` (frame coordinates) of frame `frame`.
void frameJacobian(const RobotModel& model, const RobotData& data, int frame,
                   Eigen::Ref<Matrix6X> jacobian,
                   const Eigen::Vector3d& offset = Eigen::Vector3d::Zero());

/// Whole-body centre of mass in world [m]; also fills the subtree masses and CoMs of data.
const Eigen::Vector3d& centerOfMass(const RobotModel& model, RobotData& data);

/// 3 x nv Jacobian of the whole-body CoM (calls centerOfMass() if not done for this FK).
void comJacobian(const RobotModel& model, RobotData& data, Eigen::Ref<Eigen::Matrix3Xd> jacobian);

}  // namespace walk
