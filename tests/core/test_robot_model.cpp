// Robot model from URDF: frame Jacobians, CoM Jacobian, gravity torques and mass matrices against
// finite differences and against KDL's own solvers, on a random tree, a random chain and the
// shipped robots.

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <kdl/chaindynparam.hpp>
#include <kdl/treefksolverpos_recursive.hpp>
#include <kdl/treejnttojacsolver.hpp>
#include <random>

#include "support/random_urdf.hpp"
#include "walk/core/data_path.hpp"
#include "walk/core/robot/dynamics.hpp"
#include "walk/core/robot/kinematics.hpp"
#include "walk/core/robot/urdf_to_kdl.hpp"

namespace walk {
namespace {

Eigen::Vector3d rotationVector(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.axis() * aa.angle();
}

// Configuration moved by h along velocity coordinate k (world-aligned base twist, then joints).
void perturb(const RobotModel& model, Eigen::Isometry3d& base, Eigen::VectorXd& q, int k, double h) {
  if (model.floatingBase() && k < 3) {
    base.translation()(k) += h;
  } else if (model.floatingBase() && k < 6) {
    base.linear() = Eigen::AngleAxisd(h, Eigen::Vector3d::Unit(k - 3)).toRotationMatrix() * base.linear();
  } else {
    q(k - model.baseDofs()) += h;
  }
}

struct Configuration {
  Eigen::Isometry3d base;
  Eigen::VectorXd q;
};

// Central-difference Jacobian of a frame pose (rows linear, angular).
Matrix6X finiteDifferenceJacobian(const RobotModel& model, const Configuration& c, int frame) {
  constexpr double h = 1e-6;
  RobotData data(model);
  Matrix6X J(6, model.nv());
  for (int k = 0; k < model.nv(); ++k) {
    Configuration plus = c, minus = c;
    perturb(model, plus.base, plus.q, k, h);
    perturb(model, minus.base, minus.q, k, -h);
    forwardKinematics(model, data, plus.base, plus.q);
    const Eigen::Isometry3d fp = framePose(model, data, frame);
    forwardKinematics(model, data, minus.base, minus.q);
    const Eigen::Isometry3d fm = framePose(model, data, frame);
    J.col(k).head<3>() = (fp.translation() - fm.translation()) / (2 * h);
    J.col(k).tail<3>() = rotationVector(fp.linear() * fm.linear().transpose()) / (2 * h);
  }
  return J;
}

Eigen::Matrix3Xd finiteDifferenceComJacobian(const RobotModel& model, const Configuration& c) {
  constexpr double h = 1e-6;
  RobotData data(model);
  Eigen::Matrix3Xd J(3, model.nv());
  for (int k = 0; k < model.nv(); ++k) {
    Configuration plus = c, minus = c;
    perturb(model, plus.base, plus.q, k, h);
    perturb(model, minus.base, minus.q, k, -h);
    forwardKinematics(model, data, plus.base, plus.q);
    const Eigen::Vector3d cp = centerOfMass(model, data);
    forwardKinematics(model, data, minus.base, minus.q);
    J.col(k) = (cp - centerOfMass(model, data)) / (2 * h);
  }
  return J;
}

double potentialEnergy(const RobotModel& model, const Configuration& c) {
  RobotData data(model);
  forwardKinematics(model, data, c.base, c.q);
  return -model.totalMass() * kGravity.dot(centerOfMass(model, data));
}

// Every property of this file on one model at `samples` random configurations.
void checkModel(const RobotModel& model, std::mt19937& rng, int samples) {
  RobotData data(model);
  Matrix6X J(6, model.nv());
  Eigen::Matrix3Xd Jc(3, model.nv());
  Eigen::VectorXd g(model.nv());
  Eigen::MatrixXd M(model.nv(), model.nv());
  for (int s = 0; s < samples; ++s) {
    const Configuration c{test::randomPose(rng), test::randomConfiguration(rng, model.nq())};
    forwardKinematics(model, data, c.base, c.q);
    for (int f = 0; f < static_cast<int>(model.frames().size()); ++f) {
      frameJacobian(model, data, f, J);
      const Matrix6X fd = finiteDifferenceJacobian(model, c, f);
      EXPECT_LT((J - fd).cwiseAbs().maxCoeff(), 1e-6)
          << model.name() << " frame " << model.frames()[static_cast<std::size_t>(f)].name;
    }
    // A point offset in the frame: J_p = J_linear - [p - o]x J_angular.
    const Eigen::Vector3d offset(0.1, -0.2, 0.05);
    const int last = static_cast<int>(model.frames().size()) - 1;
    frameJacobian(model, data, last, J);
    Matrix6X Jp(6, model.nv());
    frameJacobian(model, data, last, Jp, offset);
    const Eigen::Vector3d r = framePose(model, data, last).linear() * offset;
    for (int k = 0; k < model.nv(); ++k) {
      const Eigen::Vector3d expected = J.col(k).head<3>() + J.col(k).tail<3>().cross(r);
      EXPECT_LT((Jp.col(k).head<3>() - expected).norm(), 1e-12);
    }

    comJacobian(model, data, Jc);
    EXPECT_LT((Jc - finiteDifferenceComJacobian(model, c)).cwiseAbs().maxCoeff(), 1e-6) << model.name();

    // Gravity torques are the gradient of the potential energy.
    gravityTorques(model, data, g);
    for (int k = 0; k < model.nv(); ++k) {
      constexpr double h = 1e-6;
      Configuration plus = c, minus = c;
      perturb(model, plus.base, plus.q, k, h);
      perturb(model, minus.base, minus.q, k, -h);
      const double dV = (potentialEnergy(model, plus) - potentialEnergy(model, minus)) / (2 * h);
      EXPECT_NEAR(g(k), dV, 1e-5 * (1.0 + std::abs(dV))) << model.name() << " coordinate " << k;
    }

    forwardKinematics(model, data, c.base, c.q);
    massMatrix(model, data, M);
    EXPECT_LT((M - M.transpose()).cwiseAbs().maxCoeff(), 1e-12);
    const Eigen::VectorXd eig = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(M).eigenvalues();
    EXPECT_GT(eig.minCoeff(), 0.0) << model.name();
    if (model.floatingBase()) {
      // Linear block of M is the total mass; the angular block is the composite inertia
      // shifted to the base origin: I_c + M (|r|^2 E - r r^T), r = c - p_B.
      EXPECT_LT((M.block<3, 3>(0, 0) - model.totalMass() * Eigen::Matrix3d::Identity()).norm(), 1e-9);
      const Eigen::Vector3d rc = centerOfMass(model, data) - c.base.translation();
      const Eigen::Matrix3d shifted =
          compositeInertia(model, data) +
          model.totalMass() * (rc.squaredNorm() * Eigen::Matrix3d::Identity() - rc * rc.transpose());
      EXPECT_LT((M.block<3, 3>(3, 3) - shifted).norm(), 1e-9 * (1.0 + shifted.norm()));
    }
  }
}

TEST(RobotModel, RandomTreeJacobiansGravityMassMatrix) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 6; ++trial) {
    const auto model = RobotModel::fromUrdfString(test::randomUrdf(rng, 9, false), "random tree");
    checkModel(model, rng, 3);
  }
}

TEST(RobotModel, RandomChainFixedBase) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 4; ++trial) {
    const auto model =
        RobotModel::fromUrdfString(test::randomUrdf(rng, 8, true), "random chain", BaseType::Fixed);
    EXPECT_EQ(model.nv(), model.nq());
    checkModel(model, rng, 3);
  }
}

TEST(RobotModel, ShippedRobots) {
  std::mt19937 rng(3);
  for (const char* file : {"models/robots/biped.urdf", "models/robots/quadruped.urdf"}) {
    const auto model = RobotModel::fromUrdfFile(dataPath(file));
    EXPECT_EQ(model.nq(), 12) << file;
    checkModel(model, rng, 2);
  }
}

// KDL's own solvers on the KDL tree walk converted are an independent reference for the
// fixed-base kinematics and dynamics.
TEST(RobotModel, MatchesKdlSolversOnRandomChain) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 5; ++trial) {
    const std::string xml = test::randomUrdf(rng, 8, true);
    const auto model = RobotModel::fromUrdfString(xml, "chain", BaseType::Fixed);
    const KdlRobot kdl = urdfTextToKdl(xml, "chain");
    const Eigen::VectorXd q = test::randomConfiguration(rng, model.nq());
    // KDL numbers the joints in its own tree order: map by name.
    KDL::JntArray q_kdl(kdl.tree.getNrOfJoints());
    std::vector<int> kdl_to_walk(kdl.tree.getNrOfJoints());
    for (const auto& [name, element] : kdl.tree.getSegments()) {
      const KDL::Joint& joint = GetTreeElementSegment(element).getJoint();
      if (joint.getType() != KDL::Joint::None) {
        const auto qnr = GetTreeElementQNr(element);
        kdl_to_walk[qnr] = model.jointIndex(joint.getName());
        q_kdl(qnr) = q(kdl_to_walk[qnr]);
      }
    }
    ASSERT_EQ(static_cast<int>(kdl.tree.getNrOfJoints()), model.nq());
    RobotData data(model);
    forwardKinematics(model, data, Eigen::Isometry3d::Identity(), q);
    KDL::TreeFkSolverPos_recursive fk(kdl.tree);
    KDL::TreeJntToJacSolver jac_solver(kdl.tree);
    Matrix6X J(6, model.nv());
    for (int f = 1; f < static_cast<int>(model.frames().size()); ++f) {
      const std::string& name = model.frames()[static_cast<std::size_t>(f)].name;
      KDL::Frame frame;
      ASSERT_GE(fk.JntToCart(q_kdl, frame, name), 0);
      const Eigen::Isometry3d pose = framePose(model, data, f);
      for (int r = 0; r < 3; ++r) {
        EXPECT_NEAR(pose.translation()(r), frame.p(r), 1e-12);
        for (int cidx = 0; cidx < 3; ++cidx) EXPECT_NEAR(pose.linear()(r, cidx), frame.M(r, cidx), 1e-12);
      }
      KDL::Jacobian jk(kdl.tree.getNrOfJoints());
      ASSERT_GE(jac_solver.JntToJac(q_kdl, jk, name), 0);
      frameJacobian(model, data, f, J);
      for (unsigned c = 0; c < jk.columns(); ++c) {
        for (int r = 0; r < 6; ++r) EXPECT_NEAR(J(r, kdl_to_walk[c]), jk(r, c), 1e-12) << name;
      }
    }
    // Chain dynamics: mass matrix and gravity torques.
    KDL::Chain chain;
    ASSERT_TRUE(kdl.tree.getChain("link0", "link7", chain));
    KDL::ChainDynParam dyn(chain, KDL::Vector(0, 0, -9.81));
    KDL::JntArray q_chain(chain.getNrOfJoints());
    std::vector<int> chain_to_walk;
    for (const auto& segment : chain.segments) {
      if (segment.getJoint().getType() != KDL::Joint::None) {
        chain_to_walk.push_back(model.jointIndex(segment.getJoint().getName()));
        q_chain(static_cast<unsigned>(chain_to_walk.size() - 1)) = q(chain_to_walk.back());
      }
    }
    KDL::JntSpaceInertiaMatrix H(chain.getNrOfJoints());
    KDL::JntArray G(chain.getNrOfJoints());
    ASSERT_GE(dyn.JntToMass(q_chain, H), 0);
    ASSERT_GE(dyn.JntToGravity(q_chain, G), 0);
    Eigen::MatrixXd M(model.nv(), model.nv());
    Eigen::VectorXd g(model.nv());
    massMatrix(model, data, M);
    gravityTorques(model, data, g);
    for (std::size_t r = 0; r < chain_to_walk.size(); ++r) {
      EXPECT_NEAR(g(chain_to_walk[r]), G(static_cast<unsigned>(r)), 1e-9);
      for (std::size_t c = 0; c < chain_to_walk.size(); ++c) {
        EXPECT_NEAR(M(chain_to_walk[r], chain_to_walk[c]), H(static_cast<unsigned>(r), static_cast<unsigned>(c)), 1e-9);
      }
    }
  }
}

TEST(RobotModel, LegsAndJointOrderOfShippedRobots) {
  const auto biped = RobotModel::fromUrdfFile(dataPath("models/robots/biped.urdf"));
  ASSERT_EQ(biped.legs().size(), 2u);
  for (const auto& leg : biped.legs()) EXPECT_EQ(leg.joints.size(), 6u);
  EXPECT_EQ(biped.legs()[0].joints.front(), 0);  // right leg first
  EXPECT_EQ(biped.legs()[1].joints.front(), 6);
  const auto quad = RobotModel::fromUrdfFile(dataPath("models/robots/quadruped.urdf"));
  ASSERT_EQ(quad.legs().size(), 4u);
  for (std::size_t leg = 0; leg < 4; ++leg) {
    EXPECT_EQ(quad.legs()[leg].joints.size(), 3u);
    EXPECT_EQ(quad.legs()[leg].joints.front(), static_cast<int>(3 * leg));
  }
  // FR, FL, HR, HL: front legs have x > 0, right legs y < 0.
  RobotData data(quad);
  forwardKinematics(quad, data, Eigen::Isometry3d::Identity(), Eigen::VectorXd::Zero(12));
  const double sx[] = {1, 1, -1, -1}, sy[] = {-1, 1, -1, 1};
  for (std::size_t leg = 0; leg < 4; ++leg) {
    const Eigen::Vector3d p = framePose(quad, data, quad.legs()[leg].foot).translation();
    EXPECT_GT(sx[leg] * p.x(), 0.0);
    EXPECT_GT(sy[leg] * p.y(), 0.0);
  }
}

// Leg operational-space inertia: Lambda^-1 = J M_leg^-1 J^T, and M_leg is the leg block of M
// (computed by legMassMatrix from the leg's columns alone, checked against the whole M).
TEST(RobotModel, LegMassMatrixAndOperationalSpaceInertia) {
  std::mt19937 rng(9);
  for (const char* file : {"models/robots/biped.urdf", "models/robots/quadruped.urdf"}) {
    const auto model = RobotModel::fromUrdfFile(dataPath(file));
    RobotData data(model);
    forwardKinematics(model, data, test::randomPose(rng), test::randomConfiguration(rng, model.nq(), 0.8));
    Eigen::MatrixXd M(model.nv(), model.nv());
    massMatrix(model, data, M);
    Matrix6X J(6, model.nv());
    for (std::size_t leg = 0; leg < model.legs().size(); ++leg) {
      const auto& joints = model.legs()[leg].joints;
      const auto k = static_cast<Eigen::Index>(joints.size());
      Eigen::MatrixXd m_leg(k, k);
      legMassMatrix(model, data, static_cast<int>(leg), m_leg);
      frameJacobian(model, data, model.legs()[leg].foot, J);
      Eigen::MatrixXd j_leg(k == 6 ? 6 : 3, k);
      for (Eigen::Index c = 0; c < k; ++c) {
        // legMassMatrix sums the leg's own columns only: the same block to rounding.
        for (Eigen::Index r = 0; r < k; ++r) {
          EXPECT_NEAR(m_leg(r, c), M(6 + joints[r], 6 + joints[c]), 1e-12 * (1.0 + M.norm()));
        }
        j_leg.col(c) = J.col(6 + joints[static_cast<std::size_t>(c)]).head(j_leg.rows());
      }
      Eigen::MatrixXd lambda(j_leg.rows(), j_leg.rows());
      legOperationalSpaceInertia(model, data, static_cast<int>(leg), static_cast<int>(j_leg.rows()), lambda);
      const Eigen::MatrixXd product = lambda * (j_leg * m_leg.inverse() * j_leg.transpose());
      EXPECT_LT((product - Eigen::MatrixXd::Identity(j_leg.rows(), j_leg.rows())).norm(), 1e-8) << file;
      EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(lambda).eigenvalues().minCoeff(), 0.0);
    }
  }
}

// A single free body whose inertial frame is rotated and offset: the composite inertia about the
// CoM is R I R^T of the URDF values, independent of the converter's KDL round trip.
TEST(RobotModel, InertialFrameRotationAndOffset) {
  const std::string xml = R"(<robot name="one"><link name="b"><inertial>
      <origin xyz="0.1 -0.2 0.3" rpy="0.3 -0.4 0.5"/><mass value="2"/>
      <inertia ixx="0.5" ixy="0" ixz="0" iyy="0.3" iyz="0" izz="0.4"/></inertial></link></robot>)";
  const auto model = RobotModel::fromUrdfString(xml);
  RobotData data(model);
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  base.translation() << 1, 2, 3;
  forwardKinematics(model, data, base, Eigen::VectorXd::Zero(0));
  const Eigen::Matrix3d R_inertial = (Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()) *
                                      Eigen::AngleAxisd(-0.4, Eigen::Vector3d::UnitY()) *
                                      Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX())).toRotationMatrix();
  const Eigen::Matrix3d R = base.linear() * R_inertial;
  const Eigen::Matrix3d expected = R * Eigen::Vector3d(0.5, 0.3, 0.4).asDiagonal() * R.transpose();
  EXPECT_LT((compositeInertia(model, data) - expected).norm(), 1e-12);
  EXPECT_LT((centerOfMass(model, data) - base * Eigen::Vector3d(0.1, -0.2, 0.3)).norm(), 1e-12);
  EXPECT_DOUBLE_EQ(model.totalMass(), 2.0);
}

}  // namespace
}  // namespace walk
