#pragma once
// Internal: the world-aligned Jacobian of a point on a body, shared by kinematics and dynamics.

#include "walk/core/robot/robot_data.hpp"
#include "walk/core/robot/robot_model.hpp"

namespace walk::detail {

// Columns of the world-aligned Jacobian of world point p on body `body` (rows 0-2 linear,
// rows 3-5 angular when wanted); jacobian must be zeroed by the caller.
template <typename Derived>
inline void pointJacobian(const RobotModel& model, const RobotData& data, int body, const Eigen::Vector3d& p,
                   Eigen::MatrixBase<Derived>& jacobian, bool angular) {
  if (model.floatingBase()) {
    jacobian.template block<3, 3>(0, 0).setIdentity();
    const Eigen::Vector3d r = p - data.body_pose[0].translation();
    // v_p = v_B + omega_B x r = v_B - [r]x omega_B
    jacobian.template block<3, 3>(0, 3) << 0.0, r.z(), -r.y(), -r.z(), 0.0, r.x(), r.y(), -r.x(), 0.0;
    if (angular) {
      jacobian.template block<3, 3>(3, 3).setIdentity();
    }
  }
  const int offset = model.baseDofs();
  const auto& bodies = model.bodies();
  for (int b = body; b > 0; b = bodies[static_cast<std::size_t>(b)].parent) {
    const Body& k = bodies[static_cast<std::size_t>(b)];
    const Eigen::Vector3d& a = data.joint_axis[static_cast<std::size_t>(b)];
    const int col = offset + k.joint;
    if (k.type == JointType::Prismatic) {
      jacobian.template block<3, 1>(0, col) = a;
    } else {
      jacobian.template block<3, 1>(0, col) =
          a.cross(p - data.body_pose[static_cast<std::size_t>(b)].translation());
      if (angular) {
        jacobian.template block<3, 1>(3, col) = a;
      }
    }
  }
}

}  // namespace walk::detail
