// Matrix exponential and exact discretisation: against Eigen's unsupported MatrixFunctions
// (independent implementation), the Taylor series, a fine RK4 integration of the continuous
// system, the cart-table closed form, and no heap allocation in the hot call.
//
// The heap check: EIGEN_RUNTIME_NO_MALLOC makes Eigen call eigen_assert on every allocation
// while set_is_malloc_allowed(false); eigen_assert is compiled out in release builds, so this
// file routes it to a counter that the tests read (with a positive control).
#include <atomic>

namespace walk_test {
inline std::atomic<int> eigen_assert_failures{0};
inline void eigenAssertFailed() { ++eigen_assert_failures; }
}  // namespace walk_test
#define EIGEN_RUNTIME_NO_MALLOC
#define eigen_assert(x) ((x) ? static_cast<void>(0) : walk_test::eigenAssertFailed())
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <Eigen/Dense>
#include <unsupported/Eigen/MatrixFunctions>

#include "walk/core/math/discretization.hpp"
#include "walk/core/math/matrix_exponential.hpp"
#include "support/rk4.hpp"

namespace {

Eigen::MatrixXd randomMatrix(std::mt19937& rng, int rows, int cols, double scale) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::MatrixXd M(rows, cols);
  for (int i = 0; i < M.size(); ++i) M(i) = scale * u(rng);
  return M;
}

double relativeError(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).norm() / std::max(1.0, b.norm());
}

TEST(MatrixExponential, MatchesEigenMatrixFunctionsOverAllPadeDegrees) {
  std::mt19937 rng(30);
  // 1-norms from 1e-3 (degree 3) through 0.2, 0.8, 2 (degrees 5, 7, 9) to 40 (degree 13 with
  // scaling and squaring)
  for (double scale : {1e-4, 3e-2, 1.5e-1, 3.5e-1, 1.0, 3.0, 10.0}) {
    for (int n : {1, 2, 3, 6, 13, 25}) {
      const Eigen::MatrixXd M = randomMatrix(rng, n, n, scale / std::sqrt(double(n)));
      const Eigen::MatrixXd ref = M.exp();
      const Eigen::MatrixXd E = walk::matrixExponential(M);
      EXPECT_LT(relativeError(E, ref), 1e-12 * std::max(1.0, M.norm()))
          << "n " << n << " scale " << scale;
    }
  }
}

TEST(MatrixExponential, InverseIsExponentialOfNegative) {
  std::mt19937 rng(31);
  for (double scale : {0.01, 0.5, 2.0, 8.0}) {
    const Eigen::MatrixXd M = randomMatrix(rng, 8, 8, scale);
    const Eigen::MatrixXd E = walk::matrixExponential(M);
    const Eigen::MatrixXd Einv = walk::matrixExponential(Eigen::MatrixXd(-M));
    // forward error of the product is bounded by eps times the condition of the product
    EXPECT_LT((E * Einv - Eigen::MatrixXd::Identity(8, 8)).norm(), 1e-13 * E.norm() * Einv.norm())
        << "scale " << scale;
  }
}

TEST(MatrixExponential, RotationGeneratorGivesRotation) {
  // exp([0 -a; a 0]) = [cos a, -sin a; sin a, cos a]
  for (double a : {0.0, 1e-8, 0.3, 2.0, 31.0}) {
    Eigen::Matrix2d M;
    M << 0.0, -a, a, 0.0;
    walk::MatrixExponentialWorkspace<Eigen::Matrix2d> ws;
    Eigen::Matrix2d E;
    ASSERT_TRUE(walk::matrixExponential(M, E, ws));
    Eigen::Matrix2d ref;
    ref << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
    EXPECT_LT((E - ref).norm(), 1e-13 * std::max(1.0, a));
  }
}

TEST(MatrixExponential, RejectsNonFiniteAndBadSizes) {
  Eigen::MatrixXd M = Eigen::MatrixXd::Identity(3, 3);
  M(1, 2) = std::nan("");
  walk::MatrixExponentialWorkspace<Eigen::MatrixXd> ws(3);
  Eigen::MatrixXd E = Eigen::MatrixXd::Constant(3, 3, 7.0);
  EXPECT_FALSE(walk::matrixExponential(M, E, ws));
  EXPECT_EQ(E(0, 0), 7.0);
  Eigen::MatrixXd M4 = Eigen::MatrixXd::Identity(4, 4);
  EXPECT_FALSE(walk::matrixExponential(M4, E, ws));
}

// x' = A x + B u with u constant: one fine RK4 run over [0, T]
Eigen::VectorXd integrateRk4(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                             const Eigen::VectorXd& x0, const Eigen::VectorXd& u, double T,
                             int steps) {
  auto f = [&](const Eigen::VectorXd& y, double) -> Eigen::VectorXd { return A * y + B * u; };
  return walk::test::rk4(f, x0, 0.0, T, steps);
}

TEST(ExactDiscretization, MatchesFineRk4Integration) {
  std::mt19937 rng(32);
  for (int trial = 0; trial < 10; ++trial) {
    const int n = 2 + trial % 5, m = 1 + trial % 3;
    const Eigen::MatrixXd A = randomMatrix(rng, n, n, 1.5);
    const Eigen::MatrixXd B = randomMatrix(rng, n, m, 1.0);
    const Eigen::VectorXd x0 = randomMatrix(rng, n, 1, 1.0);
    const Eigen::VectorXd u = randomMatrix(rng, m, 1, 1.0);
    const double T = 0.05 + 0.1 * trial;
    Eigen::MatrixXd Ad(n, n), Bd(n, m);
    ASSERT_TRUE(walk::discretizeExact(A, B, T, Ad, Bd));
    const Eigen::VectorXd ref = integrateRk4(A, B, x0, u, T, 2000);
    EXPECT_LT((Ad * x0 + Bd * u - ref).norm(), 1e-10 * std::max(1.0, ref.norm()));
  }
}

TEST(ExactDiscretization, MatchesTaylorSeries) {
  // A_d = sum (A T)^k / k!,  B_d = sum A^k T^(k+1) / (k+1)! B, 40 terms for |A T| < 1
  std::mt19937 rng(33);
  const int n = 6, m = 3;
  const Eigen::MatrixXd A = randomMatrix(rng, n, n, 1.0);
  const Eigen::MatrixXd B = randomMatrix(rng, n, m, 1.0);
  const double T = 0.1;
  Eigen::MatrixXd Ad_ref = Eigen::MatrixXd::Zero(n, n), S = Eigen::MatrixXd::Zero(n, n);
  Eigen::MatrixXd term = Eigen::MatrixXd::Identity(n, n);  // (A T)^k / k!
  for (int k = 0; k < 40; ++k) {
    Ad_ref += term;
    S += term * T / (k + 1);  // A^k T^(k+1) / (k+1)!
    term = (term * A * T / (k + 1)).eval();
  }
  Eigen::MatrixXd Ad(n, n), Bd(n, m);
  walk::ExactDiscretizer<> d(n, m);
  ASSERT_TRUE(d.discretize(A, B, T, Ad, Bd));
  EXPECT_LT((Ad - Ad_ref).norm(), 1e-14 * Ad_ref.norm());
  EXPECT_LT((Bd - S * B).norm(), 1e-14 * std::max(1.0, (S * B).norm()));
}

TEST(ExactDiscretization, StructuredExponentialMatchesBlockExponentialInAllRegimes) {
  // the structured computation against Eigen's expm of the full block [A B; 0 0] T, with 1-norms
  // from 1e-3 (Pade degree 3) to about 100 (degree 13 with several squarings), including blocks
  // where B dominates the norm
  std::mt19937 rng(36);
  for (double scale : {1e-3, 5e-2, 2e-1, 6e-1, 1.5, 4.0, 20.0}) {
    for (int trial = 0; trial < 6; ++trial) {
      const int n = 1 + 3 * trial, m = trial % 4;
      const double b_scale = (trial % 2 == 0) ? 1.0 : 10.0;
      const Eigen::MatrixXd A = randomMatrix(rng, n, n, 1.0 / std::sqrt(double(n)));
      const Eigen::MatrixXd B = randomMatrix(rng, n, m, b_scale);
      const double T = scale;
      Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n + m, n + m);
      M.topLeftCorner(n, n) = A * T;
      M.topRightCorner(n, m) = B * T;
      const Eigen::MatrixXd E = M.exp();
      walk::ExactDiscretizer<> d(n, m);
      Eigen::MatrixXd Ad(n, n), Bd(n, m);
      ASSERT_TRUE(d.discretize(A, B, T, Ad, Bd));
      EXPECT_LT(relativeError(Ad, E.topLeftCorner(n, n)), 1e-12 * std::max(1.0, M.norm()))
          << "n " << n << " m " << m << " T " << T;
      if (m > 0) {
        EXPECT_LT(relativeError(Bd, E.topRightCorner(n, m)), 1e-12 * std::max(1.0, M.norm()))
            << "n " << n << " m " << m << " T " << T;
      }
    }
  }
}

TEST(ExactDiscretization, CartTableClosedForm) {
  // triple integrator (cart-table, input jerk): A_d = [1 T T^2/2; 0 1 T; 0 0 1],
  // B_d = [T^3/6; T^2/2; T] (seed 001)
  Eigen::Matrix3d A;
  A << 0, 1, 0, 0, 0, 1, 0, 0, 0;
  const Eigen::Vector3d B(0, 0, 1);
  for (double T : {0.005, 0.03, 1.0}) {
    Eigen::Matrix3d Ad;
    Eigen::Vector3d Bd;
    ASSERT_TRUE((walk::discretizeExact<3, 1>(A, B, T, Ad, Bd)));
    Eigen::Matrix3d Ad_ref;
    Ad_ref << 1, T, T * T / 2, 0, 1, T, 0, 0, 1;
    EXPECT_LT((Ad - Ad_ref).norm(), 1e-15);
    EXPECT_LT((Bd - Eigen::Vector3d(T * T * T / 6, T * T / 2, T)).norm(), 1e-15);
  }
}

TEST(ExactDiscretization, FixedAndDynamicAgreeOnSrbSize) {
  // 13 states, 12 inputs (single rigid body with the gravity state, four feet)
  std::mt19937 rng(34);
  const Eigen::MatrixXd A = randomMatrix(rng, 13, 13, 0.5);
  const Eigen::MatrixXd B = randomMatrix(rng, 13, 12, 0.5);
  const Eigen::Matrix<double, 13, 13> Af = A;
  const Eigen::Matrix<double, 13, 12> Bf = B;
  walk::ExactDiscretizer<13, 12> fixed;
  Eigen::Matrix<double, 13, 13> Adf;
  Eigen::Matrix<double, 13, 12> Bdf;
  ASSERT_TRUE(fixed.discretize(Af, Bf, 0.03, Adf, Bdf));
  Eigen::MatrixXd Ad(13, 13), Bd(13, 12);
  ASSERT_TRUE(walk::discretizeExact(A, B, 0.03, Ad, Bd));
  EXPECT_LT((Adf - Ad).norm(), 1e-14);
  EXPECT_LT((Bdf - Bd).norm(), 1e-14);
  // and against the independent Eigen expm of the block matrix
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(25, 25);
  M.topLeftCorner(13, 13) = A * 0.03;
  M.topRightCorner(13, 12) = B * 0.03;
  const Eigen::MatrixXd E = M.exp();
  EXPECT_LT((E.topLeftCorner(13, 13) - Ad).norm(), 1e-13);
  EXPECT_LT((E.topRightCorner(13, 12) - Bd).norm(), 1e-13);
}

TEST(ExactDiscretization, DiscretizeAllocatesNothing) {
  std::mt19937 rng(35);
  const Eigen::MatrixXd A = randomMatrix(rng, 13, 13, 3.0);  // forces scaling and squaring
  const Eigen::MatrixXd B = randomMatrix(rng, 13, 12, 1.0);
  const Eigen::Matrix<double, 13, 13> Af = A;
  const Eigen::Matrix<double, 13, 12> Bf = B;
  walk::ExactDiscretizer<13, 12> fixed;
  walk::ExactDiscretizer<> dynamic(13, 12);
  Eigen::Matrix<double, 13, 13> Adf;
  Eigen::Matrix<double, 13, 12> Bdf;
  Eigen::MatrixXd Ad(13, 13), Bd(13, 12);
  // positive control: an allocation while forbidden is counted
  walk_test::eigen_assert_failures = 0;
  Eigen::internal::set_is_malloc_allowed(false);
  { Eigen::MatrixXd allocates(20, 20); allocates.setZero(); }
  Eigen::internal::set_is_malloc_allowed(true);
  ASSERT_GT(walk_test::eigen_assert_failures.load(), 0);

  walk_test::eigen_assert_failures = 0;
  Eigen::internal::set_is_malloc_allowed(false);
  const bool ok_fixed = fixed.discretize(Af, Bf, 0.5, Adf, Bdf);
  const bool ok_dynamic = dynamic.discretize(A, B, 0.5, Ad, Bd);
  Eigen::internal::set_is_malloc_allowed(true);
  EXPECT_EQ(walk_test::eigen_assert_failures.load(), 0);
  ASSERT_TRUE(ok_fixed);
  ASSERT_TRUE(ok_dynamic);
  EXPECT_LT((Adf - Ad).norm(), 1e-12 * Ad.norm());
  EXPECT_LT((Bdf - Bd).norm(), 1e-12 * Bd.norm());
}

TEST(ExactDiscretization, RejectsBadInput) {
  walk::ExactDiscretizer<> d(2, 1);
  Eigen::MatrixXd A = Eigen::MatrixXd::Identity(2, 2), B = Eigen::MatrixXd::Ones(2, 1);
  Eigen::MatrixXd Ad = Eigen::MatrixXd::Constant(2, 2, 5.0), Bd(2, 1);
  EXPECT_FALSE(d.discretize(A, B, -0.1, Ad, Bd));
  EXPECT_FALSE(d.discretize(A, B, std::nan(""), Ad, Bd));
  A(0, 1) = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(d.discretize(A, B, 0.1, Ad, Bd));
  Eigen::MatrixXd B2 = Eigen::MatrixXd::Ones(2, 2);
  EXPECT_FALSE(d.discretize(Eigen::MatrixXd::Identity(2, 2), B2, 0.1, Ad, Bd));
  EXPECT_EQ(Ad(0, 0), 5.0);
  // T = 0 gives A_d = I, B_d = 0
  ASSERT_TRUE(d.discretize(Eigen::MatrixXd::Identity(2, 2), B, 0.0, Ad, Bd));
  EXPECT_LT((Ad - Eigen::MatrixXd::Identity(2, 2)).norm(), 1e-15);
  EXPECT_LT(Bd.norm(), 1e-15);
}

}  // namespace
