#pragma once
// Seeded random convex QPs shared by the QP tests and benchmarks. Every problem is feasible by
// construction (a random point x0 satisfies every row and bound) unless made infeasible on purpose.
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include <Eigen/Core>

#include <walk/core/qp/qp_problem.hpp>

namespace walk::test {

struct RandomQp {
  Eigen::MatrixXd H, C;
  Eigen::VectorXd g, lb, ub, lx, ux, x0;
  QpProblemRef ref() const { return QpProblemRef{H, g, C, lb, ub, lx, ux}; }
};

struct RandomQpOptions {
  double equality_fraction = 0.05;  ///< share of rows that are equalities (at most n / 3 in all)
  double bound_fraction = 0.5;      ///< share of variables with finite bounds
  bool only_upper = false;          ///< every row one-sided c'x <= ub (benchmark form)
  double gradient_scale = 3.0;      ///< |g| entries up to this times n^0.5 push x* outside
};

inline RandomQp makeRandomQp(int n, int m, unsigned seed, const RandomQpOptions& o = {}) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  std::uniform_real_distribution<double> U01(0.0, 1.0);
  const double inf = std::numeric_limits<double>::infinity();
  RandomQp q;
  Eigen::MatrixXd A(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) A(i, j) = U(rng);
  q.H = A.transpose() * A / n + 0.1 * Eigen::MatrixXd::Identity(n, n);
  q.H = 0.5 * (q.H + q.H.transpose()).eval();
  q.g.resize(n);
  q.x0.resize(n);
  for (int i = 0; i < n; ++i) {
    q.g[i] = o.gradient_scale * std::sqrt(double(n)) * U(rng);
    q.x0[i] = U(rng);
  }
  q.C.resize(m, n);
  q.lb.resize(m);
  q.ub.resize(m);
  int equalities = 0;
  for (int j = 0; j < m; ++j) {
    for (int i = 0; i < n; ++i) q.C(j, i) = U(rng);
    const double v = q.C.row(j).dot(q.x0);
    const double scale = q.C.row(j).norm();
    const double kind = U01(rng);
    const double s1 = 0.5 * scale * U01(rng);
    const double s2 = 0.5 * scale * U01(rng);
    if (o.only_upper) {
      q.lb[j] = -inf;
      q.ub[j] = v + s1;
    } else if (kind < o.equality_fraction && 3 * (equalities + 1) <= n) {
      q.lb[j] = q.ub[j] = v;
      ++equalities;
    } else if (kind < 0.4) {
      q.lb[j] = v - s1;
      q.ub[j] = inf;
    } else if (kind < 0.7) {
      q.lb[j] = -inf;
      q.ub[j] = v + s1;
    } else {
      q.lb[j] = v - s1;
      q.ub[j] = v + s2;
    }
  }
  q.lx = Eigen::VectorXd::Constant(n, -inf);
  q.ux = Eigen::VectorXd::Constant(n, inf);
  for (int i = 0; i < n; ++i) {
    if (U01(rng) >= o.bound_fraction) continue;
    const double kind = U01(rng);
    if (kind < 0.6 || o.only_upper) {
      q.lx[i] = q.x0[i] - U01(rng);
      q.ux[i] = q.x0[i] + U01(rng);
    } else if (kind < 0.8) {
      q.lx[i] = q.x0[i] - U01(rng);
    } else {
      q.ux[i] = q.x0[i] + U01(rng);
    }
  }
  return q;
}

}  // namespace walk::test
