#include "walk/core/robot/dynamics.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "point_jacobian.hpp"

namespace walk {

namespace {
// Largest leg handled with fixed-size column buffers in legMassMatrix (longer legs: dynamic).
constexpr int kMaxLegJointsForMass = 12;
}  // namespace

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
  // The leg's block of M = sum_b m_b J_cb^T J_cb + J_wb^T (R_b I_b R_b^T) J_wb, from the leg's
  // own columns only: joint j moves body b (b in its subtree) by w = a_j, v = a_j x (c_b - o_j)
  // (revolute; prismatic: w = 0, v = a_j), a_j, o_j its world axis and origin. O(bodies x k^2)
  // instead of the O(bodies x nv^2) of the whole matrix.
  const auto& joints = model.legs()[static_cast<std::size_t>(leg)].joints;
  const auto k = static_cast<Eigen::Index>(joints.size());
  const int offset = model.baseDofs();
  if (k > kMaxLegJointsForMass) {  // beyond the fixed buffers: the block of the whole matrix
    massMatrix(model, data, data.mass_matrix);
    for (Eigen::Index r = 0; r < k; ++r) {
      for (Eigen::Index c = 0; c < k; ++c) {
        mass(r, c) = data.mass_matrix(offset + joints[static_cast<std::size_t>(r)],
                                      offset + joints[static_cast<std::size_t>(c)]);
      }
    }
    return;
  }
  mass.setZero();
  const auto& bodies = model.bodies();
  Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxLegJointsForMass> v(3, k), w(3, k);
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const Body& body = bodies[b];
    if (body.mass <= 0.0) continue;
    bool moved = false;
    for (Eigen::Index r = 0; r < k; ++r) {
      const int jb = model.jointBody(joints[static_cast<std::size_t>(r)]);
      bool descendant = false;
      for (int a = static_cast<int>(b); a >= 0; a = bodies[static_cast<std::size_t>(a)].parent) {
        if (a == jb) {
          descendant = true;
          break;
        }
      }
      v.col(r).setZero();
      w.col(r).setZero();
      if (!descendant) continue;
      moved = true;
      const auto j = static_cast<std::size_t>(jb);
      const Eigen::Vector3d& axis = data.joint_axis[j];
      if (bodies[j].type == JointType::Prismatic) {
        v.col(r) = axis;
      } else {
        w.col(r) = axis;
        v.col(r) = axis.cross(data.body_com[b] - data.body_pose[j].translation());
      }
    }
    if (!moved) continue;
    const Eigen::Matrix3d& R = data.body_pose[b].linear();
    const Eigen::Matrix3d inertia_world = R * body.inertia * R.transpose();
    mass.noalias() += body.mass * v.transpose() * v;
    mass.noalias() += w.transpose() * (inertia_world * w);
  }
}

OperationalSpaceStatus legOperationalSpaceInertia(const RobotModel& model, RobotData& data,
                                                  int leg, int rows,
                                                  Eigen::Ref<Eigen::MatrixXd> lambda) {
  using TaskMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6>;
  if (leg < 0 || leg >= static_cast<int>(model.legs().size()) || (rows != 3 && rows != 6) ||
      lambda.rows() != rows || lambda.cols() != rows) {
    return OperationalSpaceStatus::InvalidInput;
  }
  const Leg& info = model.legs()[static_cast<std::size_t>(leg)];
  const auto k = static_cast<Eigen::Index>(info.joints.size());
  lambda.setZero();
  // M_leg (k x k) and W = J^T (k x rows) in the workspaces sized for the longest leg.
  auto m_leg = data.leg_mass.topLeftCorner(k, k);
  legMassMatrix(model, data, leg, m_leg);
  frameJacobian(model, data, info.foot, data.jacobian);
  auto w = data.leg_solve.topLeftCorner(k, rows);
  const int offset = model.baseDofs();
  for (Eigen::Index c = 0; c < k; ++c) {
    w.row(c) = data.jacobian.col(offset + info.joints[static_cast<std::size_t>(c)])
                   .head(rows)
                   .transpose();
  }
  if (!m_leg.allFinite() || !w.allFinite()) {
    return OperationalSpaceStatus::InvalidInput;
  }
  // M_leg = L L^T in place; W <- L^-1 J^T, so that J M_leg^-1 J^T = W^T W.
  Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> factor(m_leg);
  if (factor.info() != Eigen::Success) {
    return OperationalSpaceStatus::SingularMassMatrix;
  }
  factor.matrixL().solveInPlace(w);
  TaskMatrix inverse(rows, rows);
  inverse.noalias() = w.transpose() * w;
  // Lambda = V diag(1 / mu_i) V^T over the eigenvalues mu_i of J M_leg^-1 J^T that are not zero.
  const Eigen::SelfAdjointEigenSolver<TaskMatrix> eigen(inverse);
  if (eigen.info() != Eigen::Success) {
    return OperationalSpaceStatus::InvalidInput;
  }
  const auto& mu = eigen.eigenvalues();
  const double threshold = 1e-9 * mu.cwiseAbs().maxCoeff();
  OperationalSpaceStatus status = OperationalSpaceStatus::Ok;
  for (Eigen::Index i = 0; i < rows; ++i) {
    if (mu(i) > threshold && mu(i) > 0.0) {
      lambda.noalias() += (1.0 / mu(i)) * eigen.eigenvectors().col(i) *
                          eigen.eigenvectors().col(i).transpose();
    } else {
      status = OperationalSpaceStatus::RankDeficient;
    }
  }
  return status;
}

}  // namespace walk
