// Foot admittance (runner/foot_admittance.hpp): the desired ZMP's distribution over two soles
// reproduces it (the force-weighted mean of the feet's desired CoPs is p_d) with every CoP in
// its sole, both by the QP and by projection; the ankle and force-difference offsets move in the
// directions that shift the measured CoP and load towards their targets; offsets stay bounded.
#include <gtest/gtest.h>

#include <array>

#include "walk/runner/foot_admittance.hpp"

namespace walk::runner {
namespace {

constexpr double kLength = 0.19, kWidth = 0.095, kWeight = 400.0;

struct TwoFeet {
  std::array<StabilizerFoot, kStabilizerMaxFeet> feet{};
  std::array<Eigen::Isometry3d, kStabilizerMaxFeet> soles{};
  std::array<Eigen::Vector2d, kStabilizerMaxFeet> size{};
  TwoFeet(double right_share = 0.5) {
    for (int i = 0; i < 2; ++i) {
      soles[i] = Eigen::Isometry3d::Identity();
      soles[i].translation() = Eigen::Vector3d(0.0, i == 0 ? -0.1 : 0.1, 0.0);
      size[i] = Eigen::Vector2d(kLength, kWidth);
      feet[i].in_contact = true;
      feet[i].wrench.point = soles[i].translation();
      feet[i].wrench.force = Eigen::Vector3d(0, 0, (i == 0 ? right_share : 1 - right_share) * kWeight);
    }
  }
};

Eigen::Vector2d distributedZmp(const FootAdmittance& a, const TwoFeet& f) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  double total = 0.0;
  for (int i = 0; i < 2; ++i) {
    sum += a.desiredForce(i) * (f.soles[i].translation().head<2>() + a.desiredCop(i));
    total += a.desiredForce(i);
  }
  EXPECT_NEAR(total, kWeight, 1e-6 * kWeight);
  return sum / total;
}

TEST(FootAdmittance, DistributionReproducesTheDesiredZmpWithCopsInTheSoles) {
  for (const bool qp : {true, false}) {
    FootAdmittanceConfig c;
    c.qp_distribution = qp;
    for (const Eigen::Vector2d p : {Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(0.05, 0.03),
                                    Eigen::Vector2d(-0.08, -0.12), Eigen::Vector2d(0.09, 0.14)}) {
      FootAdmittance a(c);
      TwoFeet f;
      a.update(p, f.feet, f.soles, f.size, 2, 1e-3);
      EXPECT_LT((distributedZmp(a, f) - p).norm(), 1e-4) << qp << " " << p.transpose();
      for (int i = 0; i < 2; ++i) {
        EXPECT_LE(std::abs(a.desiredCop(i).x()), 0.5 * kLength + 1e-9);
        EXPECT_LE(std::abs(a.desiredCop(i).y()), 0.5 * kWidth + 1e-9);
        EXPECT_GE(a.desiredForce(i), -1e-9);
      }
    }
  }
}

TEST(FootAdmittance, OffsetsMoveTowardsTheirTargets) {
  FootAdmittance a;
  TwoFeet f(0.7);  // the right foot carries more than the centred ZMP asks for
  // Both CoPs measured 2 cm behind and 1 cm right of the sole centres, the target in the middle.
  for (int i = 0; i < 2; ++i) {
    f.feet[i].wrench.torque = Eigen::Vector3d(f.feet[i].wrench.force.z() * -0.01,
                                              f.feet[i].wrench.force.z() * 0.02, 0.0);
  }
  for (int k = 0; k < 100; ++k) a.update(Eigen::Vector2d::Zero(), f.feet, f.soles, f.size, 2, 1e-3);
  for (int i = 0; i < 2; ++i) {
    const Eigen::Isometry3d t = a.apply(i, f.soles[i]);
    // Toe down (rotation about +y takes +x down) moves the CoP forward ...
    const Eigen::Vector3d toe = t.linear() * Eigen::Vector3d::UnitX();
    EXPECT_LT(toe.z(), 0.0) << i;
    // ... and the left edge down (rotation about -x) moves it left (+y).
    const Eigen::Vector3d left = t.linear() * Eigen::Vector3d::UnitY();
    EXPECT_LT(left.z(), 0.0) << i;
  }
  // The left foot needs more load: it is pushed down, the right one lifted.
  EXPECT_LT(a.apply(1, f.soles[1]).translation().z(), 0.0);
  EXPECT_GT(a.apply(0, f.soles[0]).translation().z(), 0.0);
}

TEST(FootAdmittance, OffsetsAreBoundedAndLeakBack) {
  FootAdmittanceConfig c;
  c.max_rotation = 0.05;
  c.max_height = 0.01;
  FootAdmittance a(c);
  TwoFeet f(1.0);
  f.feet[0].wrench.torque = Eigen::Vector3d(0.0, 0.3 * kWeight, 0.0);  // CoP far behind
  for (int k = 0; k < 20000; ++k) a.update(Eigen::Vector2d::Zero(), f.feet, f.soles, f.size, 2, 1e-3);
  const Eigen::AngleAxisd r(a.apply(0, Eigen::Isometry3d::Identity()).linear());
  EXPECT_LE(r.angle(), 0.05 * std::sqrt(2.0) + 1e-9);
  EXPECT_LE(std::abs(a.apply(0, Eigen::Isometry3d::Identity()).translation().z()), 0.005 + 1e-12);
  // Out of contact, the offsets decay with the leak time (1 s): after 5 s, below 1 %.
  for (auto& foot : f.feet) foot.in_contact = false;
  for (int k = 0; k < 5000; ++k) a.update(Eigen::Vector2d::Zero(), f.feet, f.soles, f.size, 2, 1e-3);
  EXPECT_LT(Eigen::AngleAxisd(a.apply(0, Eigen::Isometry3d::Identity()).linear()).angle(), 0.0005);
  EXPECT_LT(std::abs(a.apply(0, Eigen::Isometry3d::Identity()).translation().z()), 0.0001);
}

}  // namespace
}  // namespace walk::runner
