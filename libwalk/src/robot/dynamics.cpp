#include "walk/core/robot/dynamics.hpp"

#include <Eigen/Cholesky>

#include "point_jacobian.hpp"

namespace walk {

void gravityTorques(const RobotModel& model, RobotData& data, Eigen::Ref<Eigen::VectorXd> tau) {
  // V = -M g0 . c  =>  g(q) = dV/dq = -M J_c^T g0 (sum of m_i J_ci equals M J_c).
  comJacobian(model, data, data.jacobian.topRows<3>());
  tau.noalias() = -model.totalMass() * (data.jacobian.topRows<3>().transpose() * kGravity);
}

void massMatrix(const RobotModel& model, RobotData& data, Eigen::Ref<Eigen::MatrixXd> mass) {
  // M = sum_i m_i J_ci^T J_ci + J_wi^T (R_i I_i R_i^T) J_wi over bodies.
  mass.setZero();
  const auto& bodies = model.bodies();
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const Body& body = bodies[b];
    if (body.mass <= 0.0) {
      continue;
    }
    data.jacobian.setZero();
    detail::pointJacobian(model, data, static_cast<int>(b), data.body_com[b], data.jacobian, true);
    const Eigen::Matrix3d& R = data.body_pose[b].linear();
    const Eigen::Matrix3d inertia_world = R * body.inertia * R.transpose();
    mass.noalias() += body.mass * data.jacobian.topRows<3>().transpose() * data.jacobian.topRows<3>();
    data.rotated_jacobian.noalias() = inertia_world * data.jacobian.bottomRows<3>();
    mass.noalias() += data.jacobian.bottomRows<3>().transpose() * data.rotated_jacobian;
  }
}

Eigen::Matrix3d compositeInertia(const RobotModel& model, RobotData& data) {
  const Eigen::Vector3d& c = centerOfMass(model, data);
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
  const auto& bodies = model.bodies();
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const Eigen::Matrix3d& R = data.body_pose[b].linear();
    const Eigen::Vector3d d = data.body_com[b] - c;
    inertia += R * bodies[b].inertia * R.transpose() +
               bodies[b].mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  }
  return inertia;
}

void legMassMatrix(const RobotModel& model, RobotData& data, int leg,
                   Eigen::Ref<Eigen::MatrixXd> mass) {
  massMatrix(model, data, data.mass_matrix);
  const auto& joints = model.legs()[static_cast<std::size_t>(leg)].joints;
  const int offset = model.baseDofs();
  for (std::size_t r = 0; r < joints.size(); ++r) {
    for (std::size_t c = 0; c < joints.size(); ++c) {
      mass(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) =
          data.mass_matrix(offset + joints[r], offset + joints[c]);
    }
  }
}

void legOperationalSpaceInertia(const RobotModel& model, RobotData& data, int leg, int rows,
                                Eigen::Ref<Eigen::MatrixXd> lambda) {
  constexpr int kMax = 12;  // fixed-capacity buffers: no heap for legs up to 12 joints
  using Buffer = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMax, kMax>;
  const Leg& info = model.legs()[static_cast<std::size_t>(leg)];
  const auto k = static_cast<Eigen::Index>(info.joints.size());
  Buffer m_leg(k, k);
  legMassMatrix(model, data, leg, m_leg);
  frameJacobian(model, data, info.foot, data.jacobian);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, kMax> j_leg(rows, k);
  const int offset = model.baseDofs();
  for (Eigen::Index c = 0; c < k; ++c) {
    j_leg.col(c) = data.jacobian.col(offset + info.joints[static_cast<std::size_t>(c)]).head(rows);
  }
  // Lambda = (J M^-1 J^T)^-1
  const Eigen::LLT<Buffer> m_factor(m_leg);
  const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMax, 6> m_inv_jt =
      m_factor.solve(j_leg.transpose());
  const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6> inverse = j_leg * m_inv_jt;
  lambda = inverse.inverse();
}

}  // namespace walk
