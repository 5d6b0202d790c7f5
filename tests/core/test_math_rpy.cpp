// Roll-pitch-yaw: R = Rz(yaw) Ry(pitch) Rx(roll) against Eigen's AngleAxis, round trips,
// gimbal lock, and the rpy-rate maps against finite differences of R(t).
#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include <Eigen/Geometry>

#include "walk/core/math/rpy.hpp"
#include "walk/core/math/skew.hpp"

namespace {

constexpr double kPi = std::numbers::pi;

Eigen::Vector3d randomRpy(std::mt19937& rng) {
  std::uniform_real_distribution<double> a(-kPi + 1e-6, kPi - 1e-6);
  std::uniform_real_distribution<double> p(-kPi / 2 + 1e-3, kPi / 2 - 1e-3);
  return Eigen::Vector3d(a(rng), p(rng), a(rng));
}

TEST(Rpy, MatchesZyxAngleAxisComposition) {
  std::mt19937 rng(20);
  for (int k = 0; k < 200; ++k) {
    const Eigen::Vector3d rpy = randomRpy(rng);
    const Eigen::Matrix3d ref = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                                 Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                                 Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                                    .toRotationMatrix();
    EXPECT_LT((walk::rpyToRotation(rpy) - ref).norm(), 1e-14);
  }
}

TEST(Rpy, RoundTripAwayFromGimbalLock) {
  std::mt19937 rng(21);
  for (int k = 0; k < 1000; ++k) {
    const Eigen::Vector3d rpy = randomRpy(rng);
    const Eigen::Vector3d back = walk::rotationToRpy(walk::rpyToRotation(rpy));
    EXPECT_LT((back - rpy).norm(), 1e-10) << rpy.transpose();
  }
}

TEST(Rpy, RotationRoundTripIncludingGimbalLock) {
  std::mt19937 rng(22);
  std::uniform_real_distribution<double> a(-kPi, kPi);
  for (double pitch : {kPi / 2, -kPi / 2, kPi / 2 - 1e-12, 0.3}) {
    for (int k = 0; k < 50; ++k) {
      const Eigen::Vector3d rpy(a(rng), pitch, a(rng));
      const Eigen::Matrix3d R = walk::rpyToRotation(rpy);
      const Eigen::Vector3d back = walk::rotationToRpy(R);
      EXPECT_TRUE(back.allFinite());
      EXPECT_LE(std::abs(back.y()), kPi / 2 + 1e-15);
      EXPECT_LT((walk::rpyToRotation(back) - R).norm(), 1e-9);
    }
  }
}

// omega_world = vee(Rdot R^T), omega_body = vee(R^T Rdot), Rdot by central difference
void rateMapsAgainstFiniteDifferences(const Eigen::Vector3d& rpy, const Eigen::Vector3d& rate) {
  const double h = 1e-6;
  const Eigen::Matrix3d R = walk::rpyToRotation(rpy);
  const Eigen::Matrix3d Rdot =
      (walk::rpyToRotation(rpy + h * rate) - walk::rpyToRotation(rpy - h * rate)) / (2 * h);
  const Eigen::Vector3d w_world = walk::unskew(Rdot * R.transpose());
  const Eigen::Vector3d w_body = walk::unskew(R.transpose() * Rdot);
  EXPECT_LT((walk::rpyRateToWorldAngularVelocity(rpy) * rate - w_world).norm(), 1e-8);
  EXPECT_LT((walk::rpyRateToBodyAngularVelocity(rpy) * rate - w_body).norm(), 1e-8);
  // the maps invert each other where cos(pitch) != 0
  const auto Ew_inv = walk::worldAngularVelocityToRpyRate(rpy);
  const auto Eb_inv = walk::bodyAngularVelocityToRpyRate(rpy);
  ASSERT_TRUE(Ew_inv.has_value());
  ASSERT_TRUE(Eb_inv.has_value());
  EXPECT_LT((*Ew_inv * w_world - rate).norm(), 1e-7 * (1.0 + rate.norm()) / std::cos(rpy.y()));
  EXPECT_LT((*Eb_inv * w_body - rate).norm(), 1e-7 * (1.0 + rate.norm()) / std::cos(rpy.y()));
}

TEST(Rpy, RateMapsMatchFiniteDifferences) {
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> r(-2.0, 2.0);
  for (int k = 0; k < 200; ++k) {
    rateMapsAgainstFiniteDifferences(randomRpy(rng), Eigen::Vector3d(r(rng), r(rng), r(rng)));
  }
}

TEST(Rpy, InverseRateMapsAreExactInverses) {
  std::mt19937 rng(24);
  for (int k = 0; k < 200; ++k) {
    const Eigen::Vector3d rpy = randomRpy(rng);
    const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
    const double scale = 1.0 / std::cos(rpy.y());
    EXPECT_LT((*walk::worldAngularVelocityToRpyRate(rpy) * walk::rpyRateToWorldAngularVelocity(rpy) - I).norm(), 1e-13 * scale);
    EXPECT_LT((*walk::bodyAngularVelocityToRpyRate(rpy) * walk::rpyRateToBodyAngularVelocity(rpy) - I).norm(), 1e-13 * scale);
  }
}

TEST(Rpy, InverseRateMapsReportTheSingularity) {
  const Eigen::Vector3d lock(0.2, kPi / 2, -0.4);
  EXPECT_FALSE(walk::worldAngularVelocityToRpyRate(lock).has_value());
  EXPECT_FALSE(walk::bodyAngularVelocityToRpyRate(lock).has_value());
  const Eigen::Vector3d bad(0.0, std::nan(""), 0.0);
  EXPECT_FALSE(walk::worldAngularVelocityToRpyRate(bad).has_value());
  EXPECT_FALSE(walk::bodyAngularVelocityToRpyRate(bad).has_value());
}

}  // namespace
