// ZMP / CoP: from a F/T sensor it recovers the ground point of a known force after the wrench
// is moved to the sensor; the horizontal moment about it vanishes; the multi-foot ZMP is the
// resultant CoP; the momentum-rate ZMP equals the ZMP of the contact forces that cause the
// motion; degenerate input gives nullopt.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Geometry>

#include "walk/core/contact/zmp.hpp"

namespace {

Eigen::Vector3d randomVector(std::mt19937& rng, double s) {
  std::uniform_real_distribution<double> u(-s, s);
  return Eigen::Vector3d(u(rng), u(rng), u(rng));
}

Eigen::Matrix3d randomRotation(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
}

// a ground-on-robot force f with f_z > 0
Eigen::Vector3d randomSupportForce(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  return Eigen::Vector3d(60 * u(rng), 60 * u(rng), 200 + 150 * u(rng));
}

TEST(Zmp, SensorRecoversTheGroundPointOfAKnownForce) {
  std::mt19937 rng(70);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 500; ++k) {
    const double ground = 0.3 * u(rng);
    // the force f acts at q on the ground, with only a vertical free moment there
    const Eigen::Vector3d q(u(rng), u(rng), ground);
    const Eigen::Vector3d f = randomSupportForce(rng);
    const Eigen::Vector3d tau_q(0, 0, 10 * u(rng));
    // sensor above the sole, moved wrench: tau_s = (q - p_s) x f + tau_q
    const Eigen::Vector3d p_s = q + Eigen::Vector3d(0.05 * u(rng), 0.05 * u(rng), 0.1 + 0.05 * u(rng));
    const Eigen::Vector3d tau_s = (q - p_s).cross(f) + tau_q;
    const auto p = walk::zmpFromForceTorqueSensor(p_s, f, tau_s, ground);
    ASSERT_TRUE(p.has_value());
    EXPECT_LT((*p - q).norm(), 1e-12);
    // same reading in sensor axes
    const Eigen::Matrix3d R_s = randomRotation(rng);
    const auto p2 = walk::zmpFromForceTorqueSensor(p_s, R_s, R_s.transpose() * f,
                                                   R_s.transpose() * tau_s, ground);
    ASSERT_TRUE(p2.has_value());
    EXPECT_LT((*p2 - q).norm(), 1e-12);
  }
}

TEST(Zmp, HorizontalMomentVanishesAtTheZmp) {
  std::mt19937 rng(71);
  for (int k = 0; k < 500; ++k) {
    const walk::ContactWrench w{randomVector(rng, 0.5), randomSupportForce(rng),
                                randomVector(rng, 20.0)};
    const double ground = -0.1;
    const auto p = walk::zmp(w, ground);
    ASSERT_TRUE(p.has_value());
    EXPECT_DOUBLE_EQ(p->z(), ground);
    const Eigen::Vector3d tau_p = (w.point - *p).cross(w.force) + w.torque;
    EXPECT_LT(tau_p.head<2>().norm(), 1e-10);
  }
}

TEST(Zmp, NoZmpWithoutPositiveNormalForceOrWithNonFiniteInput) {
  const Eigen::Vector3d p_s(0, 0, 0.1), tau(1, 2, 3);
  EXPECT_FALSE(walk::zmpFromForceTorqueSensor(p_s, Eigen::Vector3d(1, 1, 0), tau, 0.0));
  EXPECT_FALSE(walk::zmpFromForceTorqueSensor(p_s, Eigen::Vector3d(1, 1, -50), tau, 0.0));
  EXPECT_FALSE(walk::zmpFromForceTorqueSensor(p_s, Eigen::Vector3d(1, 1, 0.5), tau, 0.0, 1.0));
  EXPECT_TRUE(walk::zmpFromForceTorqueSensor(p_s, Eigen::Vector3d(1, 1, 1.5), tau, 0.0, 1.0));
  const double nan = std::nan("");
  EXPECT_FALSE(walk::zmpFromForceTorqueSensor(p_s, Eigen::Vector3d(1, nan, 100), tau, 0.0));
  EXPECT_FALSE(walk::zmpFromForceTorqueSensor(p_s, Eigen::Vector3d(1, 1, 100), tau, nan));
  EXPECT_FALSE(walk::zmpFromForceTorqueSensor(p_s, Eigen::Vector3d(1, 1, nan), tau, 0.0));
  EXPECT_FALSE(walk::combinedZmp({}, 0.0));
}

TEST(Zmp, MultiFootZmpIsTheResultantCop) {
  std::mt19937 rng(72);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const int k = 1 + trial % 4;
    const double ground = 0.05 * u(rng);
    std::vector<walk::ContactWrench> feet(static_cast<std::size_t>(k));
    std::vector<Eigen::Vector3d> cops;
    std::vector<double> fz;
    Eigen::Vector3d F = Eigen::Vector3d::Zero(), tau_O = Eigen::Vector3d::Zero();
    for (auto& w : feet) {
      w.point = Eigen::Vector3d(u(rng), u(rng), ground + 0.1);
      w.force = randomSupportForce(rng);
      w.torque = randomVector(rng, 10.0);
      F += w.force;
      tau_O += w.point.cross(w.force) + w.torque;  // about the world origin
      const auto c = walk::zmp(w, ground);
      ASSERT_TRUE(c.has_value());
      cops.push_back(*c);
      fz.push_back(w.force.z());
    }
    const auto p = walk::combinedZmp(feet, ground);
    ASSERT_TRUE(p.has_value());
    // the summed wrench has no horizontal moment about p
    const Eigen::Vector3d tau_p = tau_O - p->cross(F);
    EXPECT_LT(tau_p.head<2>().norm(), 1e-9 * F.norm());
    // and p is the force-weighted mean of the per-foot CoPs (same plane)
    const auto q = walk::weightedCop(cops, fz);
    ASSERT_TRUE(q.has_value());
    EXPECT_LT((*p - *q).norm(), 1e-12);
  }
}

TEST(Zmp, WeightedCopSkipsUnloadedFeetAndChecksSizes) {
  const std::vector<Eigen::Vector3d> cops{{0, 0, 0}, {1, 0, 0}, {5, 5, 0}};
  const std::vector<double> fz{100, 300, -20};
  const auto p = walk::weightedCop(cops, fz);
  ASSERT_TRUE(p.has_value());
  EXPECT_LT((*p - Eigen::Vector3d(0.75, 0, 0)).norm(), 1e-15);
  EXPECT_FALSE(walk::weightedCop(cops, std::vector<double>{1, 2}));
  EXPECT_FALSE(walk::weightedCop(cops, std::vector<double>{0, 0, -1}));
}

TEST(Zmp, MomentumRateZmpEqualsTheZmpOfTheContactForces) {
  // contact forces f_i at ground points q_i accelerate a body of mass M at CoM c:
  // M cdd = sum f_i - M g e_z, Ldot = sum (q_i - c) x f_i (Newton-Euler about the CoM)
  std::mt19937 rng(73);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double g = 9.81, M = 42.0;
  for (int trial = 0; trial < 200; ++trial) {
    const double ground = 0.02 * u(rng);
    const Eigen::Vector3d c(0.1 * u(rng), 0.1 * u(rng), 0.8 + 0.1 * u(rng));
    std::vector<walk::ContactWrench> contacts(4);
    Eigen::Vector3d F = Eigen::Vector3d::Zero(), Ldot = Eigen::Vector3d::Zero();
    for (auto& w : contacts) {
      w.point = Eigen::Vector3d(0.2 * u(rng), 0.2 * u(rng), ground);
      w.force = randomSupportForce(rng) * 0.3;
      F += w.force;
      Ldot += (w.point - c).cross(w.force);
    }
    const Eigen::Vector3d cdd = F / M - Eigen::Vector3d(0, 0, g);
    const auto p = walk::zmpFromMomentumRates(M, c, cdd, Ldot, ground, g);
    const auto ref = walk::combinedZmp(contacts, ground);
    ASSERT_TRUE(p.has_value());
    ASSERT_TRUE(ref.has_value());
    EXPECT_LT((*p - *ref).norm(), 1e-12);
  }
}

TEST(Zmp, PointMassZmpClosedForm) {
  // Ldot = 0: p = c - (c_z - p_z) cdd_xy / (g + cdd_z) (seed 001, mass-concentrated model)
  const Eigen::Vector3d c(0.05, -0.02, 0.814), cdd(1.2, -0.4, 0.7);
  const double g = 9.81;
  const auto p = walk::zmpFromMomentumRates(40.0, c, cdd, Eigen::Vector3d::Zero(), 0.0, g);
  ASSERT_TRUE(p.has_value());
  EXPECT_NEAR(p->x(), c.x() - c.z() * cdd.x() / (g + cdd.z()), 1e-15);
  EXPECT_NEAR(p->y(), c.y() - c.z() * cdd.y() / (g + cdd.z()), 1e-15);
  // falling freely: no ZMP
  EXPECT_FALSE(walk::zmpFromMomentumRates(40.0, c, Eigen::Vector3d(0, 0, -g), Eigen::Vector3d::Zero(), 0.0, g));
}

}  // namespace
