// Cart-table model: exact discretisation and the ZMP output.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <unsupported/Eigen/MatrixFunctions>

#include "walk/core/error.hpp"
#include "walk/models/cart_table.hpp"

namespace {

// The discrete (A, B) equal the blocks of exp([Ac Bc; 0 0] T) (Eigen's matrix exponential).
TEST(CartTable, DiscretisationMatchesMatrixExponential) {
  for (double t : {0.001, 0.005, 0.02, 0.1}) {
    walk::CartTableConfig config;
    config.sample_period = t;
    const walk::CartTableModel model(config);
    Eigen::Matrix4d block = Eigen::Matrix4d::Zero();
    block(0, 1) = 1.0;
    block(1, 2) = 1.0;
    block(2, 3) = 1.0;  // input column: d/dt xdd = u
    const Eigen::Matrix4d e = (block * t).exp();
    EXPECT_LT((model.A() - e.topLeftCorner<3, 3>()).cwiseAbs().maxCoeff(), 1e-14) << t;
    EXPECT_LT((model.B() - e.topRightCorner<3, 1>()).cwiseAbs().maxCoeff(), 1e-14) << t;
  }
}

// A state moving on the LIPM solution about a fixed ZMP p (xdd = w^2 (x - p)) has output p.
TEST(CartTable, ZmpOfLipmStateIsTheFixedPoint) {
  walk::CartTableConfig config;
  config.com_height = 0.814;
  const walk::CartTableModel model(config);
  const double w = model.naturalFrequency();
  EXPECT_NEAR(w * w, 9.81 / 0.814, 1e-12);
  const double p = 0.37;
  for (double t : {0.0, 0.3, 1.1}) {
    const double x = p + 0.02 * std::cosh(w * t) + 0.01 * std::sinh(w * t);
    const double xd = w * (0.02 * std::sinh(w * t) + 0.01 * std::cosh(w * t));
    const double xdd = w * w * (x - p);
    EXPECT_NEAR(model.zmp(Eigen::Vector3d(x, xd, xdd)), p, 1e-12);
  }
}

// Constant jerk over n samples reproduces the closed-form cubic at t = n T.
TEST(CartTable, ConstantJerkGivesTheCubic) {
  const walk::CartTableModel model;
  const double u = 1.7;
  Eigen::Vector3d s(0.1, -0.2, 0.3);
  const Eigen::Vector3d s0 = s;
  const int n = 200;
  for (int k = 0; k < n; ++k) s = model.next(s, u);
  const double t = n * model.samplePeriod();
  EXPECT_NEAR(s(0), s0(0) + s0(1) * t + s0(2) * t * t / 2 + u * t * t * t / 6, 1e-12);
  EXPECT_NEAR(s(1), s0(1) + s0(2) * t + u * t * t / 2, 1e-12);
  EXPECT_NEAR(s(2), s0(2) + u * t, 1e-12);
}

TEST(CartTable, RejectsInvalidParameters) {
  walk::CartTableConfig config;
  config.com_height = -0.8;
  try {
    walk::CartTableModel model(config);
    FAIL() << "no error";
  } catch (const walk::Error& e) {
    EXPECT_NE(std::string(e.what()).find("com_height"), std::string::npos) << e.what();
  }
  config = {};
  config.sample_period = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(walk::CartTableModel{config}, walk::Error);
  config = {};
  config.gravity = 0.0;
  EXPECT_THROW(walk::CartTableModel{config}, walk::Error);
}

}  // namespace
