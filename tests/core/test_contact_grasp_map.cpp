// Grasp map: G f reproduces the net force and the moment sum (p_i - p_ref) x f_i computed
// directly; the surface-contact map moves a wrench between reference points consistently.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include <Eigen/Geometry>

#include "walk/core/contact/grasp_map.hpp"

namespace {

Eigen::Matrix3d randomRotation(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
}

Eigen::Vector3d randomVector(std::mt19937& rng, double s) {
  std::uniform_real_distribution<double> u(-s, s);
  return Eigen::Vector3d(u(rng), u(rng), u(rng));
}

TEST(GraspMap, ReproducesNetForceAndMomentAboutReference) {
  std::mt19937 rng(50);
  for (int trial = 0; trial < 50; ++trial) {
    const int k = 1 + trial % 6;
    std::vector<walk::ContactPoint> contacts(static_cast<std::size_t>(k));
    Eigen::VectorXd f_local(3 * k);
    const Eigen::Vector3d p_ref = randomVector(rng, 1.0);
    Eigen::Vector3d force = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
    for (int i = 0; i < k; ++i) {
      auto& c = contacts[static_cast<std::size_t>(i)];
      c.position = randomVector(rng, 1.0);
      c.orientation = randomRotation(rng);
      const Eigen::Vector3d fi = randomVector(rng, 50.0);
      f_local.segment<3>(3 * i) = fi;
      const Eigen::Vector3d fw = c.orientation * fi;
      force += fw;
      moment += (c.position - p_ref).cross(fw);
    }
    Eigen::MatrixXd G(6, 3 * k);
    ASSERT_TRUE(walk::graspMatrix(contacts, p_ref, G));
    const walk::Vector6d w = G * f_local;
    EXPECT_LT((w.head<3>() - force).norm(), 1e-11);
    EXPECT_LT((w.tail<3>() - moment).norm(), 1e-11);
    // column blocks are the per-contact maps
    for (int i = 0; i < k; ++i) {
      EXPECT_LT((G.middleCols<3>(3 * i) - walk::graspMap(contacts[std::size_t(i)], p_ref)).norm(), 1e-15);
    }
    // world-axes variant with world forces gives the same wrench
    Eigen::VectorXd f_world(3 * k);
    for (int i = 0; i < k; ++i) {
      f_world.segment<3>(3 * i) = contacts[std::size_t(i)].orientation * f_local.segment<3>(3 * i);
    }
    ASSERT_TRUE(walk::graspMatrix(contacts, p_ref, G, /*world_axes=*/true));
    EXPECT_LT((G * f_world - w).norm(), 1e-11);
  }
}

TEST(GraspMap, RejectsWrongSize) {
  std::vector<walk::ContactPoint> contacts(2);
  Eigen::MatrixXd G = Eigen::MatrixXd::Constant(6, 5, 3.0);
  EXPECT_FALSE(walk::graspMatrix(contacts, Eigen::Vector3d::Zero(), G));
  EXPECT_EQ(G(0, 0), 3.0);
}

TEST(GraspMap, SurfaceWrenchMapMovesTheMomentReference) {
  std::mt19937 rng(51);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Vector3d p = randomVector(rng, 1.0), p_ref = randomVector(rng, 1.0);
    const Eigen::Matrix3d R = randomRotation(rng);
    walk::Vector6d w_local;
    w_local << randomVector(rng, 50.0), randomVector(rng, 5.0);
    const walk::Vector6d w = walk::wrenchGraspMap(p, R, p_ref) * w_local;
    const Eigen::Vector3d f = R * w_local.head<3>();
    const Eigen::Vector3d tau = R * w_local.tail<3>() + (p - p_ref).cross(f);
    EXPECT_LT((w.head<3>() - f).norm(), 1e-12);
    EXPECT_LT((w.tail<3>() - tau).norm(), 1e-12);
    // a pure force at p is the point-contact map
    walk::Vector6d w_force;
    w_force << w_local.head<3>(), Eigen::Vector3d::Zero();
    EXPECT_LT((walk::wrenchGraspMap(p, R, p_ref) * w_force -
               walk::graspMap(p, R, p_ref) * w_local.head<3>()).norm(), 1e-12);
  }
}

}  // namespace
