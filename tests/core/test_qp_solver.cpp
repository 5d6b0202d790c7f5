// Dense QP solvers: the Goldfarb-Idnani active-set backend against Ipopt and against the KKT
// conditions (an independent optimality certificate for a convex QP).
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <walk/core/error.hpp>
#include <walk/core/qp/qp_solver.hpp>

#include "core/test_qp_random.hpp"

namespace walk {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// KKT conditions recomputed from the problem data, independent of the solver's own report:
/// stationarity H x + g + C'y_c + y_b = 0, primal feasibility, multiplier signs (y > 0 only at
/// an upper side, y < 0 only at a lower side) and complementarity |y| * distance-to-side = 0.
struct KktCheck {
  double stationarity = 0, primal = 0, sign = 0, complementarity = 0;
};

KktCheck checkKkt(const QpProblemRef& p, const QpResult& r) {
  KktCheck k;
  const Eigen::VectorXd& x = r.x;
  Eigen::VectorXd grad = p.H * x + p.g + r.y_bounds;
  if (p.C.rows() > 0) grad += p.C.transpose() * r.y_constraints;
  k.stationarity = grad.cwiseAbs().maxCoeff();
  auto side = [&](double v, double lo, double hi, double y) {
    k.primal = std::max({k.primal, lo - v, v - hi});
    if (lo == hi) return;  // equality: any sign
    if (y > 0) {
      k.complementarity = std::max(k.complementarity, y * std::abs(hi - v));
    } else if (y < 0) {
      k.complementarity = std::max(k.complementarity, -y * std::abs(v - lo));
    }
    if (y > 0 && hi == kInf) k.sign = std::max(k.sign, y);
    if (y < 0 && lo == -kInf) k.sign = std::max(k.sign, -y);
  };
  if (p.C.rows() > 0) {
    const Eigen::VectorXd cx = p.C * x;
    for (Eigen::Index j = 0; j < cx.size(); ++j) side(cx[j], p.lb[j], p.ub[j], r.y_constraints[j]);
  }
  for (Eigen::Index i = 0; i < x.size(); ++i) side(x[i], p.lx[i], p.ux[i], r.y_bounds[i]);
  return k;
}

void expectKkt(const QpProblemRef& p, const QpResult& r, const std::string& what) {
  const KktCheck k = checkKkt(p, r);
  EXPECT_LE(k.stationarity, 1e-8) << what;
  EXPECT_LE(k.primal, 1e-9) << what;
  EXPECT_LE(k.sign, 1e-12) << what;
  EXPECT_LE(k.complementarity, 1e-8) << what;
  EXPECT_LE(r.kkt_residual, 1e-8) << what;
  EXPECT_LE(r.primal_residual, 1e-9) << what;
  EXPECT_NEAR(r.kkt_residual, k.stationarity, 1e-12) << what;
}

double relativeGap(double a, double b) { return std::abs(a - b) / std::max(1.0, std::abs(b)); }

// ---------------------------------------------------------------------------------------------
// Random problems against Ipopt.

struct Size {
  int n, m;
};

TEST(QpSolver, RandomProblemsMatchIpopt) {
  const std::vector<Size> sizes = {{2, 0},   {2, 3},    {2, 40},   {3, 300},  {5, 10},
                                   {10, 0},  {12, 24},  {20, 40},  {30, 5},   {40, 80},
                                   {60, 100}, {80, 160}, {100, 50}, {150, 0},  {150, 300}};
  ActiveSetQpSolver as(150, 300);
  IpoptQpSolver ipopt(150, 300);
  QpResult ra, ri;
  int seed = 1;
  for (const Size& s : sizes) {
    for (int rep = 0; rep < 2; ++rep, ++seed) {
      const auto q = test::makeRandomQp(s.n, s.m, seed);
      const std::string what = "n=" + std::to_string(s.n) + " m=" + std::to_string(s.m) +
                               " seed=" + std::to_string(seed);
      ASSERT_EQ(as.solve(q.ref(), ra), QpStatus::Optimal) << what;
      ASSERT_EQ(ipopt.solve(q.ref(), ri), QpStatus::Optimal) << what;
      EXPECT_LE(relativeGap(ra.objective, ri.objective), 1e-6)
          << what << " active set " << ra.objective << " ipopt " << ri.objective;
      EXPECT_LE((ra.x - ri.x).cwiseAbs().maxCoeff(), 1e-4) << what;
      expectKkt(q.ref(), ra, what);
      if (s.n >= 150) break;  // Ipopt is slow on the largest problems: one seed each
    }
  }
}

TEST(QpSolver, ManyRandomProblemsSatisfyKkt) {
  ActiveSetQpSolver as(60, 120);
  QpResult r;
  int active_total = 0;
  for (unsigned seed = 100; seed < 400; ++seed) {
    std::mt19937 rng(seed);
    const int n = 2 + static_cast<int>(rng() % 59);
    const int m = static_cast<int>(rng() % 121);
    const auto q = test::makeRandomQp(n, m, seed);
    const std::string what = "n=" + std::to_string(n) + " m=" + std::to_string(m) +
                             " seed=" + std::to_string(seed);
    ASSERT_EQ(as.solve(q.ref(), r), QpStatus::Optimal) << what;
    expectKkt(q.ref(), r, what);
    active_total += static_cast<int>((r.active_constraints.array() != 0).count() +
                                     (r.active_bounds.array() != 0).count());
    // The active set report agrees with the solution: active rows sit at their bound.
    const Eigen::VectorXd cx = q.C * r.x;
    for (int j = 0; j < m; ++j) {
      const int a = r.active_constraints[j];
      if (a == qp_active::kLower || a == qp_active::kEquality) {
        EXPECT_NEAR(cx[j], q.lb[j], 1e-9) << what;
      }
      if (a == qp_active::kUpper) {
        EXPECT_NEAR(cx[j], q.ub[j], 1e-9) << what;
      }
    }
  }
  // The family is not trivial: constraints are active at the solutions.
  EXPECT_GT(active_total, 1000);
}

// ---------------------------------------------------------------------------------------------
// Closed forms.

TEST(QpSolver, BoxConstrainedDiagonalIsClampedUnconstrainedMinimum) {
  // min sum 1/2 h_i x_i^2 + g_i x_i on a box: x_i = clamp(-g_i / h_i, lx_i, ux_i).
  const int n = 7;
  Eigen::VectorXd h(n), g(n), lx(n), ux(n);
  h << 1, 2, 3, 4, 0.5, 10, 1;
  g << -5, 1, 0.3, -0.2, 2, -30, 0;
  lx << -1, -1, -1, -1, -1, -1, -kInf;
  ux << 1, 1, 1, 1, 1, 1, kInf;
  const Eigen::MatrixXd H = h.asDiagonal();
  const Eigen::MatrixXd C(0, n);
  const Eigen::VectorXd e(0);
  ActiveSetQpSolver as(n, 0);
  QpResult r;
  ASSERT_EQ(as.solve({H, g, C, e, e, lx, ux}, r), QpStatus::Optimal);
  for (int i = 0; i < n; ++i) {
    const double expected = std::clamp(-g[i] / h[i], lx[i], ux[i]);
    EXPECT_NEAR(r.x[i], expected, 1e-14) << i;
    // Multiplier of the bound: y_i = -(h_i x_i + g_i), > 0 at the upper bound.
    EXPECT_NEAR(r.y_bounds[i], -(h[i] * expected + g[i]), 1e-13) << i;
  }
  EXPECT_EQ(r.active_bounds[0], qp_active::kUpper);   // -g/h = 5 > 1
  EXPECT_EQ(r.active_bounds[4], qp_active::kLower);   // -g/h = -4 < -1
  EXPECT_EQ(r.active_bounds[1], qp_active::kInactive);
  EXPECT_GT(r.y_bounds[0], 0.0);
  EXPECT_LT(r.y_bounds[4], 0.0);
}

TEST(QpSolver, EqualityConstrainedMatchesKktSystem) {
  // min 1/2 x'Hx + g'x s.t. A x = b: [H A'; A 0][x; y] = [-g; b].
  for (unsigned seed = 1; seed <= 10; ++seed) {
    const int n = 12, me = 5;
    auto q = test::makeRandomQp(n, me, seed, {.equality_fraction = 0.0});
    q.lb = q.ub = q.C * q.x0;
    q.lx.setConstant(-kInf);
    q.ux.setConstant(kInf);
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + me, n + me);
    K.topLeftCorner(n, n) = q.H;
    K.topRightCorner(n, me) = q.C.transpose();
    K.bottomLeftCorner(me, n) = q.C;
    Eigen::VectorXd rhs(n + me);
    rhs << -q.g, q.lb;
    const Eigen::VectorXd sol = K.fullPivLu().solve(rhs);
    ActiveSetQpSolver as(n, me);
    QpResult r;
    ASSERT_EQ(as.solve(q.ref(), r), QpStatus::Optimal);
    EXPECT_LE((r.x - sol.head(n)).cwiseAbs().maxCoeff(), 1e-10) << seed;
    EXPECT_LE((r.y_constraints - sol.tail(me)).cwiseAbs().maxCoeff(), 1e-9) << seed;
    for (int j = 0; j < me; ++j) EXPECT_EQ(r.active_constraints[j], qp_active::kEquality);
  }
}

TEST(QpSolver, OneDimensionalSignConvention) {
  // min 1/2 x^2 - 2x, x <= 1 via a row: x = 1, y = -(x + g) = 1 > 0 at the upper side;
  // with 3 <= x: x = 3, y = -(3 - 2) = -1 < 0 at the lower side.
  const Eigen::MatrixXd H = Eigen::MatrixXd::Identity(1, 1);
  const Eigen::VectorXd g = Eigen::VectorXd::Constant(1, -2.0);
  const Eigen::MatrixXd C = Eigen::MatrixXd::Identity(1, 1);
  const Eigen::VectorXd lx = Eigen::VectorXd::Constant(1, -kInf), ux = -lx;
  ActiveSetQpSolver as(1, 1);
  QpResult r;
  Eigen::VectorXd lb = Eigen::VectorXd::Constant(1, -kInf), ub = Eigen::VectorXd::Constant(1, 1.0);
  ASSERT_EQ(as.solve({H, g, C, lb, ub, lx, ux}, r), QpStatus::Optimal);
  EXPECT_DOUBLE_EQ(r.x[0], 1.0);
  EXPECT_DOUBLE_EQ(r.y_constraints[0], 1.0);
  EXPECT_EQ(r.active_constraints[0], qp_active::kUpper);
  lb[0] = 3.0;
  ub[0] = kInf;
  ASSERT_EQ(as.solve({H, g, C, lb, ub, lx, ux}, r), QpStatus::Optimal);
  EXPECT_DOUBLE_EQ(r.x[0], 3.0);
  EXPECT_DOUBLE_EQ(r.y_constraints[0], -1.0);
  EXPECT_EQ(r.active_constraints[0], qp_active::kLower);
  EXPECT_DOUBLE_EQ(r.objective, 0.5 * 9 - 6);
}

// ---------------------------------------------------------------------------------------------
// Infeasible families.

void expectInfeasible(const test::RandomQp& q, const std::string& what, bool check_ipopt) {
  ActiveSetQpSolver as(static_cast<int>(q.g.size()), static_cast<int>(q.C.rows()));
  QpResult r;
  EXPECT_EQ(as.solve(q.ref(), r), QpStatus::Infeasible) << what;
  EXPECT_TRUE(r.x.allFinite()) << what;
  EXPECT_TRUE(r.y_constraints.allFinite()) << what;
  EXPECT_TRUE(std::isfinite(r.objective)) << what;
  if (check_ipopt) {
    IpoptQpSolver ipopt(static_cast<int>(q.g.size()), static_cast<int>(q.C.rows()));
    QpResult ri;
    const QpStatus si = ipopt.solve(q.ref(), ri);
    // Ipopt must not find a feasible point either.
    EXPECT_TRUE(si != QpStatus::Optimal || ri.primal_residual > 1e-6) << what << " " << toString(si);
  }
}

TEST(QpSolver, InfeasibleFamiliesDetected) {
  for (unsigned seed = 1; seed <= 12; ++seed) {
    const int n = 4 + static_cast<int>(seed % 5) * 5;
    const bool ipopt = seed == 1;  // Ipopt's infeasibility detection is slow
    // (a) parallel rows c'x >= 1 and c'x <= -1 among random feasible rows.
    {
      auto q = test::makeRandomQp(n, 2 * n, seed);
      q.lb[0] = 1.0;
      q.ub[0] = kInf;
      q.C.row(n) = 2.0 * q.C.row(0);
      q.lb[n] = -kInf;
      q.ub[n] = -2.0;
      expectInfeasible(q, "parallel rows seed " + std::to_string(seed), ipopt);
    }
    // (b) inconsistent equalities: the same row equal to two values.
    {
      auto q = test::makeRandomQp(n, n, seed);
      q.C.row(1) = q.C.row(0);
      q.lb[0] = q.ub[0] = 0.5;
      q.lb[1] = q.ub[1] = 0.7;
      expectInfeasible(q, "inconsistent equalities seed " + std::to_string(seed), ipopt);
    }
    // (c) box [0, 1]^n and sum x >= n + 1.
    {
      auto q = test::makeRandomQp(n, 1, seed);
      q.lx.setZero();
      q.ux.setOnes();
      q.C.setOnes();
      q.lb[0] = n + 1.0;
      q.ub[0] = kInf;
      expectInfeasible(q, "box and sum seed " + std::to_string(seed), ipopt);
    }
    // (d) Farkas: rows c_i'x <= b_i (i < k) and -(sum w_i c_i)'x <= b_k with sum w_i b_i + b_k < 0.
    {
      const int k = n + 3;
      auto q = test::makeRandomQp(n, k + 1, seed, {.only_upper = true});
      std::mt19937 rng(seed);
      std::uniform_real_distribution<double> U(0.1, 1.0);
      Eigen::RowVectorXd comb = Eigen::RowVectorXd::Zero(n);
      double wb = 0.0;
      for (int i = 0; i < k; ++i) {
        const double w = U(rng);
        comb += w * q.C.row(i);
        wb += w * q.ub[i];
      }
      q.C.row(k) = -comb;
      q.ub[k] = -wb - 0.1;
      q.lx.setConstant(-kInf);
      q.ux.setConstant(kInf);
      expectInfeasible(q, "Farkas seed " + std::to_string(seed), ipopt);
    }
    // (e) a zero row whose bounds exclude 0 (0 >= 1), among random feasible rows.
    {
      auto q = test::makeRandomQp(n, n, seed);
      q.C.row(2).setZero();
      q.lb[2] = 1.0;
      q.ub[2] = kInf;
      expectInfeasible(q, "zero row seed " + std::to_string(seed), ipopt);
    }
  }
}

// min 1/2 |x|^2 on n = 2 subject to the rows of C, lb <= C x <= ub.
test::RandomQp tinyQp(const Eigen::MatrixXd& C, const Eigen::VectorXd& lb,
                      const Eigen::VectorXd& ub) {
  test::RandomQp q;
  const Eigen::Index n = C.cols();
  q.H = Eigen::MatrixXd::Identity(n, n);
  q.g = Eigen::VectorXd::Zero(n);
  q.C = C;
  q.lb = lb;
  q.ub = ub;
  q.lx = Eigen::VectorXd::Constant(n, -kInf);
  q.ux = Eigen::VectorXd::Constant(n, kInf);
  return q;
}

TEST(QpSolver, HugeRowsAreSolvedOrRejected) {
  // 1e150 x1 >= 1 is solved exactly; 1e155 x1 >= 1 (c'c overflows) is invalid input, never
  // "optimal" at x = 0.
  ActiveSetQpSolver as(2, 1);
  QpResult r;
  auto q = tinyQp((Eigen::MatrixXd(1, 2) << 1e150, 0.0).finished(),
                  Eigen::VectorXd::Constant(1, 1.0), Eigen::VectorXd::Constant(1, kInf));
  ASSERT_EQ(as.solve(q.ref(), r), QpStatus::Optimal);
  EXPECT_NEAR(r.x[0] * 1e150, 1.0, 1e-12);
  EXPECT_EQ(r.x[1], 0.0);
  q.C(0, 0) = 1e155;
  EXPECT_EQ(as.solve(q.ref(), r), QpStatus::InvalidInput);
}

TEST(QpSolver, ZeroRowsAreInfeasibleOnlyIfTheirBoundsExcludeZero) {
  const Eigen::MatrixXd C = (Eigen::MatrixXd(2, 4) << 0, 0, 0, 0, -1.5124697484480709, 0, 0, 0)
                                .finished();
  const Eigen::VectorXd ub = (Eigen::VectorXd(2) << 0.75509606273847285, kInf).finished();
  // 0 in [0.34, 0.76]: infeasible. (This problem once crashed Ipopt's restoration phase.)
  auto q = tinyQp(C, (Eigen::VectorXd(2) << 0.34330818356066373, -0.016853679297990087).finished(),
                  ub);
  expectInfeasible(q, "zero row", true);
  // 0 in [-1, 0.76]: the zero row is no constraint.
  q.lb[0] = -1.0;
  ActiveSetQpSolver as(4, 2);
  QpResult r;
  ASSERT_EQ(as.solve(q.ref(), r), QpStatus::Optimal);
  EXPECT_LE(r.x.cwiseAbs().maxCoeff(), 1e-15);
}

TEST(QpSolver, RedundantEqualitiesAreNotCalledInfeasible) {
  // x = 1 and 2 x = 2: consistent. The active set solves it; Ipopt cannot (more equalities
  // than variables) and must not report it infeasible.
  const Eigen::VectorXd b = (Eigen::VectorXd(2) << 1.0, 2.0).finished();
  const auto q = tinyQp((Eigen::MatrixXd(2, 1) << 1.0, 2.0).finished(), b, b);
  ActiveSetQpSolver as(1, 2);
  IpoptQpSolver ipopt(1, 2);
  QpResult r;
  ASSERT_EQ(as.solve(q.ref(), r), QpStatus::Optimal);
  EXPECT_NEAR(r.x[0], 1.0, 1e-12);
  EXPECT_NE(ipopt.solve(q.ref(), r), QpStatus::Infeasible);
}

// ---------------------------------------------------------------------------------------------
// Degenerate constraints.

TEST(QpSolver, DuplicatedAndRedundantConstraints) {
  ActiveSetQpSolver as(40, 400);
  IpoptQpSolver ipopt(40, 400);
  for (unsigned seed = 1; seed <= 8; ++seed) {
    const int n = 5 + 4 * static_cast<int>(seed);
    const int m = 2 * n;
    const auto base = test::makeRandomQp(n, m, seed);
    QpResult rb;
    ASSERT_EQ(as.solve(base.ref(), rb), QpStatus::Optimal);
    // Every row twice, every row scaled by 3 (same set), and each bound as a row too.
    test::RandomQp q = base;
    const int md = 3 * m + n;
    q.C.resize(md, n);
    q.lb.resize(md);
    q.ub.resize(md);
    q.C << base.C, base.C, 3.0 * base.C, Eigen::MatrixXd::Identity(n, n);
    q.lb << base.lb, base.lb, 3.0 * base.lb, base.lx;
    q.ub << base.ub, base.ub, 3.0 * base.ub, base.ux;
    const std::string what = "seed " + std::to_string(seed);
    QpResult r, ri;
    ASSERT_EQ(as.solve(q.ref(), r), QpStatus::Optimal) << what;
    ASSERT_EQ(ipopt.solve(q.ref(), ri), QpStatus::Optimal) << what;
    EXPECT_LE(relativeGap(r.objective, rb.objective), 1e-9) << what;
    EXPECT_LE(relativeGap(r.objective, ri.objective), 1e-6) << what;
    EXPECT_LE((r.x - rb.x).cwiseAbs().maxCoeff(), 1e-8) << what;
    expectKkt(q.ref(), r, what);
  }
}

TEST(QpSolver, DuplicatedEqualitiesAndDegenerateVertex) {
  // Duplicated consistent equalities are skipped as dependent.
  {
    auto q = test::makeRandomQp(10, 6, 3, {.equality_fraction = 0.0});
    q.C.row(3) = q.C.row(0);
    q.C.row(4) = 2.0 * q.C.row(1);
    q.lb.head(3) = q.ub.head(3) = q.C.topRows(3) * q.x0;
    q.lb[3] = q.ub[3] = q.lb[0];
    q.lb[4] = q.ub[4] = 2.0 * q.lb[1];
    ActiveSetQpSolver as(10, 6);
    IpoptQpSolver ipopt(10, 6);
    QpResult r, ri;
    ASSERT_EQ(as.solve(q.ref(), r), QpStatus::Optimal);
    ASSERT_EQ(ipopt.solve(q.ref(), ri), QpStatus::Optimal);
    EXPECT_LE(relativeGap(r.objective, ri.objective), 1e-6);
    expectKkt(q.ref(), r, "duplicated equalities");
  }
  // More constraints through the optimum than variables: x = (1, 1) is the optimum of
  // min 1/2|x - (3, 3)|^2 with x1 <= 1, x2 <= 1, x1 + x2 <= 2, 2 x1 + x2 <= 3, x1 + 2 x2 <= 3.
  {
    const Eigen::MatrixXd H = Eigen::MatrixXd::Identity(2, 2);
    const Eigen::VectorXd g = Eigen::Vector2d(-3, -3);
    Eigen::MatrixXd C(5, 2);
    C << 1, 0, 0, 1, 1, 1, 2, 1, 1, 2;
    const Eigen::VectorXd lb = Eigen::VectorXd::Constant(5, -kInf);
    Eigen::VectorXd ub(5);
    ub << 1, 1, 2, 3, 3;
    const Eigen::VectorXd lx = Eigen::VectorXd::Constant(2, -kInf), ux = -lx;
    ActiveSetQpSolver as(2, 5);
    QpResult r;
    ASSERT_EQ(as.solve({H, g, C, lb, ub, lx, ux}, r), QpStatus::Optimal);
    EXPECT_NEAR(r.x[0], 1.0, 1e-14);
    EXPECT_NEAR(r.x[1], 1.0, 1e-14);
    expectKkt({H, g, C, lb, ub, lx, ux}, r, "degenerate vertex");
  }
}

// ---------------------------------------------------------------------------------------------
// Warm start.

TEST(QpSolver, WarmStartGivesColdSolution) {
  QpSettings no_reuse;
  no_reuse.reuse_factorization = false;
  ActiveSetQpSolver warm(60, 120), cold(60, 120, no_reuse);
  QpResult rw, rc;
  long warm_iterations = 0, cold_iterations = 0;
  std::mt19937 rng(7);
  std::normal_distribution<double> N(0.0, 1.0);
  for (unsigned seed = 1; seed <= 30; ++seed) {
    const int n = 10 + static_cast<int>(seed % 6) * 10;
    const int m = 2 * n;
    auto q = test::makeRandomQp(n, m, seed);
    ASSERT_EQ(warm.solve(q.ref(), rw), QpStatus::Optimal);
    for (int step = 0; step < 5; ++step) {
      // Small perturbation of the gradient and the bounds (the control-loop case).
      for (int i = 0; i < n; ++i) q.g[i] += 1e-2 * N(rng);
      for (int j = 0; j < m; ++j) {
        const double dj = 1e-3 * N(rng);
        q.lb[j] += dj;
        q.ub[j] += dj;
      }
      ASSERT_EQ(warm.solve(q.ref(), rw, true), QpStatus::Optimal) << seed;
      ASSERT_EQ(cold.solve(q.ref(), rc, false), QpStatus::Optimal) << seed;
      EXPECT_LE((rw.x - rc.x).cwiseAbs().maxCoeff(), 1e-9) << seed << " step " << step;
      EXPECT_LE(relativeGap(rw.objective, rc.objective), 1e-12) << seed;
      EXPECT_TRUE((rw.active_constraints.array() == rc.active_constraints.array()).all()) << seed;
      expectKkt(q.ref(), rw, "warm seed " + std::to_string(seed));
      warm_iterations += rw.iterations;
      cold_iterations += rc.iterations;
    }
  }
  // Warm starts need fewer active-set changes in total.
  EXPECT_LT(warm_iterations, cold_iterations);
}

TEST(QpSolver, FactorisationReusedOnlyForIdenticalHessian) {
  // One solver sees H, then a slightly changed H (same size), then H again; each solution must
  // equal that of a fresh solver.
  ActiveSetQpSolver reused(30, 60);
  QpResult r, fresh;
  auto q = test::makeRandomQp(30, 60, 9);
  for (int round = 0; round < 3; ++round) {
    if (round == 1) q.H(3, 4) = q.H(4, 3) = q.H(4, 3) + 0.05;
    if (round == 2) q.H(3, 4) = q.H(4, 3) = q.H(4, 3) - 0.05;
    ASSERT_EQ(reused.solve(q.ref(), r, true), QpStatus::Optimal);
    ActiveSetQpSolver once(30, 60);
    ASSERT_EQ(once.solve(q.ref(), fresh), QpStatus::Optimal);
    EXPECT_LE((r.x - fresh.x).cwiseAbs().maxCoeff(), 1e-10) << round;
    expectKkt(q.ref(), r, "reuse round " + std::to_string(round));
  }
}

TEST(QpSolver, WarmStartAfterSizeChangeIsCold) {
  ActiveSetQpSolver as(30, 60);
  QpResult r1, r2;
  const auto a = test::makeRandomQp(20, 40, 1);
  const auto b = test::makeRandomQp(25, 30, 2);
  ASSERT_EQ(as.solve(a.ref(), r1), QpStatus::Optimal);
  ASSERT_EQ(as.solve(b.ref(), r2, true), QpStatus::Optimal);
  expectKkt(b.ref(), r2, "size change");
}

TEST(QpSolver, HotStartAfterGradientAndBoundPerturbationEqualsColdSolve) {
  // H and C unchanged, g and every finite bound perturbed (equalities stay equalities): the
  // solver restarts from the kept factorisation of the previous active set. Each solution must
  // equal a cold solve by a solver that never re-uses anything, on every random family.
  QpSettings no_reuse;
  no_reuse.reuse_factorization = false;
  const test::RandomQpOptions families[] = {
      {},                                                  // mixed rows, equalities, bounds
      {.only_upper = true, .gradient_scale = 1.0},         // benchmark family
      {.bound_fraction = 0.5, .only_upper = true},         // benchmark "hard" family
      {.equality_fraction = 0.2, .bound_fraction = 1.0},   // many equalities, all bounded
  };
  std::mt19937 rng(11);
  std::normal_distribution<double> N(0.0, 1.0);
  int hot_solves = 0, total = 0;
  for (int f = 0; f < 4; ++f) {
    for (unsigned seed = 1; seed <= 8; ++seed) {
      const int n = 8 + static_cast<int>(seed) * 7;
      const int m = (f == 1 || f == 2) ? (5 * n) / 3 : 2 * n;
      auto q = test::makeRandomQp(n, m, 100 * f + seed, families[f]);
      ActiveSetQpSolver hot(n, m);
      QpResult rh, rc;
      ASSERT_EQ(hot.solve(q.ref(), rh), QpStatus::Optimal);
      EXPECT_FALSE(rh.hot_started);
      bool previous_optimal = true;
      for (int step = 0; step < 6; ++step) {
        const double scale = step < 3 ? 1e-3 : 3e-2;  // small, then large enough to change the set
        for (int i = 0; i < n; ++i) q.g[i] += scale * 10.0 * N(rng);
        for (int j = 0; j < m; ++j) {
          const double dl = scale * N(rng);
          const double du = q.lb[j] == q.ub[j] ? dl : scale * N(rng);
          if (q.lb[j] != q.ub[j] && q.ub[j] + du <= q.lb[j] + dl) continue;
          q.lb[j] += dl;
          q.ub[j] += du;
        }
        for (int i = 0; i < n; ++i) {
          const double dl = scale * N(rng), du = scale * N(rng);
          if (q.ux[i] + du <= q.lx[i] + dl) continue;
          q.lx[i] += dl;
          q.ux[i] += du;
        }
        const std::string what = "family " + std::to_string(f) + " seed " +
                                 std::to_string(seed) + " step " + std::to_string(step);
        const QpStatus sc = ActiveSetQpSolver(n, m, no_reuse).solve(q.ref(), rc);
        const QpStatus sh = hot.solve(q.ref(), rh, true);
        ASSERT_EQ(sh, sc) << what;
        // A restart needs the factors of an optimal previous solve.
        EXPECT_EQ(rh.hot_started, previous_optimal) << what;
        previous_optimal = sh == QpStatus::Optimal;
        if (sc != QpStatus::Optimal) continue;
        ++total;
        hot_solves += rh.hot_started;
        EXPECT_LE((rh.x - rc.x).cwiseAbs().maxCoeff(), 1e-9) << what;
        EXPECT_LE((rh.y_constraints - rc.y_constraints).cwiseAbs().maxCoeff(), 1e-7) << what;
        EXPECT_LE((rh.y_bounds - rc.y_bounds).cwiseAbs().maxCoeff(), 1e-7) << what;
        EXPECT_LE(relativeGap(rh.objective, rc.objective), 1e-12) << what;
        expectKkt(q.ref(), rh, "hot " + what);
      }
    }
  }
  // Almost every re-solve is optimal, and restarted from the kept factorisation.
  EXPECT_GT(total, 150);
  EXPECT_GE(hot_solves, total - 8);
}

TEST(QpSolver, HotStartFallsBackWhenHessianConstraintsOrEqualitiesChange) {
  // Each change below invalidates the kept factorisation; the warm solve must notice it (no hot
  // start), and still equal a cold solve.
  QpSettings no_reuse;
  no_reuse.reuse_factorization = false;
  const int n = 30, m = 60;
  const auto base = test::makeRandomQp(n, m, 21, {.equality_fraction = 0.1});
  QpResult rh, rc;
  auto expectCold = [&](const test::RandomQp& q, const std::string& what) {
    ASSERT_EQ(ActiveSetQpSolver(n, m, no_reuse).solve(q.ref(), rc), QpStatus::Optimal) << what;
    EXPECT_LE((rh.x - rc.x).cwiseAbs().maxCoeff(), 1e-9) << what;
    expectKkt(q.ref(), rh, what);
  };
  // Index of an active inequality row and of an equality row of the base solution.
  ActiveSetQpSolver probe(n, m);
  ASSERT_EQ(probe.solve(base.ref(), rh), QpStatus::Optimal);
  int active_row = -1, equality_row = -1;
  for (int j = 0; j < m; ++j) {
    if (active_row < 0 && (rh.active_constraints[j] == qp_active::kLower ||
                           rh.active_constraints[j] == qp_active::kUpper))
      active_row = j;
    if (equality_row < 0 && base.lb[j] == base.ub[j]) equality_row = j;
  }
  ASSERT_GE(active_row, 0);
  ASSERT_GE(equality_row, 0);

  for (int change = 0; change < 5; ++change) {
    ActiveSetQpSolver hot(n, m);
    ASSERT_EQ(hot.solve(base.ref(), rh), QpStatus::Optimal);
    auto q = base;
    std::string what;
    bool expect_hot = false;
    switch (change) {
      case 0:  // one entry of H (kept symmetric)
        q.H(2, 5) = q.H(5, 2) = q.H(5, 2) + 1e-3;
        what = "H changed";
        break;
      case 1:  // one coefficient of an active row of C
        q.C(active_row, 0) += 1e-3;
        what = "active row of C changed";
        break;
      case 2:  // an equality becomes a two-sided inequality
        q.ub[equality_row] += 0.05;
        what = "equality became an inequality";
        break;
      case 3:  // an inactive-side-only change: the active row loses its active bound
        q.lb[active_row] = -kInf;
        q.ub[active_row] = kInf;
        what = "active row unbounded (hot start drops it)";
        expect_hot = true;
        break;
      default:  // only the gradient: the hot start itself
        q.g *= 1.01;
        what = "gradient only";
        expect_hot = true;
        break;
    }
    ASSERT_EQ(hot.solve(q.ref(), rh, true), QpStatus::Optimal) << what;
    EXPECT_EQ(rh.hot_started, expect_hot) << what;
    expectCold(q, what);
    // Back to the base problem: again a valid restart (or fallback) with the cold answer.
    ASSERT_EQ(hot.solve(base.ref(), rh, true), QpStatus::Optimal) << what;
    expectCold(base, what + ", then base");
  }
}

// ---------------------------------------------------------------------------------------------
// Ill-posed input.

TEST(QpSolver, NonConvexAndInvalidInputNeverNaN) {
  const int n = 4;
  auto q = test::makeRandomQp(n, 3, 5);
  ActiveSetQpSolver as(n, 3);
  IpoptQpSolver ipopt(n, 3);
  QpResult r;
  {
    auto bad = q;
    bad.H(2, 2) = -1.0;
    EXPECT_EQ(as.solve(bad.ref(), r), QpStatus::NotConvex);
    EXPECT_TRUE(r.x.allFinite());
    EXPECT_EQ((r.active_constraints.array() != 0).count() + (r.active_bounds.array() != 0).count(),
              0);
    EXPECT_EQ(ipopt.solve(bad.ref(), r), QpStatus::NotConvex);
    bad.H.setZero();  // positive semidefinite only
    EXPECT_EQ(as.solve(bad.ref(), r), QpStatus::NotConvex);
  }
  {
    auto bad = q;
    bad.lb[1] = bad.ub[1] + 1.0;
    ASSERT_EQ(as.solve(q.ref(), r), QpStatus::Optimal);
    EXPECT_EQ(as.solve(bad.ref(), r), QpStatus::InvalidInput);
    // Nothing of the optimal solve before is left to be mistaken for a solution.
    EXPECT_EQ(r.x.cwiseAbs().maxCoeff(), 0.0);
    EXPECT_EQ(r.objective, 0.0);
    EXPECT_EQ(r.primal_residual, kInf);
    EXPECT_EQ((r.active_constraints.array() != 0).count(), 0);
    EXPECT_EQ(ipopt.solve(bad.ref(), r), QpStatus::InvalidInput);
  }
  {
    auto bad = q;
    bad.lb[0] = 1e25;  // a lower bound beyond QpSettings::infinity
    EXPECT_EQ(as.solve(bad.ref(), r), QpStatus::InvalidInput);
    EXPECT_EQ(ipopt.solve(bad.ref(), r), QpStatus::InvalidInput);
  }
  {
    auto bad = q;
    bad.H(0, 1) += 1e-3;  // no longer symmetric
    EXPECT_EQ(as.solve(bad.ref(), r), QpStatus::InvalidInput);
    EXPECT_EQ(ipopt.solve(bad.ref(), r), QpStatus::InvalidInput);
  }
  {
    auto bad = q;
    bad.H = Eigen::Vector4d(1.0, 1.0, 1.0, 1e-20).asDiagonal();  // numerically singular
    EXPECT_EQ(as.solve(bad.ref(), r), QpStatus::NotConvex);
    EXPECT_EQ(ipopt.solve(bad.ref(), r), QpStatus::NotConvex);
  }
  {
    auto bad = q;
    bad.g[0] = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(as.solve(bad.ref(), r), QpStatus::InvalidInput);
  }
  {
    const auto big = test::makeRandomQp(n + 1, 3, 5);
    EXPECT_EQ(as.solve(big.ref(), r), QpStatus::InvalidInput);
    const auto many = test::makeRandomQp(n, 4, 5);
    EXPECT_EQ(as.solve(many.ref(), r), QpStatus::InvalidInput);
  }
  // Still usable afterwards.
  EXPECT_EQ(as.solve(q.ref(), r), QpStatus::Optimal);
  expectKkt(q.ref(), r, "after invalid input");
}

TEST(QpSolver, IterationLimitReported) {
  QpSettings s;
  s.max_iterations = 2;
  ActiveSetQpSolver as(40, 80, s);
  const auto q = test::makeRandomQp(40, 80, 11, {.equality_fraction = 0.0});
  QpResult r;
  EXPECT_EQ(as.solve(q.ref(), r), QpStatus::IterationLimit);
  EXPECT_LE(r.iterations, 2);
  EXPECT_TRUE(r.x.allFinite());
}

// ---------------------------------------------------------------------------------------------
// Backend selection.

TEST(QpSolver, BackendParsingAndFactory) {
  EXPECT_EQ(parseQpBackend("active_set"), QpBackend::ActiveSet);
  EXPECT_EQ(parseQpBackend("ipopt"), QpBackend::Ipopt);
  EXPECT_STREQ(toString(QpBackend::Ipopt), "ipopt");
  try {
    parseQpBackend("qpoases");
    FAIL() << "expected walk::Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("qpoases"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("qp_backend"), std::string::npos);
  }
  EXPECT_THROW(ActiveSetQpSolver(0, 3), Error);
  const auto q = test::makeRandomQp(8, 12, 3);
  QpResult ra, ri;
  auto a = makeQpSolver(QpBackend::ActiveSet, 8, 12);
  auto b = makeQpSolver(QpBackend::Ipopt, 8, 12);
  EXPECT_EQ(a->maxVariables(), 8);
  EXPECT_EQ(b->maxConstraints(), 12);
  ASSERT_EQ(a->solve(q.ref(), ra), QpStatus::Optimal);
  ASSERT_EQ(b->solve(q.ref(), ri), QpStatus::Optimal);
  EXPECT_LE(relativeGap(ra.objective, ri.objective), 1e-6);
  EXPECT_LE(ri.kkt_residual, 1e-6);
  EXPECT_STREQ(toString(QpStatus::Infeasible), "infeasible");
}

}  // namespace
}  // namespace walk
