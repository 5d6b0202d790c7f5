// SO(3) exponential and logarithm: round trips at random rotations, near the identity and near
// pi; agreement with Eigen's AngleAxis; the rotation error drives R onto R_d.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include <Eigen/Geometry>

#include "walk/core/math/skew.hpp"
#include "walk/core/math/so3.hpp"

namespace {

constexpr double kPi = std::numbers::pi;

Eigen::Vector3d randomUnit(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Vector3d v(n(rng), n(rng), n(rng));
  return v.normalized();
}

Eigen::Matrix3d randomRotation(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
  return q.normalized().toRotationMatrix();
}

double rotationDistance(const Eigen::Matrix3d& A, const Eigen::Matrix3d& B) {
  return (A - B).cwiseAbs().maxCoeff();
}

TEST(So3, ExpIsARotationAndMatchesAngleAxis) {
  std::mt19937 rng(10);
  std::uniform_real_distribution<double> angle(-3.0 * kPi, 3.0 * kPi);
  for (int k = 0; k < 200; ++k) {
    const Eigen::Vector3d n = randomUnit(rng);
    const double a = angle(rng);
    const Eigen::Matrix3d R = walk::so3Exp(a * n);
    EXPECT_LT((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 1e-14);
    EXPECT_NEAR(R.determinant(), 1.0, 1e-14);
    EXPECT_LT(rotationDistance(R, Eigen::AngleAxisd(a, n).toRotationMatrix()), 1e-14);
  }
}

TEST(So3, ExpDerivativeAtZeroIsTheHatMap) {
  // d/dt exp(t w) at t = 0 equals [w]x (central difference)
  std::mt19937 rng(11);
  const Eigen::Vector3d w = randomUnit(rng) * 1.3;
  const double h = 1e-6;
  const Eigen::Matrix3d d = (walk::so3Exp(h * w) - walk::so3Exp(-h * w)) / (2.0 * h);
  EXPECT_LT((d - walk::skew(w)).norm(), 1e-8);
}

TEST(So3, LogOfExpIsIdentityBelowPi) {
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> angle(0.0, kPi - 1e-6);
  for (int k = 0; k < 500; ++k) {
    const Eigen::Vector3d w = angle(rng) * randomUnit(rng);
    EXPECT_LT((walk::so3Log(walk::so3Exp(w)) - w).norm(), 1e-12) << w.transpose();
  }
}

TEST(So3, LogOfExpNearZero) {
  std::mt19937 rng(13);
  for (double a : {0.0, 1e-15, 1e-12, 1e-9, 1e-7, 1e-6, 1e-5, 1e-4, 1e-3}) {
    const Eigen::Vector3d w = a * randomUnit(rng);
    const Eigen::Vector3d back = walk::so3Log(walk::so3Exp(w));
    EXPECT_LT((back - w).norm(), 1e-15 + 1e-12 * a) << "angle " << a;
  }
}

TEST(So3, LogNearPiRecoversAngleAndAxisUpToSign) {
  std::mt19937 rng(14);
  for (double eps : {0.0, 1e-12, 1e-9, 1e-6, 1e-4}) {
    for (int k = 0; k < 50; ++k) {
      const Eigen::Vector3d n = randomUnit(rng);
      const double a = kPi - eps;
      const Eigen::Matrix3d R = Eigen::AngleAxisd(a, n).toRotationMatrix();
      const Eigen::Vector3d w = walk::so3Log(R);
      EXPECT_NEAR(w.norm(), a, 1e-7);
      // axis up to sign (both are logarithms at exactly pi; a near-pi rotation picks +n)
      const double align = std::abs(w.normalized().dot(n));
      EXPECT_NEAR(align, 1.0, 1e-10);
      EXPECT_LT(rotationDistance(walk::so3Exp(w), R), 1e-12);
    }
  }
}

TEST(So3, ExpOfLogIsIdentityAtRandomRotations) {
  std::mt19937 rng(15);
  for (int k = 0; k < 1000; ++k) {
    const Eigen::Matrix3d R = randomRotation(rng);
    const Eigen::Vector3d w = walk::so3Log(R);
    EXPECT_LE(w.norm(), kPi + 1e-12);
    EXPECT_LT(rotationDistance(walk::so3Exp(w), R), 1e-13);
  }
}

TEST(So3, ExpOfLogNearIdentity) {
  std::mt19937 rng(16);
  for (double a : {0.0, 1e-14, 1e-10, 1e-8, 1e-6, 1e-3}) {
    const Eigen::Matrix3d R = Eigen::AngleAxisd(a, randomUnit(rng)).toRotationMatrix();
    EXPECT_LT(rotationDistance(walk::so3Exp(walk::so3Log(R)), R), 1e-15);
    EXPECT_NEAR(walk::so3Log(R).norm(), a, 1e-15 + 1e-12 * a);
  }
}

TEST(So3, RotationErrorRotatesCurrentOntoDesired) {
  std::mt19937 rng(17);
  for (int k = 0; k < 200; ++k) {
    const Eigen::Matrix3d R = randomRotation(rng);
    const Eigen::Matrix3d Rd = randomRotation(rng);
    const Eigen::Vector3d e = walk::rotationError(Rd, R);
    EXPECT_LT(rotationDistance(walk::so3Exp(e) * R, Rd), 1e-12);
    EXPECT_LT(walk::rotationError(R, R).norm(), 1e-14);
  }
}

TEST(So3, RotationErrorIsTheAngularVelocityThatClosesTheGap) {
  // integrating R' = [K e]x R with e = log(R_d R^T) reaches R_d (e decays as exp(-K t))
  std::mt19937 rng(18);
  const Eigen::Matrix3d Rd = randomRotation(rng);
  Eigen::Matrix3d R = randomRotation(rng);
  const double K = 2.0, dt = 1e-3;
  const double e0 = walk::rotationError(Rd, R).norm();
  for (int i = 0; i < 2000; ++i) R = walk::so3Exp(K * dt * walk::rotationError(Rd, R)) * R;
  const double e1 = walk::rotationError(Rd, R).norm();
  EXPECT_NEAR(e1, e0 * std::exp(-K * 2.0), 1e-3 * e0);
}

TEST(So3, ProjectToSO3GivesNearestRotation) {
  std::mt19937 rng(19);
  std::uniform_real_distribution<double> u(-1e-3, 1e-3);
  for (int k = 0; k < 50; ++k) {
    const Eigen::Matrix3d R = randomRotation(rng);
    Eigen::Matrix3d M = R;
    for (int i = 0; i < 9; ++i) M(i) += u(rng);
    const Eigen::Matrix3d P = walk::projectToSO3(M);
    EXPECT_LT((P.transpose() * P - Eigen::Matrix3d::Identity()).norm(), 1e-14);
    EXPECT_NEAR(P.determinant(), 1.0, 1e-14);
    EXPECT_LE((P - M).norm(), (R - M).norm() + 1e-15);
  }
}

}  // namespace
