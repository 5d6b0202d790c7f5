// Properties of the hat / vee maps: skew(a) b = a x b, antisymmetry, vee inverts hat.
#include <gtest/gtest.h>

#include <random>

#include <Eigen/Geometry>

#include "walk/core/math/skew.hpp"

namespace {

Eigen::Vector3d randomVector(std::mt19937& rng, double scale = 2.0) {
  std::uniform_real_distribution<double> u(-scale, scale);
  return Eigen::Vector3d(u(rng), u(rng), u(rng));
}

TEST(Skew, ProductIsCrossProduct) {
  std::mt19937 rng(1);
  for (int k = 0; k < 200; ++k) {
    const Eigen::Vector3d a = randomVector(rng), b = randomVector(rng);
    EXPECT_LT((walk::skew(a) * b - a.cross(b)).norm(), 1e-14);
  }
}

TEST(Skew, IsAntisymmetricAndUnskewInvertsIt) {
  std::mt19937 rng(2);
  for (int k = 0; k < 100; ++k) {
    const Eigen::Vector3d a = randomVector(rng);
    const Eigen::Matrix3d S = walk::skew(a);
    EXPECT_LT((S + S.transpose()).norm(), 1e-15);
    EXPECT_LT((walk::unskew(S) - a).norm(), 1e-15);
  }
}

TEST(Skew, UnskewTakesTheAntisymmetricPart) {
  std::mt19937 rng(3);
  const Eigen::Vector3d a = randomVector(rng);
  Eigen::Matrix3d sym = Eigen::Matrix3d::Random();
  sym = (sym + sym.transpose()).eval();
  EXPECT_LT((walk::unskew(walk::skew(a) + sym) - a).norm(), 1e-14);
}

}  // namespace
