// CMP: on the line of the ground reaction force through the CoM; equal to the ZMP without
// angular momentum change; the ZMP-CMP offset from the angular momentum rate; the seed's
// planar CMP model xdd = (g + zdd)/z (x - cmp).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <Eigen/Geometry>

#include "walk/core/contact/cmp.hpp"
#include "walk/core/contact/zmp.hpp"

namespace {

TEST(Cmp, LiesOnTheForceLineThroughTheCom) {
  std::mt19937 rng(80);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 300; ++k) {
    const Eigen::Vector3d c(0.2 * u(rng), 0.2 * u(rng), 0.8 + 0.1 * u(rng));
    const Eigen::Vector3d F(80 * u(rng), 80 * u(rng), 400 + 100 * u(rng));
    const double ground = 0.05 * u(rng);
    const auto p = walk::cmp(c, F, ground);
    ASSERT_TRUE(p.has_value());
    EXPECT_DOUBLE_EQ(p->z(), ground);
    EXPECT_LT((c - *p).cross(F).norm(), 1e-10 * F.norm());
  }
}

TEST(Cmp, KnownCase) {
  // CoM 0.8 m above the ground, F = (40, -20, 400) N: the line drops 0.8 m over
  // F_z = 400, so it moves -0.08 m in x and +0.04 m in y
  const auto p = walk::cmp(Eigen::Vector3d(0.1, 0.2, 0.8), Eigen::Vector3d(40, -20, 400), 0.0);
  ASSERT_TRUE(p.has_value());
  EXPECT_NEAR(p->x(), 0.02, 1e-15);
  EXPECT_NEAR(p->y(), 0.24, 1e-15);
  EXPECT_FALSE(walk::cmp(Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(1, 0, 0), 0.0));
  EXPECT_FALSE(walk::cmp(Eigen::Vector3d(0, 0, std::nan("")), Eigen::Vector3d(0, 0, 100), 0.0));
}

TEST(Cmp, EqualsZmpPlusAngularMomentumOffset) {
  std::mt19937 rng(81);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double M = 40.0, g = 9.81;
  for (int k = 0; k < 300; ++k) {
    const Eigen::Vector3d c(0.1 * u(rng), 0.1 * u(rng), 0.8);
    const Eigen::Vector3d cdd(2 * u(rng), 2 * u(rng), u(rng));
    const Eigen::Vector3d Ldot(5 * u(rng), 5 * u(rng), 5 * u(rng));
    const Eigen::Vector3d F = M * (cdd + Eigen::Vector3d(0, 0, g));
    const auto cmp = walk::cmp(c, F, 0.0);
    const auto zmp = walk::zmpFromMomentumRates(M, c, cdd, Ldot, 0.0, g);
    const auto zmp0 = walk::zmpFromMomentumRates(M, c, cdd, Eigen::Vector3d::Zero(), 0.0, g);
    ASSERT_TRUE(cmp && zmp && zmp0);
    EXPECT_LT((*cmp - *zmp0).norm(), 1e-14);  // no moment about the CoM: CMP = ZMP
    const auto from_zmp = walk::cmpFromZmp(*zmp, F.z(), Ldot);
    ASSERT_TRUE(from_zmp);
    EXPECT_LT((*from_zmp - *cmp).norm(), 1e-13);
  }
}

TEST(Cmp, SeedPlanarModelPivotsAboutTheCmp) {
  // xdd = (g + zdd)/z (x - p) + tau/(M z) with CMP = p - tau/F_z, F_z = M (g + zdd):
  // the same xdd is (g + zdd)/z (x - CMP)
  const double M = 40.0, g = 9.81, z = 0.8, zdd = 0.3, x = 0.05, p = 0.02, tau = 6.0;
  const double Fz = M * (g + zdd);
  const double xdd = (g + zdd) / z * (x - p) + tau / (M * z);
  // sagittal plane: tau = -Ldot_y, so Ldot = (0, -tau, 0)
  const auto c = walk::cmpFromZmp(Eigen::Vector3d(p, 0, 0), Fz, Eigen::Vector3d(0, -tau, 0));
  ASSERT_TRUE(c);
  EXPECT_NEAR(c->x(), p - tau / Fz, 1e-15);
  EXPECT_NEAR((g + zdd) / z * (x - c->x()), xdd, 1e-13);
  // and the force line through the CoM with F_x = M xdd meets the ground at the CMP
  const auto line = walk::cmp(Eigen::Vector3d(x, 0, z), Eigen::Vector3d(M * xdd, 0, Fz), 0.0);
  ASSERT_TRUE(line);
  EXPECT_NEAR(line->x(), c->x(), 1e-14);
}

}  // namespace
