// Single rigid body: exact discretisation against a fine numerical integration of the continuous
// model and against a general matrix exponential; nonlinear body conserves momentum.
#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Eigenvalues>
#include <unsupported/Eigen/MatrixFunctions>

#include <walk/core/data_path.hpp>
#include <walk/core/error.hpp>
#include <walk/core/robot/robot_model.hpp>
#include <walk/models/single_rigid_body.hpp>
#include "support/rk4.hpp"

namespace {

using walk::SingleRigidBody;

Eigen::Matrix<double, 3, 4> standardFeet() {
  Eigen::Matrix<double, 3, 4> r;
  r << 0.19, 0.19, -0.19, -0.19, -0.114, 0.114, -0.114, 0.114, -0.30, -0.31, -0.29, -0.30;
  return r;
}

TEST(SingleRigidBody, DiscretisationMatchesFineIntegration) {
  const SingleRigidBody model;
  const double yaw = 0.7, dt = 0.03;
  const auto feet = standardFeet();
  SingleRigidBody::StateMatrix Ac, Ad;
  SingleRigidBody::InputMatrix Bc, Bd;
  model.continuous(yaw, feet, Ac, Bc);
  model.discrete(yaw, feet, dt, Ad, Bd);
  ASSERT_EQ(Bd.cols(), 12);

  // RK4 with 2000 steps of x' = Ac x + Bc u, u constant, from x0 (gravity state included).
  SingleRigidBody::StateVector x0;
  x0 << 0.05, -0.03, yaw, 0.1, -0.2, 0.3, 0.4, -0.5, 0.6, 0.5, 0.1, -0.2, -9.81;
  Eigen::Matrix<double, 12, 1> u;
  u << 5, -3, 30, -4, 2, 25, 3, 3, 20, -2, -1, 28;
  auto f = [&](const SingleRigidBody::StateVector& s, double) -> SingleRigidBody::StateVector {
    return Ac * s + Bc * u;
  };
  const SingleRigidBody::StateVector x = walk::test::rk4(f, x0, 0.0, dt, 2000);
  const SingleRigidBody::StateVector xd = Ad * x0 + Bd * u;
  EXPECT_LT((xd - x).norm(), 1e-10 * (1.0 + x.norm()));

  // Columns of A_d and B_d individually by integrating unit initial states / inputs.
  for (int c = 0; c < 13 + 12; ++c) {
    SingleRigidBody::StateVector s = SingleRigidBody::StateVector::Zero();
    Eigen::Matrix<double, 12, 1> uu = Eigen::Matrix<double, 12, 1>::Zero();
    if (c < 13) s(c) = 1.0; else uu(c - 13) = 1.0;
    auto fc = [&](const SingleRigidBody::StateVector& z) -> SingleRigidBody::StateVector {
      return Ac * z + Bc * uu;
    };
    for (int k = 0; k < 200; ++k) {
      const double hh = dt / 200;
      const auto k1 = fc(s), k2 = fc(s + 0.5 * hh * k1), k3 = fc(s + 0.5 * hh * k2),
                 k4 = fc(s + hh * k3);
      s += hh / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    const SingleRigidBody::StateVector col = c < 13 ? Ad.col(c).eval() : Bd.col(c - 13).eval();
    EXPECT_LT((col - s).norm(), 1e-12) << "column " << c;
  }
}

TEST(SingleRigidBody, DiscretisationEqualsBlockMatrixExponential) {
  const SingleRigidBody model;
  const auto feet = standardFeet();
  for (double yaw : {0.0, 1.3, -2.9}) {
    for (double dt : {0.01, 0.03, 0.1}) {
      SingleRigidBody::StateMatrix Ac, Ad;
      SingleRigidBody::InputMatrix Bc, Bd;
      model.continuous(yaw, feet, Ac, Bc);
      model.discrete(yaw, feet, dt, Ad, Bd);
      Eigen::MatrixXd M = Eigen::MatrixXd::Zero(25, 25);
      M.topLeftCorner(13, 13) = Ac * dt;
      M.topRightCorner(13, 12) = Bc * dt;
      const Eigen::MatrixXd E = M.exp();
      EXPECT_LT((E.topLeftCorner(13, 13) - Ad).norm(), 1e-13);
      EXPECT_LT((E.topRightCorner(13, 12) - Bd).norm(), 1e-13);
      EXPECT_LT((E.bottomRightCorner(12, 12) - Eigen::MatrixXd::Identity(12, 12)).norm(), 1e-14);
    }
  }
}

TEST(SingleRigidBody, WorldInertiaIsYawRotated) {
  const SingleRigidBody model;
  const double yaw = 0.4;
  const Eigen::Matrix3d R = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_LT((model.worldInertia(yaw) - R * model.bodyInertia() * R.transpose()).norm(), 1e-14);
  EXPECT_LT((model.worldInertia(yaw) * model.worldInertiaInverse(yaw) -
             Eigen::Matrix3d::Identity()).norm(), 1e-12);
}

TEST(SingleRigidBody, NonlinearBodyConservesMomentumWithoutForces) {
  walk::SingleRigidBodyConfig cfg;
  cfg.gravity = 9.81;
  const SingleRigidBody model(cfg);
  walk::RigidBodyState s;
  s.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()));
  s.angular_velocity << 1.0, -2.0, 0.5;
  s.velocity << 0.3, 0.2, 1.0;
  auto angularMomentum = [&](const walk::RigidBodyState& st) {
    const Eigen::Matrix3d R = st.orientation.toRotationMatrix();
    return (R * model.bodyInertia() * R.transpose() * st.angular_velocity).eval();
  };
  const Eigen::Vector3d L0 = angularMomentum(s);
  const Eigen::Matrix3Xd none(3, 0);
  for (int k = 0; k < 100; ++k) model.integrate(s, none, none, 0.01, 100);
  // Angular momentum in the world frame is conserved by the torque-free body.
  EXPECT_LT((angularMomentum(s) - L0).norm(), 2e-2 * L0.norm());
  // Free fall: vz = 1 - g t.
  EXPECT_NEAR(s.velocity.z(), 1.0 - 9.81 * 1.0, 1e-9);
  EXPECT_NEAR(s.velocity.x(), 0.3, 1e-12);
}

TEST(SingleRigidBody, ConvexStateRoundTripsRpy) {
  walk::RigidBodyState s;
  const double roll = 0.1, pitch = -0.2, yaw = 2.5;
  s.orientation = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                  Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                  Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX());
  const auto x = SingleRigidBody::convexState(s);
  EXPECT_NEAR(x(0), roll, 1e-12);
  EXPECT_NEAR(x(1), pitch, 1e-12);
  EXPECT_NEAR(x(2), yaw, 1e-12);
}

TEST(SingleRigidBody, MassPropertiesFromTheShippedQuadruped) {
  const auto robot = walk::RobotModel::fromUrdfFile(walk::dataPath("models/robots/quadruped.urdf"));
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(robot.nq());
  const walk::SingleRigidBodyConfig cfg = walk::singleRigidBodyFromRobot(robot, q);
  EXPECT_NEAR(cfg.mass, robot.totalMass(), 1e-12);
  EXPECT_LT((cfg.inertia - cfg.inertia.transpose()).norm(), 1e-12);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cfg.inertia);
  EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0);
  // Triangle inequality of principal moments of a rigid body.
  const Eigen::Vector3d l = eig.eigenvalues();
  EXPECT_LE(l(2), l(0) + l(1) + 1e-12);
  const SingleRigidBody model(cfg);  // accepted by the model
  EXPECT_GT(model.mass(), 0.0);
  EXPECT_THROW(walk::singleRigidBodyFromRobot(robot, Eigen::VectorXd::Zero(robot.nq() + 1)),
               walk::Error);
}

TEST(SingleRigidBody, RejectsBadMassProperties) {
  walk::SingleRigidBodyConfig cfg;
  cfg.mass = -1.0;
  EXPECT_THROW(SingleRigidBody{cfg}, walk::Error);
  cfg = {};
  cfg.inertia(0, 0) = -1.0;
  EXPECT_THROW(SingleRigidBody{cfg}, walk::Error);
}

}  // namespace
