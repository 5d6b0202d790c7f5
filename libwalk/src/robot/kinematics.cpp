#include "walk/core/robot/kinematics.hpp"

#include <Eigen/Geometry>

#include "point_jacobian.hpp"

namespace walk {

void forwardKinematics(const RobotModel& model, RobotData& data, const Eigen::Isometry3d& base,
                       const Eigen::Ref<const Eigen::VectorXd>& q) {
  const auto& bodies = model.bodies();
  data.body_pose[0] = model.floatingBase() ? base : Eigen::Isometry3d::Identity();
  data.body_com[0] = data.body_pose[0] * bodies[0].com;
  for (std::size_t b = 1; b < bodies.size(); ++b) {
    const Body& body = bodies[b];
    bodyPose(body, data.body_pose[static_cast<std::size_t>(body.parent)], q(body.joint),
             data.body_pose[b], data.joint_axis[b]);
    data.body_com[b] = data.body_pose[b] * body.com;
  }
  data.com_valid = false;
}

Eigen::Isometry3d framePose(const RobotModel& model, const RobotData& data, int frame) {
  const Frame& f = model.frames()[static_cast<std::size_t>(frame)];
  return data.body_pose[static_cast<std::size_t>(f.body)] * f.placement;
}


void frameJacobian(const RobotModel& model, const RobotData& data, int frame,
                   Eigen::Ref<Matrix6X> jacobian, const Eigen::Vector3d& offset) {
  const Frame& f = model.frames()[static_cast<std::size_t>(frame)];
  const Eigen::Vector3d p =
      data.body_pose[static_cast<std::size_t>(f.body)] * (f.placement * offset);
  jacobian.setZero();
  detail::pointJacobian(model, data, f.body, p, jacobian, true);
}

const Eigen::Vector3d& centerOfMass(const RobotModel& model, RobotData& data) {
  if (data.com_valid) {
    return data.com;
  }
  const auto& bodies = model.bodies();
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    data.subtree_mass[b] = bodies[b].mass;
    data.subtree_com[b] = bodies[b].mass * data.body_com[b];  // first moment, normalised below
  }
  // Children come after parents: accumulate first moments backwards.
  for (std::size_t b = bodies.size() - 1; b > 0; --b) {
    const auto parent = static_cast<std::size_t>(bodies[b].parent);
    data.subtree_mass[parent] += data.subtree_mass[b];
    data.subtree_com[parent] += data.subtree_com[b];
  }
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    if (data.subtree_mass[b] > 0.0) {
      data.subtree_com[b] /= data.subtree_mass[b];
    } else {
      data.subtree_com[b] = data.body_pose[b].translation();
    }
  }
  data.com = data.subtree_com[0];
  data.com_valid = true;
  return data.com;
}

void comJacobian(const RobotModel& model, RobotData& data, Eigen::Ref<Eigen::Matrix3Xd> jacobian) {
  const Eigen::Vector3d& c = centerOfMass(model, data);
  const double total = data.subtree_mass[0];
  jacobian.setZero();
  if (model.floatingBase()) {
    jacobian.block<3, 3>(0, 0).setIdentity();
    const Eigen::Vector3d r = c - data.body_pose[0].translation();
    jacobian.block<3, 3>(0, 3) << 0.0, r.z(), -r.y(), -r.z(), 0.0, r.x(), r.y(), -r.x(), 0.0;
  }
  // Joint j moves its subtree: dc/dq_j = (m_subtree / M) a x (c_subtree - o) (revolute).
  const auto& bodies = model.bodies();
  const int offset = model.baseDofs();
  for (std::size_t b = 1; b < bodies.size(); ++b) {
    const double share = data.subtree_mass[b] / total;
    const Eigen::Vector3d& a = data.joint_axis[b];
    const int col = offset + bodies[b].joint;
    if (bodies[b].type == JointType::Prismatic) {
      jacobian.col(col) = share * a;
    } else {
      jacobian.col(col) = share * a.cross(data.subtree_com[b] - data.body_pose[b].translation());
    }
  }
}

}  // namespace walk
