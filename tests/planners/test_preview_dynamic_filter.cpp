// Dynamic filter: the multibody ZMP of IK-ed motions (static and rigid-motion closed forms) and
// the reduction of the peak multibody ZMP error on the default plan with the shipped biped.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "walk/core/error.hpp"
#include "walk/core/robot/kinematics.hpp"
#include "walk/core/robot/robot_model.hpp"
#include "walk/models/robots.hpp"
#include "walk/planners/dynamic_filter.hpp"
#include "walk/planners/footstep_plan.hpp"
#include "walk/planners/walking_pattern.hpp"

namespace {

const walk::RobotModel& biped() {
  static const walk::RobotModel model =
      walk::RobotModel::fromUrdfFile(walk::robots::bipedUrdfPath());
  return model;
}

// Standing still, the multibody ZMP is the ground projection of the CoM.
TEST(MultibodyZmp, StaticPoseGivesTheCoMProjection) {
  const walk::RobotModel& model = biped();
  const int n = 7;
  Eigen::MatrixXd q(model.nq(), n);
  Eigen::VectorXd pose = walk::robots::bipedNominalStance();
  pose(2) += 0.2;  // an asymmetric posture
  pose(9) -= 0.1;
  for (int k = 0; k < n; ++k) q.col(k) = pose;
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translation() = Eigen::Vector3d(0.3, -0.2, 0.9);
  base.linear() = Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const std::vector<Eigen::Isometry3d> bases(n, base);
  walk::MultibodyZmp mb(model, 0.005);
  Eigen::Matrix2Xd zmp(2, n);
  mb.compute(bases, q, zmp);
  walk::RobotData data(model);
  walk::forwardKinematics(model, data, base, pose);
  const Eigen::Vector3d com = walk::centerOfMass(model, data);
  for (int k = 0; k < n; ++k) EXPECT_LT((zmp.col(k) - com.head<2>()).norm(), 1e-12) << k;
  EXPECT_LT(mb.linearMomentum().norm() + mb.angularMomentum().norm(), 1e-12);
}

// A rigid translation of the whole robot along a CoM path c(t) at constant height is a cart
// table: p = c - (c_z / g) cdd, exactly when cdd is the same difference of differences
// (c(k+2) - 2 c(k) + c(k-2)) / (2T)^2 the momentum rates use, and to O(T^2) with the exact cdd.
TEST(MultibodyZmp, RigidTranslationIsTheCartTable) {
  const walk::RobotModel& model = biped();
  walk::WalkingPatternGenerator generator(walk::defaultFootstepPlan());
  generator.generateCom();
  const walk::WalkingPattern& p = generator.pattern();
  const Eigen::Index n = 600;
  const Eigen::Index offset = 300;  // the first weight transfers
  Eigen::MatrixXd q(model.nq(), n);
  for (Eigen::Index k = 0; k < n; ++k) q.col(k) = walk::robots::bipedNominalStance();
  walk::RobotData data(model);
  walk::forwardKinematics(model, data, Eigen::Isometry3d::Identity(), q.col(0));
  const Eigen::Vector3d com_in_base = walk::centerOfMass(model, data);
  std::vector<Eigen::Isometry3d> bases(static_cast<std::size_t>(n), Eigen::Isometry3d::Identity());
  const double height = 0.8;
  for (Eigen::Index k = 0; k < n; ++k) {
    Eigen::Vector3d c(p.com_position(0, offset + k), p.com_position(1, offset + k), height);
    bases[static_cast<std::size_t>(k)].translation() = c - com_in_base;
  }
  walk::MultibodyZmp mb(model, 0.005);
  Eigen::Matrix2Xd zmp(2, n);
  mb.compute(bases, q, zmp);
  double worst = 0.0, worst_exact = 0.0;
  const double t = 0.005;
  for (Eigen::Index k = 2; k + 2 < n; ++k) {
    const Eigen::Index j = offset + k;
    const Eigen::Vector2d cdd =
        (p.com_position.col(j + 2) - 2 * p.com_position.col(j) + p.com_position.col(j - 2))
            .head<2>() /
        (4 * t * t);
    const Eigen::Vector2d cart = p.com_position.col(j).head<2>() - (height / 9.81) * cdd;
    worst = std::max(worst, (zmp.col(k) - cart).norm());
    const Eigen::Vector2d exact =
        p.com_position.col(j).head<2>() - (height / 9.81) * p.com_acceleration.col(j).head<2>();
    worst_exact = std::max(worst_exact, (zmp.col(k) - exact).norm());
  }
  EXPECT_LT(worst, 1e-9);
  // With the exact acceleration: (2T)^2/12 |d^2 cdd/dt^2| z_c/g, about 1 mm for this jerk.
  EXPECT_LT(worst_exact, 2e-3);
}

// On the default plan the filter lowers the peak (and rms) multibody ZMP error.
TEST(DynamicFilter, LowersThePeakMultibodyZmpErrorOnTheDefaultPlan) {
  const walk::RobotModel& model = biped();
  const walk::FootstepPlan plan = walk::defaultFootstepPlan();
  walk::WalkingPatternGenerator generator(plan);
  generator.generate();
  walk::WalkingPattern pattern = generator.pattern();
  walk::DynamicFilter filter(model, walk::robots::bipedNominalStance(), plan.sample_period);
  Eigen::Matrix2Xd before, after;
  const walk::MultibodyZmpStatus status = filter.filter(generator, pattern, before, after);
  ASSERT_TRUE(status.ok) << "IK failed at sample " << status.failed_sample;
  EXPECT_LT(status.max_com_error, 1e-8);
  const double peak_before = walk::peakZmpError(before, pattern.zmp_reference);
  const double peak_after = walk::peakZmpError(after, pattern.zmp_reference);
  const double rms_before =
      std::sqrt((before - pattern.zmp_reference).colwise().squaredNorm().mean());
  const double rms_after =
      std::sqrt((after - pattern.zmp_reference).colwise().squaredNorm().mean());
  std::printf(
      "multibody ZMP error on the default plan: peak %.2f -> %.2f mm (-%.0f %%), "
      "rms %.2f -> %.2f mm\n",
      1e3 * peak_before, 1e3 * peak_after, 100 * (1 - peak_after / peak_before), 1e3 * rms_before,
      1e3 * rms_after);
  EXPECT_LT(peak_after, 0.5 * peak_before);
  EXPECT_LT(rms_after, 0.25 * rms_before);
  // The corrected pattern is still a cart-table pattern: p = x - (z_c / g) xdd.
  const double h = plan.com_height / plan.gravity;
  for (Eigen::Index k = 0; k < pattern.size(); ++k) {
    const Eigen::Vector2d zmp =
        pattern.com_position.col(k).head<2>() - h * pattern.com_acceleration.col(k).head<2>();
    ASSERT_LT((zmp - pattern.zmp.col(k)).norm(), 1e-9) << k;
  }
  // It ends at rest where it started from: the correction vanishes at the end.
  const Eigen::Index last = pattern.size() - 1;
  EXPECT_LT((pattern.com_position.col(last) - generator.pattern().com_position.col(last)).norm(),
            1e-3);
}

TEST(DynamicFilter, RejectsBadConfiguration) {
  walk::DynamicFilterConfig config;
  config.left_sole_frame = "l_foot_nonexistent";
  const Eigen::VectorXd stance = walk::robots::bipedNominalStance();
  EXPECT_THROW(walk::DynamicFilter filter(biped(), stance, 0.005, config), walk::Error);
  const Eigen::VectorXd wrong = Eigen::VectorXd::Zero(3);
  EXPECT_THROW(walk::DynamicFilter filter(biped(), wrong, 0.005), walk::Error);
}

}  // namespace
