#include "walk/models/single_rigid_body.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <Eigen/Cholesky>

#include "walk/core/math/rpy.hpp"
#include "walk/core/math/skew.hpp"
#include "walk/core/error.hpp"
#include "walk/core/robot/dynamics.hpp"
#include "walk/core/robot/kinematics.hpp"
#include "walk/core/robot/robot_data.hpp"
#include "walk/core/robot/robot_model.hpp"

namespace walk {

SingleRigidBodyConfig singleRigidBodyFromRobot(const RobotModel& model,
                                               const Eigen::Ref<const Eigen::VectorXd>& q,
                                               double gravity) {
  if (q.size() != model.nq()) {
    std::ostringstream msg;
    msg << "singleRigidBodyFromRobot: joint configuration has " << q.size()
        << " entries, the robot has " << model.nq() << " joints";
    throw Error(msg.str());
  }
  RobotData data(model);
  forwardKinematics(model, data, Eigen::Isometry3d::Identity(), q);
  centerOfMass(model, data);
  SingleRigidBodyConfig cfg;
  cfg.mass = model.totalMass();
  const Eigen::Matrix3d I = compositeInertia(model, data);
  cfg.inertia = 0.5 * (I + I.transpose());
  cfg.gravity = gravity;
  return cfg;
}

SingleRigidBody::SingleRigidBody(const SingleRigidBodyConfig& config) : config_(config) {
  if (!(config.mass > 0.0) || !std::isfinite(config.mass)) {
    std::ostringstream msg;
    msg << "SingleRigidBody: mass must be finite and > 0 kg, got " << config.mass;
    throw Error(msg.str());
  }
  if (!(config.gravity > 0.0) || !std::isfinite(config.gravity)) {
    std::ostringstream msg;
    msg << "SingleRigidBody: gravity must be finite and > 0 m/s^2, got " << config.gravity;
    throw Error(msg.str());
  }
  const Eigen::Matrix3d& I = config.inertia;
  Eigen::LLT<Eigen::Matrix3d> llt(I);
  if (!I.allFinite() || (I - I.transpose()).norm() > 1e-9 * (1.0 + I.norm()) ||
      llt.info() != Eigen::Success) {
    throw Error("SingleRigidBody: inertia must be a finite symmetric positive definite 3x3 matrix");
  }
  inertia_inverse_ = llt.solve(Eigen::Matrix3d::Identity());
}

Eigen::Matrix3d SingleRigidBody::worldInertia(double yaw) const {
  const Eigen::Matrix3d R = rotationZ(yaw);
  return R * config_.inertia * R.transpose();
}

Eigen::Matrix3d SingleRigidBody::worldInertiaInverse(double yaw) const {
  const Eigen::Matrix3d R = rotationZ(yaw);
  return R * inertia_inverse_ * R.transpose();
}

void SingleRigidBody::continuous(double yaw, const Eigen::Ref<const Eigen::Matrix3Xd>& feet,
                                 StateMatrix& A, InputMatrix& B) const {
  const Eigen::Matrix3d Rz = rotationZ(yaw);
  A.setZero();
  A.block<3, 3>(0, 6) = Rz.transpose();           // Theta_dot = Rz^T omega
  A.block<3, 3>(3, 9).setIdentity();              // p_dot = pd
  A(11, 12) = 1.0;                                // pd_z_dot = g (gravity state)
  const int c = static_cast<int>(feet.cols());
  B.setZero(13, 3 * c);
  const Eigen::Matrix3d Iinv = worldInertiaInverse(yaw);
  for (int i = 0; i < c; ++i) {
    B.block<3, 3>(6, 3 * i) = Iinv * skew(feet.col(i));
    B.block<3, 3>(9, 3 * i) = Eigen::Matrix3d::Identity() / config_.mass;
  }
}

void SingleRigidBody::discrete(double yaw, const Eigen::Ref<const Eigen::Matrix3Xd>& feet,
                               double dt, StateMatrix& A_d, InputMatrix& B_d) const {
  // Terminating series of exp([A B; 0 0] dt) (M^3 = 0): written out block by block.
  const Eigen::Matrix3d Rz = rotationZ(yaw);
  const Eigen::Matrix3d RzT = Rz.transpose();
  A_d.setIdentity();
  A_d.block<3, 3>(0, 6) = RzT * dt;
  A_d.block<3, 3>(3, 9) = Eigen::Matrix3d::Identity() * dt;
  A_d(5, 12) = 0.5 * dt * dt;  // A^2 dt^2/2: p_z <- g
  A_d(11, 12) = dt;
  const int c = static_cast<int>(feet.cols());
  B_d.setZero(13, 3 * c);
  const Eigen::Matrix3d Iinv = worldInertiaInverse(yaw);
  const double inv_m = 1.0 / config_.mass;
  for (int i = 0; i < c; ++i) {
    const Eigen::Matrix3d W = Iinv * skew(feet.col(i));  // omega_dot per unit force
    B_d.block<3, 3>(0, 3 * i) = (0.5 * dt * dt) * (RzT * W);
    B_d.block<3, 3>(3, 3 * i) = Eigen::Matrix3d::Identity() * (0.5 * dt * dt * inv_m);
    B_d.block<3, 3>(6, 3 * i) = dt * W;
    B_d.block<3, 3>(9, 3 * i) = Eigen::Matrix3d::Identity() * (dt * inv_m);
  }
}

Eigen::Matrix<double, 12, 1> SingleRigidBody::convexState(const RigidBodyState& s) {
  const Eigen::Matrix3d R = s.orientation.normalized().toRotationMatrix();
  // R = Rz(yaw) Ry(pitch) Rx(roll)
  const double pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  const double roll = std::atan2(R(2, 1), R(2, 2));
  const double yaw = std::atan2(R(1, 0), R(0, 0));
  Eigen::Matrix<double, 12, 1> x;
  x << roll, pitch, yaw, s.position, s.angular_velocity, s.velocity;
  return x;
}

SingleRigidBody::StateVector SingleRigidBody::convexState13(const RigidBodyState& s) const {
  StateVector x;
  x << convexState(s), -config_.gravity;
  return x;
}

void SingleRigidBody::integrate(RigidBodyState& s, const Eigen::Ref<const Eigen::Matrix3Xd>& forces,
                                const Eigen::Ref<const Eigen::Matrix3Xd>& feet_world, double dt,
                                int substeps) const {
  if (substeps < 1) substeps = 1;
  const double h = dt / substeps;
  const Eigen::Vector3d g(0.0, 0.0, -config_.gravity);
  for (int k = 0; k < substeps; ++k) {
    // Wrench about the current CoM.
    Eigen::Vector3d F = Eigen::Vector3d::Zero(), tau = Eigen::Vector3d::Zero();
    for (Eigen::Index i = 0; i < forces.cols(); ++i) {
      F += forces.col(i);
      tau += (feet_world.col(i) - s.position).cross(forces.col(i));
    }
    const Eigen::Matrix3d R = s.orientation.toRotationMatrix();
    const Eigen::Matrix3d Iw = R * config_.inertia * R.transpose();
    const Eigen::Matrix3d Iw_inv = R * inertia_inverse_ * R.transpose();
    const Eigen::Vector3d& w = s.angular_velocity;
    // Euler's equation in the world frame: Iw wdot + w x Iw w = tau.
    const Eigen::Vector3d wdot = Iw_inv * (tau - w.cross(Iw * w));
    // Semi-implicit Euler: velocities first, then positions with the new velocities.
    s.velocity += h * (F / config_.mass + g);
    s.angular_velocity += h * wdot;
    s.position += h * s.velocity;
    const Eigen::Vector3d rot = s.angular_velocity * h;
    const double angle = rot.norm();
    if (angle > 0.0) {
      s.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(angle, rot / angle)) * s.orientation;
      s.orientation.normalize();
    }
  }
}

}  // namespace walk
