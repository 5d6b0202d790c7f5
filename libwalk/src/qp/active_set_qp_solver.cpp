// Goldfarb-Idnani dual active-set QP solver.
//
// EIGEN_RUNTIME_NO_MALLOC makes Eigen's allocation guard (Eigen::internal::set_is_malloc_allowed)
// effective for the code of this file, so a test can forbid heap allocation around solve().
#define EIGEN_RUNTIME_NO_MALLOC

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <walk/core/error.hpp>
#include <walk/core/qp/qp_solver.hpp>

namespace walk {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

// Constraint identifiers: id in [0, m) is row id of C, id in [m, m + n) is the bound of variable
// id - m. Every active constraint is written in the ">=" form a n_id' x >= a b_id with a = +1 for
// a lower side or an equality and a = -1 for an upper side.
// Rows of C with at most this many nonzeros are handled as sparse rows.
constexpr int kSparseRow = 4;

struct ActiveSetQpSolver::Workspace {
  Workspace(int nmax, int mmax)
      : L(nmax, nmax),
        J(nmax, nmax),
        R(nmax, nmax),
        x(nmax),
        d(nmax),
        z(nmax),
        r(nmax),
        u(nmax + 1),
        jtg(nmax),
        y(nmax),
        hx(nmax),
        cx(mmax),
        row_scale(mmax),
        row_nnz(mmax),
        row_index(kSparseRow * std::max(mmax, 1)),
        row_value(kSparseRow * std::max(mmax, 1)),
        active_id(nmax),
        active_sign(nmax),
        active_eq(nmax),
        state(mmax + nmax),
        prev_id(nmax),
        prev_sign(nmax),
        hh(nmax),
        H_cached(nmax, nmax),
        J_cached(nmax, nmax),
        C_cached(mmax, nmax) {}

  Eigen::MatrixXd L;  // (nmax x nmax) Cholesky factor of H, lower triangle
  Eigen::MatrixXd J;  // (nmax x nmax) L^-T Q: first q columns span the active normals
  Eigen::MatrixXd R;  // (nmax x nmax) upper triangular, J1' N = R (q x q)
  Eigen::VectorXd x;  // (nmax) primal iterate
  Eigen::VectorXd d;  // (nmax) J' n_p of the constraint being added
  Eigen::VectorXd z;  // (nmax) primal step direction J2 d2
  Eigen::VectorXd r;  // (nmax) dual step direction R^-1 d1
  Eigen::VectorXd u;  // (nmax + 1) multipliers of the active set (>= 0 for inequalities)
  Eigen::VectorXd jtg;  // (nmax) J' g for the final refinement
  Eigen::VectorXd y;  // (nmax) scratch
  Eigen::VectorXd hx;  // (nmax) H x
  Eigen::VectorXd cx;  // (mmax) C x
  Eigen::VectorXd row_scale;  // (mmax) 1 / |C_j| (0 for a zero row)
  // Sparse rows of C (at most kSparseRow nonzeros, e.g. friction-pyramid rows): their count
  // (or -1 for a dense row), column indices and values, row j at j * kSparseRow.
  Eigen::VectorXi row_nnz;    // (mmax)
  Eigen::VectorXi row_index;  // (kSparseRow mmax)
  Eigen::VectorXd row_value;  // (kSparseRow mmax)
  bool all_rows_sparse = false;
  Eigen::VectorXi active_id;    // (nmax) constraint id of active entry k
  Eigen::VectorXi active_sign;  // (nmax) a = +1 (lower/equality) or -1 (upper)
  Eigen::VectorXi active_eq;    // (nmax) 1 if entry k is an equality (never dropped)
  Eigen::VectorXi state;  // (mmax + nmax) qp_active value per constraint id, 3 = redundant eq.
  Eigen::VectorXi prev_id;    // (nmax) active set of the previous solve
  Eigen::VectorXi prev_sign;  // (nmax)
  Eigen::VectorXd hh;         // (nmax) Householder scratch J2 v
  int prev_q = 0;
  int prev_n = -1;
  int prev_m = -1;
  Eigen::MatrixXd H_cached;  // (nmax x nmax) H of the last factorisation
  Eigen::MatrixXd J_cached;  // (nmax x nmax) its L^-T
  int cached_n = -1;         // size of the cached factorisation, -1 for none
  // C of the last row analysis (row_scale, row_nnz, row_index, row_value), kept only with
  // reuse_factorization; its size (cached_cm x cached_cn), -1 for none.
  Eigen::MatrixXd C_cached;  // (mmax x nmax)
  int cached_cm = -1;
  int cached_cn = -1;
  // Hot start: after an optimal (or iteration-limited) solve, J, R and active_id / active_sign /
  // active_eq (first hot_q entries) still hold the factorisation J' N = [R; 0] of the final
  // active set, equalities included. It depends only on H and the active rows of C, so a solve
  // with bit-identical H and C restarts from it. hot_count counts consecutive hot starts (the
  // factors are rebuilt from J_cached every kHotRefresh solves to bound rounding drift).
  bool hot_valid = false;
  int hot_q = 0;
  int hot_equalities = 0;
  int hot_count = 0;
};

namespace {

constexpr int kRedundantEquality = 3;
// Consecutive hot starts before the factors are rebuilt from the factor of H.
constexpr int kHotRefresh = 64;

/// One solve's view of the data and the workspace; all members are references or scalars.
class GoldfarbIdnani {
 public:
  GoldfarbIdnani(const QpProblemRef& p, const QpSettings& s, ActiveSetQpSolver::Workspace& w)
      : p_(p), s_(s), w_(w), n_(static_cast<int>(p.g.size())), m_(static_cast<int>(p.C.rows())) {}

  // h_same, c_same: H and C bit-identical to the cached ones (see sameAsCache).
  QpStatus run(QpResult& result, bool warm_start, bool h_same, bool c_same);

 private:
  // Bound of side a (+1 lower, -1 upper) of constraint id, in the ">=" form: a * bound.
  double rhs(int id, int a) const {
    if (id < m_) return a > 0 ? p_.lb[id] : -p_.ub[id];
    return a > 0 ? p_.lx[id - m_] : -p_.ux[id - m_];
  }
  // a n_id' x at the current iterate (uses cx for rows, valid after updateCx()).
  double rowValue(int id, int a) const {
    const double v = id < m_ ? p_.C.row(id).dot(w_.x.head(n_)) : w_.x[id - m_];
    return a * v;
  }
  bool finite(double v) const { return std::abs(v) < s_.infinity; }

  // J = L^-T; with h_same (H bit-identical to the cached one) copied from the cache.
  bool factorize(bool h_same);
  // Row norms and sparse-row structure of C (cached with C when reuse_factorization is set).
  void analyseRows();
  // Hot start possible: previous factors valid, same sizes, H and C unchanged, same equalities.
  bool hotStartPossible(bool h_same, bool c_same) const;
  // d = J' (a n_id), and with steps z = J2 d2, r = R^-1 d1; returns |d2|^2, sets dependent_.
  double directions(int id, int a, bool steps = true);
  // Append constraint id (side a) to the active set and update J, R. z_current: w_.z holds
  // J2 d2 from the last directions(id, a) call (reused by the Householder update).
  void addToActiveSet(int id, int a, bool equality, bool z_current);
  void dropFromActiveSet(int k);
  // Solution of the equality-constrained problem on the active set; u from the same.
  void refineOnActiveSet();
  // Drop the inequality with the most negative multiplier and re-solve on the active set until
  // every inequality multiplier is >= 0 (a dual-feasible start for the main loop).
  void dropNegativeMultipliers();
  // One step of iterative refinement of the equality-constrained problem on the active set:
  // residuals r1 = H x + g - N u, r2 = N'x - b_A computed from the data, correction from the
  // same factors. Recovers accuracy lost to an ill-conditioned H.
  void iterativeRefinement();
  void finish(QpResult& result, QpStatus status);
  // cx = C x, by the sparse rows if every row is sparse.
  void computeCx() {
    if (w_.all_rows_sparse) {
      const double* x = w_.x.data();
      for (int j = 0; j < m_; ++j) {
        double v = 0.0;
        for (int e = 0; e < w_.row_nnz[j]; ++e)
          v += w_.row_value[j * kSparseRow + e] * x[w_.row_index[j * kSparseRow + e]];
        w_.cx[j] = v;
      }
    } else {
      w_.cx.head(m_).noalias() = p_.C * w_.x.head(n_);
    }
  }

  const QpProblemRef& p_;
  const QpSettings& s_;
  ActiveSetQpSolver::Workspace& w_;
  const int n_;
  const int m_;
  int q_ = 0;
  int iterations_ = 0;           // all active-set changes, reported
  int inequality_changes_ = 0;   // changes in the main loop, limited by max_iterations
  bool dependent_ = false;
  bool redundant_ = false;       // an equality was skipped as redundant
  bool hot_ = false;             // this solve restarted from the kept factorisation
  bool solved_on_active_ = false;  // x, u are refineOnActiveSet()'s for the current active set
};

bool GoldfarbIdnani::factorize(bool h_same) {
  // Re-use the factor of the previous solve if H is bit-identical (the control-loop case).
  if (h_same) {
    w_.J.topLeftCorner(n_, n_) = w_.J_cached.topLeftCorner(n_, n_);
    return true;
  }
  w_.cached_n = -1;
  auto L = w_.L.topLeftCorner(n_, n_);
  L = p_.H;
  // In-place Cholesky on the workspace block (no allocation).
  Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> llt(L);
  if (llt.info() != Eigen::Success) return false;
  // A numerically singular H is reported as not convex.
  const double dmax = L.diagonal().cwiseAbs().maxCoeff();
  const double dmin = L.diagonal().cwiseAbs().minCoeff();
  if (!(dmin > 1e-8 * dmax) || !std::isfinite(dmax)) return false;
  // J = L^-T (upper triangular) as the transpose of X = L^-1, whose column j solves L x = e_j by
  // forward substitution in axpy form down contiguous columns of L (R is free scratch here).
  auto X = w_.R.topLeftCorner(n_, n_);
  for (int j = 0; j < n_; ++j) {
    auto x = X.col(j);
    x.head(j).setZero();
    x.tail(n_ - j).setZero();
    x[j] = 1.0;
    for (int k = j; k < n_; ++k) {
      const double xk = x[k] / L(k, k);
      x[k] = xk;
      if (xk != 0.0) x.tail(n_ - k - 1) -= xk * L.col(k).tail(n_ - k - 1);
    }
  }
  w_.J.topLeftCorner(n_, n_) = X.transpose();
  if (s_.reuse_factorization) {
    w_.H_cached.topLeftCorner(n_, n_) = p_.H;
    w_.J_cached.topLeftCorner(n_, n_) = w_.J.topLeftCorner(n_, n_);
    w_.cached_n = n_;
  }
  return true;
}

void GoldfarbIdnani::analyseRows() {
  // One pass down the (contiguous) columns of C.
  w_.row_nnz.head(m_).setZero();
  w_.row_scale.head(m_).setZero();
  for (int i = 0; i < n_; ++i) {
    const auto col = p_.C.col(i);
    for (int j = 0; j < m_; ++j) {
      const double c = col[j];
      if (c == 0.0) continue;
      w_.row_scale[j] += c * c;
      const int k = w_.row_nnz[j]++;
      if (k < kSparseRow) {
        w_.row_index[j * kSparseRow + k] = i;
        w_.row_value[j * kSparseRow + k] = c;
      }
    }
  }
  bool all_sparse = true;
  for (int j = 0; j < m_; ++j) {
    if (w_.row_nnz[j] > kSparseRow) {
      w_.row_nnz[j] = -1;
      all_sparse = false;
    }
    const double sq = w_.row_scale[j];
    w_.row_scale[j] = sq > 0.0 ? 1.0 / std::sqrt(sq) : 0.0;
  }
  w_.all_rows_sparse = all_sparse;
  if (s_.reuse_factorization) {
    w_.C_cached.topLeftCorner(m_, n_) = p_.C;
    w_.cached_cm = m_;
    w_.cached_cn = n_;
  }
}

bool GoldfarbIdnani::hotStartPossible(bool h_same, bool c_same) const {
  if (!h_same || !c_same || !w_.hot_valid || w_.prev_n != n_ || w_.prev_m != m_) return false;
  if (w_.hot_count >= kHotRefresh || w_.hot_q > n_) return false;
  // The equalities (lb = ub) must be those of the kept active set.
  int equalities = 0;
  for (int j = 0; j < m_; ++j) equalities += p_.lb[j] == p_.ub[j];
  for (int i = 0; i < n_; ++i) equalities += p_.lx[i] == p_.ux[i];
  if (equalities != w_.hot_equalities) return false;
  for (int k = 0; k < w_.hot_q; ++k) {
    if (!w_.active_eq[k]) continue;
    const int id = w_.active_id[k];
    const bool eq = id < m_ ? p_.lb[id] == p_.ub[id] : p_.lx[id - m_] == p_.ux[id - m_];
    if (!eq) return false;
  }
  return true;
}

double GoldfarbIdnani::directions(int id, int a, bool steps) {
  auto J = w_.J.topLeftCorner(n_, n_);
  auto d = w_.d.head(n_);
  if (id < m_) {
    const int nnz = w_.row_nnz[id];
    if (nnz >= 0) {
      // d = J' c = sum_k c_k J(k, :)' over the nonzeros of the row.
      d.setZero();
      for (int e = 0; e < nnz; ++e) {
        d.noalias() += w_.row_value[id * kSparseRow + e] * J.row(w_.row_index[id * kSparseRow + e]).transpose();
      }
    } else {
      d.noalias() = J.transpose() * p_.C.row(id).transpose();
    }
  } else {
    d = J.row(id - m_).transpose();
  }
  if (a < 0) d = -d;
  const int nf = n_ - q_;
  if (steps) w_.z.head(n_).noalias() = J.rightCols(nf) * d.tail(nf);
  if (steps && q_ > 0) {
    // r = R^-1 d1 by back substitution in axpy form down the columns of R.
    double* r = w_.r.data();
    for (int i = 0; i < q_; ++i) r[i] = w_.d[i];
    const double* R = w_.R.data();
    const Eigen::Index ld = w_.R.outerStride();
    for (int i = q_ - 1; i >= 0; --i) {
      const double* Ri = R + i * ld;
      const double ri = r[i] / Ri[i];
      r[i] = ri;
      for (int k = 0; k < i; ++k) r[k] -= ri * Ri[k];
    }
  }
  const double d2 = d.tail(nf).squaredNorm();
  const double dd = d.squaredNorm();
  dependent_ = !(d2 > s_.dependence_tolerance * s_.dependence_tolerance * dd) || nf == 0;
  return d2;
}

void GoldfarbIdnani::addToActiveSet(int id, int a, bool equality, bool z_current) {
  // Map d(q..n-1) onto its first entry with one Householder reflection P = I - tau v v'
  // applied to the columns q..n-1 of J (J2 <- J2 P), so that J' n_new = [R_col; 0]; columns
  // 0..q-1 of J are unchanged. P d2 = beta e_1 with beta = -sign(d_q) |d2|.
  const int nf = n_ - q_;
  if (nf > 1) {
    auto v = w_.d.segment(q_, nf);
    const double norm = v.norm();
    const double beta = v[0] > 0.0 ? -norm : norm;
    v[0] -= beta;
    const double vtv = v.squaredNorm();
    if (vtv > 0.0) {
      auto J2 = w_.J.block(0, q_, n_, nf);
      auto tmp = w_.hh.head(n_);
      // J2 v = J2 d2 - beta J2 e_1 = z - beta J(:, q) when z = J2 d2 is current (saves a
      // product with J2).
      if (z_current) {
        tmp = w_.z.head(n_) - beta * w_.J.col(q_).head(n_);
      } else {
        tmp.noalias() = J2 * v;
      }
      J2.noalias() -= (2.0 / vtv) * tmp * v.transpose();
    }
    w_.d[q_] = beta;
    v.tail(nf - 1).setZero();
  }
  w_.R.col(q_).head(q_ + 1) = w_.d.head(q_ + 1);
  w_.active_id[q_] = id;
  w_.active_sign[q_] = a;
  w_.active_eq[q_] = equality ? 1 : 0;
  w_.state[id] = equality ? qp_active::kEquality : (a > 0 ? qp_active::kLower : qp_active::kUpper);
  ++q_;
  solved_on_active_ = false;
}

void GoldfarbIdnani::dropFromActiveSet(int k) {
  w_.state[w_.active_id[k]] = qp_active::kInactive;
  solved_on_active_ = false;
  // Remove column k of R and the entry k of the active set.
  for (int j = k; j < q_ - 1; ++j) {
    w_.R.col(j).head(j + 2) = w_.R.col(j + 1).head(j + 2);
    w_.active_id[j] = w_.active_id[j + 1];
    w_.active_sign[j] = w_.active_sign[j + 1];
    w_.active_eq[j] = w_.active_eq[j + 1];
    w_.u[j] = w_.u[j + 1];
  }
  // R is now upper Hessenberg from column k; restore triangularity with rotations of rows
  // (j, j+1), applied as well to columns (j, j+1) of J.
  for (int j = k; j < q_ - 1; ++j) {
    const double a = w_.R(j, j);
    const double b = w_.R(j + 1, j);
    if (b == 0.0) continue;
    const double h = std::sqrt(a * a + b * b);  // |a|, |b| far from overflow here
    const double c = a / h;
    const double s = b / h;
    w_.R(j, j) = h;
    w_.R(j + 1, j) = 0.0;
    for (int col = j + 1; col < q_ - 1; ++col) {
      const double t0 = w_.R(j, col);
      const double t1 = w_.R(j + 1, col);
      w_.R(j, col) = c * t0 + s * t1;
      w_.R(j + 1, col) = c * t1 - s * t0;
    }
    double* a0 = w_.J.col(j).data();
    double* a1 = w_.J.col(j + 1).data();
    for (int i = 0; i < n_; ++i) {
      const double t0 = a0[i];
      const double t1 = a1[i];
      a0[i] = c * t0 + s * t1;
      a1[i] = c * t1 - s * t0;
    }
  }
  --q_;
}

void GoldfarbIdnani::refineOnActiveSet() {
  // x = J1 R^-T b_A - J2 J2' g and u = R^-1 (R^-T b_A + J1' g) (J'HJ = I).
  auto J = w_.J.topLeftCorner(n_, n_);
  auto jtg = w_.jtg.head(n_);
  jtg.noalias() = J.transpose() * p_.g;
  auto y = w_.y.head(n_);
  for (int k = 0; k < q_; ++k) y[k] = rhs(w_.active_id[k], w_.active_sign[k]);
  if (q_ > 0) {
    w_.R.topLeftCorner(q_, q_).transpose().template triangularView<Eigen::Lower>().solveInPlace(
        y.head(q_));
  }
  y.tail(n_ - q_) = -jtg.tail(n_ - q_);
  w_.x.head(n_).noalias() = J * y;
  if (q_ > 0) {
    w_.u.head(q_) = y.head(q_) + jtg.head(q_);
    w_.R.topLeftCorner(q_, q_).template triangularView<Eigen::Upper>().solveInPlace(w_.u.head(q_));
  }
  solved_on_active_ = true;
}

void GoldfarbIdnani::dropNegativeMultipliers() {
  for (;;) {
    int worst = -1;
    double umin = 0.0;
    for (int k = 0; k < q_; ++k) {
      if (!w_.active_eq[k] && w_.u[k] < umin) {
        umin = w_.u[k];
        worst = k;
      }
    }
    if (worst < 0) return;
    dropFromActiveSet(worst);
    ++iterations_;
    refineOnActiveSet();
  }
}

void GoldfarbIdnani::iterativeRefinement() {
  auto J = w_.J.topLeftCorner(n_, n_);
  auto x = w_.x.head(n_);
  auto r1 = w_.hx.head(n_);
  auto y = w_.y.head(n_);
  auto jtr = w_.jtg.head(n_);
  // r1 = H x + g - N u, with N u = sum_k u_k a_k n_k; y(0:q) = -(N'x - b_A).
  r1.noalias() = p_.H * x;
  r1 += p_.g;
  for (int k = 0; k < q_; ++k) {
    const int id = w_.active_id[k];
    const int a = w_.active_sign[k];
    const double ua = a * w_.u[k];
    if (id < m_) {
      r1.noalias() -= ua * p_.C.row(id).transpose();
      y[k] = rhs(id, a) - a * p_.C.row(id).dot(x);
    } else {
      r1[id - m_] -= ua;
      y[k] = rhs(id, a) - a * x[id - m_];
    }
  }
  // Correction: dx = J1 R^-T (-r2) - J2 J2' r1, du = R^-1 (R^-T (-r2) + J1' r1).
  jtr.noalias() = J.transpose() * r1;
  if (q_ > 0) {
    w_.R.topLeftCorner(q_, q_).transpose().template triangularView<Eigen::Lower>().solveInPlace(
        y.head(q_));
  }
  y.tail(n_ - q_) = -jtr.tail(n_ - q_);
  x.noalias() += J * y;
  if (q_ > 0) {
    y.head(q_) += jtr.head(q_);
    w_.R.topLeftCorner(q_, q_).template triangularView<Eigen::Upper>().solveInPlace(y.head(q_));
    w_.u.head(q_) += y.head(q_);
  }
}

QpStatus GoldfarbIdnani::run(QpResult& result, bool warm_start, bool h_same, bool c_same) {
  auto x = w_.x.head(n_);
  auto z = w_.z.head(n_);
  auto& state = w_.state;
  const double tol = s_.tolerance;

  const bool hot = warm_start && hotStartPossible(h_same, c_same);
  hot_ = hot;
  w_.hot_valid = false;
  w_.hot_count = hot ? w_.hot_count + 1 : 0;
  if (!hot && !factorize(h_same)) {
    x.setZero();
    q_ = 0;
    finish(result, QpStatus::NotConvex);
    return QpStatus::NotConvex;
  }
  if (!c_same) analyseRows();
  state.head(m_ + n_).setZero();

  if (hot) {
    // Hot start: the kept factorisation of the previous final active set; x and u of the
    // equality-constrained problem on it for the new g and bounds (O(n^2)); sides whose bound
    // became infinite and then inequalities with a negative multiplier dropped (Givens update
    // of the factors) until dual feasible, as in the warm start below.
    q_ = w_.hot_q;
    for (int k = 0; k < q_; ++k) {
      const int a = w_.active_sign[k];
      state[w_.active_id[k]] =
          w_.active_eq[k] ? qp_active::kEquality : (a > 0 ? qp_active::kLower : qp_active::kUpper);
    }
    for (int k = q_ - 1; k >= 0; --k) {
      if (!w_.active_eq[k] && !finite(rhs(w_.active_id[k], w_.active_sign[k]))) {
        dropFromActiveSet(k);
        ++iterations_;
      }
    }
    refineOnActiveSet();
    dropNegativeMultipliers();
  } else {
    // Unconstrained minimum x = -J J' g.
    w_.y.head(n_).noalias() = w_.J.topLeftCorner(n_, n_).transpose() * p_.g;
    x.noalias() = -w_.J.topLeftCorner(n_, n_) * w_.y.head(n_);

    // Equalities first: full steps onto each, keeping stationarity H x + g = N u.
    for (int id = 0; id < m_ + n_; ++id) {
      const double lo = id < m_ ? p_.lb[id] : p_.lx[id - m_];
      const double hi = id < m_ ? p_.ub[id] : p_.ux[id - m_];
      if (!(lo == hi)) continue;
      const double d2 = directions(id, +1);
      const double resid = rhs(id, +1) - rowValue(id, +1);
      ++iterations_;
      if (dependent_) {
        if (std::abs(resid) <= tol) {
          state[id] = kRedundantEquality;
          redundant_ = true;
          continue;
        }
        finish(result, QpStatus::Infeasible);
        return QpStatus::Infeasible;
      }
      const double t = resid / d2;
      x.noalias() += t * z;
      if (q_ > 0) w_.u.head(q_).noalias() -= t * w_.r.head(q_);
      w_.u[q_] = t;
      addToActiveSet(id, +1, true, true);
    }

    // Warm start: the previous inequality active set taken as equalities (added to the
    // factorisation only; x and u then follow from the equality-constrained problem on the
    // active set), then constraints with a negative multiplier dropped until dual feasible.
    if (warm_start && w_.prev_n == n_ && w_.prev_m == m_) {
      int added = 0;
      for (int k = 0; k < w_.prev_q && q_ < n_; ++k) {
        const int id = w_.prev_id[k];
        const int a = w_.prev_sign[k];
        if (state[id] != qp_active::kInactive) continue;
        if (!finite(rhs(id, a))) continue;
        directions(id, a, false);
        if (dependent_) continue;
        addToActiveSet(id, a, false, false);
        ++iterations_;
        ++added;
      }
      if (added > 0) refineOnActiveSet();
      dropNegativeMultipliers();
    }
  }

  // Main loop of the dual method.
  for (;;) {
    // Step 1: the most violated constraint (violation scaled by the row norm for the choice).
    if (m_ > 0) computeCx();
    int p = -1;
    int pa = 0;
    double best = 0.0;
    for (int j = 0; j < m_; ++j) {
      if (state[j] != qp_active::kInactive) continue;
      const double v_lo = p_.lb[j] - w_.cx[j];
      const double v_hi = w_.cx[j] - p_.ub[j];
      if (v_lo > tol && v_lo * w_.row_scale[j] > best) {
        best = v_lo * w_.row_scale[j];
        p = j;
        pa = +1;
      } else if (v_hi > tol && v_hi * w_.row_scale[j] > best) {
        best = v_hi * w_.row_scale[j];
        p = j;
        pa = -1;
      }
    }
    for (int i = 0; i < n_; ++i) {
      if (state[m_ + i] != qp_active::kInactive) continue;
      const double v_lo = p_.lx[i] - x[i];
      const double v_hi = x[i] - p_.ux[i];
      if (v_lo > tol && v_lo > best) {
        best = v_lo;
        p = m_ + i;
        pa = +1;
      } else if (v_hi > tol && v_hi > best) {
        best = v_hi;
        p = m_ + i;
        pa = -1;
      }
    }
    if (p < 0) break;  // primal feasible: optimal

    // Step 2: move towards satisfying constraint p, dropping blocking constraints.
    double slack = rowValue(p, pa) - rhs(p, pa);  // < 0 while violated
    double u_p = 0.0;
    for (;;) {
      if (inequality_changes_ >= s_.max_iterations) {
        finish(result, QpStatus::IterationLimit);
        return QpStatus::IterationLimit;
      }
      ++inequality_changes_;
      ++iterations_;
      const double d2 = directions(p, pa);
      // Partial step length t1: largest dual step keeping inequality multipliers >= 0.
      double t1 = kInf;
      int k_drop = -1;
      for (int k = 0; k < q_; ++k) {
        if (w_.active_eq[k]) continue;
        const double rk = w_.r[k];
        if (rk > 0.0) {
          const double tk = w_.u[k] / rk;
          if (tk < t1) {
            t1 = tk;
            k_drop = k;
          }
        }
      }
      // Full step length t2: primal step making constraint p active.
      const double t2 = dependent_ ? kInf : -slack / d2;
      if (t1 == kInf && t2 == kInf) {
        finish(result, QpStatus::Infeasible);
        return QpStatus::Infeasible;
      }
      if (t2 == kInf) {
        // Dual step only: n_p depends on the active normals; drop the blocking one.
        if (q_ > 0) w_.u.head(q_).noalias() -= t1 * w_.r.head(q_);
        u_p += t1;
        dropFromActiveSet(k_drop);
        continue;
      }
      const double t = std::min(t1, t2);
      x.noalias() += t * z;
      slack += t * d2;
      if (q_ > 0) w_.u.head(q_).noalias() -= t * w_.r.head(q_);
      u_p += t;
      if (t2 <= t1) {
        w_.u[q_] = u_p;
        addToActiveSet(p, pa, false, true);
        break;
      }
      dropFromActiveSet(k_drop);
    }
  }

  // (Already done if nothing changed since the hot or warm start's solve on the active set;
  // x and u would be recomputed bit for bit.)
  if (!solved_on_active_) refineOnActiveSet();
  iterativeRefinement();
  finish(result, QpStatus::Optimal);
  return QpStatus::Optimal;
}

void GoldfarbIdnani::finish(QpResult& result, QpStatus status) {
  auto x = w_.x.head(n_);
  if (!x.allFinite()) x.setZero();
  result.status = status;
  result.iterations = iterations_;
  result.hot_started = hot_;
  if (result.x.size() != n_) result.x.resize(n_);
  if (result.y_bounds.size() != n_) result.y_bounds.resize(n_);
  if (result.active_bounds.size() != n_) result.active_bounds.resize(n_);
  if (result.y_constraints.size() != m_) result.y_constraints.resize(m_);
  if (result.active_constraints.size() != m_) result.active_constraints.resize(m_);
  result.x = x;
  result.y_constraints.setZero();
  result.y_bounds.setZero();
  result.active_constraints.setZero();
  result.active_bounds.setZero();

  // Multipliers: y = -a u (a = +1 lower/equality, -1 upper), only for an optimal active set.
  const bool has_duals = status == QpStatus::Optimal || status == QpStatus::IterationLimit;
  for (int k = 0; k < q_; ++k) {
    const int id = w_.active_id[k];
    const int a = w_.active_sign[k];
    const double y = has_duals && std::isfinite(w_.u[k]) ? -a * w_.u[k] : 0.0;
    const int flag = w_.active_eq[k] ? qp_active::kEquality : (a > 0 ? qp_active::kLower : qp_active::kUpper);
    if (id < m_) {
      result.y_constraints[id] = y;
      result.active_constraints[id] = flag;
    } else {
      result.y_bounds[id - m_] = y;
      result.active_bounds[id - m_] = flag;
    }
  }
  for (int id = 0; id < m_ + n_; ++id) {
    if (w_.state[id] != kRedundantEquality) continue;
    if (id < m_) {
      result.active_constraints[id] = qp_active::kEquality;
    } else {
      result.active_bounds[id - m_] = qp_active::kEquality;
    }
  }

  // Objective, stationarity residual and primal violation.
  auto hx = w_.hx.head(n_);
  hx.noalias() = p_.H * x;
  result.objective = 0.5 * x.dot(hx) + p_.g.dot(x);
  hx += p_.g;
  hx += result.y_bounds;
  double viol = 0.0;
  if (m_ > 0) {
    hx.noalias() += p_.C.transpose() * result.y_constraints;
    w_.cx.head(m_).noalias() = p_.C * x;
    for (int j = 0; j < m_; ++j) {
      viol = std::max(viol, std::max(p_.lb[j] - w_.cx[j], w_.cx[j] - p_.ub[j]));
    }
  }
  for (int i = 0; i < n_; ++i) viol = std::max(viol, std::max(p_.lx[i] - x[i], x[i] - p_.ux[i]));
  result.kkt_residual = n_ > 0 ? hx.cwiseAbs().maxCoeff() : 0.0;
  result.primal_residual = viol;
  if (!std::isfinite(result.objective)) result.objective = kInf;
  if (!std::isfinite(result.kkt_residual)) result.kkt_residual = kInf;

  // Keep the active set for the next warm start.
  if (status == QpStatus::Optimal || status == QpStatus::IterationLimit) {
    int count = 0;
    for (int k = 0; k < q_; ++k) {
      if (w_.active_eq[k]) continue;
      w_.prev_id[count] = w_.active_id[k];
      w_.prev_sign[count] = w_.active_sign[k];
      ++count;
    }
    w_.prev_q = count;
    w_.prev_n = n_;
    w_.prev_m = m_;
    w_.hot_valid = !redundant_ && s_.reuse_factorization;
    w_.hot_q = q_;
    w_.hot_equalities = q_ - count;
  } else {
    w_.prev_q = 0;
    w_.hot_valid = false;
  }
}

// True if the (rows x cols) matrix a is bitwise equal to the top-left block of the cache
// (column by column memcmp; -0.0 and +0.0 differ, which only costs a cache miss).
bool bitIdentical(const Eigen::MatrixXd& cache, const Eigen::Ref<const Eigen::MatrixXd>& a) {
  const Eigen::Index rows = a.rows();
  if (rows == 0) return true;
  for (Eigen::Index j = 0; j < a.cols(); ++j) {
    if (std::memcmp(cache.col(j).data(), a.col(j).data(), sizeof(double) * rows) != 0) return false;
  }
  return true;
}

// Sizes, finiteness and lb <= ub; false for an invalid problem. H and C are checked for
// finiteness only if they are not bit-identical to the cached (validated) ones.
bool validProblem(const QpProblemRef& p, int nmax, int mmax, const QpSettings& s,
                  const ActiveSetQpSolver::Workspace& w, bool& h_same, bool& c_same) {
  const Eigen::Index n = p.g.size();
  const Eigen::Index m = p.C.rows();
  h_same = c_same = false;
  if (n < 1 || n > nmax || m > mmax) return false;
  if (p.H.rows() != n || p.H.cols() != n || (m > 0 && p.C.cols() != n)) return false;
  if (p.lb.size() != m || p.ub.size() != m || p.lx.size() != n || p.ux.size() != n) return false;
  h_same = s.reuse_factorization && w.cached_n == n && bitIdentical(w.H_cached, p.H);
  c_same = s.reuse_factorization && w.cached_cm == m && w.cached_cn == n &&
           bitIdentical(w.C_cached, p.C);
  if ((!h_same && !p.H.allFinite()) || !p.g.allFinite() || (!c_same && !p.C.allFinite()))
    return false;
  for (Eigen::Index j = 0; j < m; ++j) {
    if (std::isnan(p.lb[j]) || std::isnan(p.ub[j]) || p.lb[j] > p.ub[j]) return false;
    if (p.lb[j] == kInf || p.ub[j] == -kInf) return false;
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    if (std::isnan(p.lx[i]) || std::isnan(p.ux[i]) || p.lx[i] > p.ux[i]) return false;
    if (p.lx[i] == kInf || p.ux[i] == -kInf) return false;
  }
  return true;
}

}  // namespace

ActiveSetQpSolver::ActiveSetQpSolver(int max_variables, int max_constraints, QpSettings settings)
    : settings_(settings) {
  if (max_variables < 1 || max_constraints < 0) {
    throw Error("ActiveSetQpSolver: max_variables must be >= 1 and max_constraints >= 0, got " +
                std::to_string(max_variables) + " and " + std::to_string(max_constraints));
  }
  if (!(settings.tolerance > 0.0) || settings.max_iterations < 1 ||
      !(settings.dependence_tolerance > 0.0) || !(settings.infinity > 0.0)) {
    throw Error("ActiveSetQpSolver: QpSettings tolerance, dependence_tolerance and infinity must "
                "be > 0 and max_iterations >= 1");
  }
  ws_ = std::make_unique<Workspace>(max_variables, max_constraints);
}

ActiveSetQpSolver::~ActiveSetQpSolver() = default;

int ActiveSetQpSolver::maxVariables() const { return static_cast<int>(ws_->x.size()); }
int ActiveSetQpSolver::maxConstraints() const { return static_cast<int>(ws_->cx.size()); }

QpStatus ActiveSetQpSolver::solve(const QpProblemRef& problem, QpResult& result, bool warm_start) {
  bool h_same = false, c_same = false;
  if (!validProblem(problem, maxVariables(), maxConstraints(), settings_, *ws_, h_same, c_same)) {
    result.status = QpStatus::InvalidInput;
    result.iterations = 0;
    if (result.x.size() == problem.g.size()) result.x.setZero();
    ws_->prev_q = 0;
    ws_->hot_valid = false;
    return QpStatus::InvalidInput;
  }
  GoldfarbIdnani gi(problem, settings_, *ws_);
  return gi.run(result, warm_start, h_same, c_same);
}

}  // namespace walk
