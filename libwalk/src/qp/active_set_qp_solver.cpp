// Goldfarb-Idnani dual active-set QP solver.
//
// EIGEN_RUNTIME_NO_MALLOC makes Eigen's allocation guard (Eigen::internal::set_is_malloc_allowed)
// effective for the code of this file, so a test can forbid heap allocation around solve().
#define EIGEN_RUNTIME_NO_MALLOC

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define WALK_QP_X86_DISPATCH 1
#include <immintrin.h>
#endif

#include <walk/core/error.hpp>
#include <walk/core/qp/qp_solver.hpp>

namespace walk {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

// Dense kernels of the solver on raw column-major storage (leading dimension ld); the
// per-iteration cost is in these loops. On x86-64 (GCC, Clang) each kernel also has an AVX2 +
// FMA version (target attribute: intrinsics for the products, the plain loops below compiled
// for AVX2 otherwise), chosen at run time when the CPU has both; the project itself builds for
// the baseline (SSE2), where the two matrix-vector products go through Eigen.
#ifdef WALK_QP_X86_DISPATCH
#define WALK_QP_BODY inline __attribute__((always_inline))
#define WALK_QP_AVX2 __attribute__((target("avx2,fma"), noinline))
#define WALK_QP_AVX2_BODY inline __attribute__((target("avx2,fma"), always_inline))
// The AVX2 + FMA kernels are used if the CPU has both, unless the environment variable
// WALK_QP_KERNELS is "generic" (read once, at the first use; lets tests cover both paths).
bool detectAvx2Fma() {
  const char* forced = std::getenv("WALK_QP_KERNELS");
  if (forced != nullptr && std::strcmp(forced, "generic") == 0) return false;
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
}
bool useAvx2Fma() {
  static const bool use = detectAvx2Fma();
  return use;
}
#else
#define WALK_QP_BODY inline
constexpr bool useAvx2Fma() { return false; }
#endif

// A -= scale t s', A (rows x cols), t (rows), s (cols); t, s must not overlap A.
WALK_QP_BODY void rank1UpdateBody(int rows, int cols, double* __restrict A, long ld,
                                  const double* __restrict t, const double* __restrict s,
                                  double scale) {
  int j = 0;
  for (; j + 2 <= cols; j += 2) {
    double* a0 = A + j * ld;
    double* a1 = a0 + ld;
    const double s0 = scale * s[j], s1 = scale * s[j + 1];
    for (int i = 0; i < rows; ++i) {
      a0[i] -= s0 * t[i];
      a1[i] -= s1 * t[i];
    }
  }
  for (; j < cols; ++j) {
    double* a0 = A + j * ld;
    const double s0 = scale * s[j];
    for (int i = 0; i < rows; ++i) a0[i] -= s0 * t[i];
  }
}

// Rotation of two columns: (a0, a1) <- (c a0 + s a1, c a1 - s a0).
WALK_QP_BODY void rotateColumnsBody(int rows, double* __restrict a0, double* __restrict a1,
                                    double c, double s) {
  for (int i = 0; i < rows; ++i) {
    const double t0 = a0[i];
    const double t1 = a1[i];
    a0[i] = c * t0 + s * t1;
    a1[i] = c * t1 - s * t0;
  }
}

// y <- R^-T y, R (q x q) upper triangular, by forward substitution with dot products down its
// columns.
WALK_QP_BODY void forwardSubstituteTransposedBody(int q, const double* __restrict R, long ld,
                                                  double* __restrict y) {
  for (int i = 0; i < q; ++i) {
    const double* Ri = R + i * ld;
    double s0 = 0.0, s1 = 0.0;
    int k = 0;
    for (; k + 2 <= i; k += 2) {
      s0 += Ri[k] * y[k];
      s1 += Ri[k + 1] * y[k + 1];
    }
    if (k < i) s0 += Ri[k] * y[k];
    y[i] = (y[i] - (s0 + s1)) / Ri[i];
  }
}

// r <- R^-1 r, R (q x q) upper triangular, by back substitution in axpy form down its columns.
// The reciprocals of the diagonal go first into inv (q entries; independent divisions), so
// that the chain of dependent steps multiplies.
WALK_QP_BODY void backSubstituteBody(int q, const double* __restrict R, long ld,
                                     double* __restrict r, double* __restrict inv) {
  for (int i = 0; i < q; ++i) inv[i] = 1.0 / R[i * ld + i];
  for (int i = q - 1; i >= 0; --i) {
    const double* Ri = R + i * ld;
    const double ri = r[i] * inv[i];
    r[i] = ri;
    for (int k = 0; k < i; ++k) r[k] -= ri * Ri[k];
  }
}

using ConstMatMap = Eigen::Map<const Eigen::MatrixXd, 0, Eigen::OuterStride<>>;

// Pricing: among the k entries with state 0 and violation v = max(lo - val, val - hi) > tol,
// the one with the largest v * scale (scale == nullptr: 1) if above best; updates best and
// returns its index, -1 if none. With lo < hi at most one side is violated.
int mostViolated(int k, const double* __restrict lo, const double* __restrict hi,
                 const double* __restrict val, const double* __restrict scale,
                 const int* __restrict state, double tol, double& best) {
  int arg = -1;
  double b = best;
  for (int j = 0; j < k; ++j) {
    const double v = std::max(lo[j] - val[j], val[j] - hi[j]);
    const double sv = scale != nullptr ? v * scale[j] : v;
    const double score = state[j] == 0 && v > tol ? sv : 0.0;
    if (score > b) {
      b = score;
      arg = j;
    }
  }
  best = b;
  return arg;
}

#ifdef WALK_QP_X86_DISPATCH
// 256-bit AVX2 vectors of double (4 lanes) and float (8 lanes) for gemvNAvx2.
template <typename T>
struct Avx2Lanes;
template <>
struct Avx2Lanes<double> {
  using V = __m256d;
  static constexpr int kWidth = 4;
  WALK_QP_AVX2_BODY static V set1(double v) { return _mm256_set1_pd(v); }
  WALK_QP_AVX2_BODY static V load(const double* p) { return _mm256_loadu_pd(p); }
  WALK_QP_AVX2_BODY static void store(double* p, V v) { _mm256_storeu_pd(p, v); }
  WALK_QP_AVX2_BODY static V fmadd(V a, V b, V c) { return _mm256_fmadd_pd(a, b, c); }
};
template <>
struct Avx2Lanes<float> {
  using V = __m256;
  static constexpr int kWidth = 8;
  WALK_QP_AVX2_BODY static V set1(float v) { return _mm256_set1_ps(v); }
  WALK_QP_AVX2_BODY static V load(const float* p) { return _mm256_loadu_ps(p); }
  WALK_QP_AVX2_BODY static void store(float* p, V v) { _mm256_storeu_ps(p, v); }
  WALK_QP_AVX2_BODY static V fmadd(V a, V b, V c) { return _mm256_fmadd_ps(a, b, c); }
};

// y = A x, A (rows x cols), four columns at a time (T = double or float).
template <typename T>
WALK_QP_AVX2 void gemvNAvx2(int rows, int cols, const T* __restrict A, long ld,
                            const T* __restrict x, T* __restrict y) {
  using L = Avx2Lanes<T>;
  const int rv = rows & ~(L::kWidth - 1);
  for (int i = 0; i < rows; ++i) y[i] = T(0);
  int j = 0;
  for (; j + 4 <= cols; j += 4) {
    const T* a0 = A + j * ld;
    const T* a1 = a0 + ld;
    const T* a2 = a1 + ld;
    const T* a3 = a2 + ld;
    const auto x0 = L::set1(x[j]), x1 = L::set1(x[j + 1]);
    const auto x2 = L::set1(x[j + 2]), x3 = L::set1(x[j + 3]);
    for (int i = 0; i < rv; i += L::kWidth) {
      auto acc = L::load(y + i);
      acc = L::fmadd(x0, L::load(a0 + i), acc);
      acc = L::fmadd(x1, L::load(a1 + i), acc);
      acc = L::fmadd(x2, L::load(a2 + i), acc);
      acc = L::fmadd(x3, L::load(a3 + i), acc);
      L::store(y + i, acc);
    }
    for (int i = rv; i < rows; ++i) {
      y[i] += (x[j] * a0[i] + x[j + 1] * a1[i]) + (x[j + 2] * a2[i] + x[j + 3] * a3[i]);
    }
  }
  for (; j < cols; ++j) {
    const T* a0 = A + j * ld;
    const auto x0 = L::set1(x[j]);
    for (int i = 0; i < rv; i += L::kWidth) L::store(y + i, L::fmadd(x0, L::load(a0 + i), L::load(y + i)));
    for (int i = rv; i < rows; ++i) y[i] += x[j] * a0[i];
  }
}
WALK_QP_AVX2 void gemvTAvx2(int rows, int cols, const double* __restrict A, long ld,
                            const double* __restrict x, double* __restrict y) {
  const int r4 = rows & ~3;
  int j = 0;
  for (; j + 4 <= cols; j += 4) {
    const double* a0 = A + j * ld;
    const double* a1 = a0 + ld;
    const double* a2 = a1 + ld;
    const double* a3 = a2 + ld;
    __m256d s0 = _mm256_setzero_pd(), s1 = s0, s2 = s0, s3 = s0;
    for (int i = 0; i < r4; i += 4) {
      const __m256d xv = _mm256_loadu_pd(x + i);
      s0 = _mm256_fmadd_pd(_mm256_loadu_pd(a0 + i), xv, s0);
      s1 = _mm256_fmadd_pd(_mm256_loadu_pd(a1 + i), xv, s1);
      s2 = _mm256_fmadd_pd(_mm256_loadu_pd(a2 + i), xv, s2);
      s3 = _mm256_fmadd_pd(_mm256_loadu_pd(a3 + i), xv, s3);
    }
    // Horizontal sums of the four accumulators into one vector (t0, t1, t2, t3).
    const __m256d h01 = _mm256_hadd_pd(s0, s1);  // s0[0]+s0[1], s1[0]+s1[1], s0[2]+s0[3], ...
    const __m256d h23 = _mm256_hadd_pd(s2, s3);
    const __m256d lo = _mm256_permute2f128_pd(h01, h23, 0x20);
    const __m256d hi = _mm256_permute2f128_pd(h01, h23, 0x31);
    __m256d t = _mm256_add_pd(lo, hi);
    if (r4 < rows) {
      double tail[4] = {0.0, 0.0, 0.0, 0.0};
      for (int i = r4; i < rows; ++i) {
        tail[0] += a0[i] * x[i];
        tail[1] += a1[i] * x[i];
        tail[2] += a2[i] * x[i];
        tail[3] += a3[i] * x[i];
      }
      t = _mm256_add_pd(t, _mm256_loadu_pd(tail));
    }
    _mm256_storeu_pd(y + j, t);
  }
  for (; j < cols; ++j) {
    const double* a0 = A + j * ld;
    __m256d s0 = _mm256_setzero_pd();
    for (int i = 0; i < r4; i += 4)
      s0 = _mm256_fmadd_pd(_mm256_loadu_pd(a0 + i), _mm256_loadu_pd(x + i), s0);
    double lanes[4];
    _mm256_storeu_pd(lanes, s0);
    double t0 = (lanes[0] + lanes[1]) + (lanes[2] + lanes[3]);
    for (int i = r4; i < rows; ++i) t0 += a0[i] * x[i];
    y[j] = t0;
  }
}
WALK_QP_AVX2 void rank1UpdateAvx2(int rows, int cols, double* A, long ld, const double* t,
                                  const double* s, double scale) {
  rank1UpdateBody(rows, cols, A, ld, t, s, scale);
}
WALK_QP_AVX2 void rotateColumnsAvx2(int rows, double* a0, double* a1, double c, double s) {
  rotateColumnsBody(rows, a0, a1, c, s);
}
WALK_QP_AVX2 void forwardSubstituteTransposedAvx2(int q, const double* R, long ld, double* y) {
  forwardSubstituteTransposedBody(q, R, ld, y);
}
WALK_QP_AVX2 void backSubstituteAvx2(int q, const double* __restrict R, long ld,
                                     double* __restrict r, double* __restrict inv) {
  // The axpy of column i on r(0:i) four entries at a time from the top (short columns: no
  // alignment peeling), the rest one by one.
  for (int i = 0; i < q; ++i) inv[i] = 1.0 / R[i * ld + i];
  for (int i = q - 1; i >= 0; --i) {
    const double* Ri = R + i * ld;
    const double ri = r[i] * inv[i];
    r[i] = ri;
    const __m256d rv = _mm256_set1_pd(ri);
    const int i4 = i & ~3;
    for (int k = 0; k < i4; k += 4) {
      _mm256_storeu_pd(r + k, _mm256_fnmadd_pd(rv, _mm256_loadu_pd(Ri + k), _mm256_loadu_pd(r + k)));
    }
    for (int k = i4; k < i; ++k) r[k] -= ri * Ri[k];
  }
}
#define WALK_QP_DISPATCH(call) \
  if (useAvx2Fma()) {          \
    call;                      \
    return;                    \
  }
#else
#define WALK_QP_DISPATCH(call)
#endif

// y = A x, A (rows x cols); y must not overlap A or x.
void gemvN(int rows, int cols, const double* A, long ld, const double* x, double* y) {
  WALK_QP_DISPATCH(gemvNAvx2(rows, cols, A, ld, x, y))
  Eigen::Map<Eigen::VectorXd>(y, rows).noalias() =
    ConstMatMap(A, rows, cols, Eigen::OuterStride<>(ld)) *
      Eigen::Map<const Eigen::VectorXd>(x, cols);
}
// y = A' x, A (rows x cols); y must not overlap A or x.
void gemvT(int rows, int cols, const double* A, long ld, const double* x, double* y) {
  WALK_QP_DISPATCH(gemvTAvx2(rows, cols, A, ld, x, y))
  Eigen::Map<Eigen::VectorXd>(y, cols).noalias() =
      ConstMatMap(A, rows, cols, Eigen::OuterStride<>(ld)).transpose() *
      Eigen::Map<const Eigen::VectorXd>(x, rows);
}
// y = A x in single precision, A (rows x cols).
void sgemvN(int rows, int cols, const float* A, long ld, const float* x, float* y) {
  WALK_QP_DISPATCH(gemvNAvx2(rows, cols, A, ld, x, y))
  Eigen::Map<Eigen::VectorXf>(y, rows).noalias() =
      Eigen::Map<const Eigen::MatrixXf, 0, Eigen::OuterStride<>>(A, rows, cols,
                                                                 Eigen::OuterStride<>(ld)) *
      Eigen::Map<const Eigen::VectorXf>(x, cols);
}
void rank1Update(int rows, int cols, double* A, long ld, const double* t, const double* s,
                 double scale) {
  WALK_QP_DISPATCH(rank1UpdateAvx2(rows, cols, A, ld, t, s, scale))
  rank1UpdateBody(rows, cols, A, ld, t, s, scale);
}
void rotateColumns(int rows, double* a0, double* a1, double c, double s) {
  WALK_QP_DISPATCH(rotateColumnsAvx2(rows, a0, a1, c, s))
  rotateColumnsBody(rows, a0, a1, c, s);
}
void forwardSubstituteTransposed(int q, const double* R, long ld, double* y) {
  WALK_QP_DISPATCH(forwardSubstituteTransposedAvx2(q, R, ld, y))
  forwardSubstituteTransposedBody(q, R, ld, y);
}
void backSubstitute(int q, const double* R, long ld, double* r, double* inv) {
  WALK_QP_DISPATCH(backSubstituteAvx2(q, R, ld, r, inv))
  backSubstituteBody(q, R, ld, r, inv);
}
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
        crow(nmax),
        rinv(nmax),
        H_cached(nmax, nmax),
        J_cached(nmax, nmax),
        C_cached(mmax, nmax),
        Cf(mmax, nmax),
        xf(nmax),
        cxf(mmax) {}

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
  Eigen::VectorXd crow;       // (nmax) a dense row of C, contiguous
  Eigen::VectorXd rinv;       // (nmax) scratch: reciprocals of R's diagonal
  int prev_q = 0;
  int prev_n = -1;
  int prev_m = -1;
  Eigen::MatrixXd H_cached;  // (nmax x nmax) H of the last factorisation
  Eigen::MatrixXd J_cached;  // (nmax x nmax) its L^-T
  int cached_n = -1;         // size of the cached factorisation, -1 for none
  // C of the last row analysis (row_scale, row_nnz, row_index, row_value), kept only with
  // reuse_factorization; its size (cached_cm x cached_cn), -1 for none.
  Eigen::MatrixXd C_cached;  // (mmax x nmax)
  // C in single precision for a first, approximate pricing in larger cold solves with a dense
  // row (built on first use after the row analysis); its choice is confirmed on the data,
  // optimality always decided on the exact C x.
  Eigen::MatrixXf Cf;   // (mmax x nmax)
  Eigen::VectorXf xf;   // (nmax)
  Eigen::VectorXf cxf;  // (mmax)
  bool cf_valid = false;  // Cf holds the current C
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
// Approximate (single precision) pricing from this size m n on (see the main loop).
constexpr int kApproxPricingSize = 2048;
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
  // cx ~ C x in single precision (some row dense).
  void computeCxApprox() {
    w_.xf.head(n_) = w_.x.head(n_).cast<float>();
    sgemvN(m_, n_, w_.Cf.data(), w_.Cf.outerStride(), w_.xf.data(), w_.cxf.data());
    w_.cx.head(m_) = w_.cxf.head(m_).cast<double>();
  }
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
      gemvN(m_, n_, p_.C.data(), p_.C.outerStride(), w_.x.data(), w_.cx.data());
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
  if (!qpCholeskyFactorRegular(L)) return false;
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
    // Pricing weight 1 / |c_j| (|c_j| by a scaled sum when c'c under- or overflows); a zero
    // row gets weight 1, so that a violated one (0 outside [lb, ub]) is picked and found
    // dependent on the empty active set: infeasible.
    const double sq = w_.row_scale[j];
    double norm = std::sqrt(sq);
    if (w_.row_nnz[j] != 0 && !(sq > 0.0 && std::isfinite(sq))) norm = p_.C.row(j).stableNorm();
    w_.row_scale[j] = w_.row_nnz[j] == 0 ? 1.0 : 1.0 / norm;
    if (w_.row_nnz[j] > kSparseRow) {
      w_.row_nnz[j] = -1;
      all_sparse = false;
    }
  }
  w_.all_rows_sparse = all_sparse;
  w_.cf_valid = false;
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
      // d = J' c with c copied to contiguous storage.
      w_.crow.head(n_) = p_.C.row(id).transpose();
      gemvT(n_, n_, w_.J.data(), w_.J.outerStride(), w_.crow.data(), w_.d.data());
    }
  } else {
    d = J.row(id - m_).transpose();
  }
  if (a < 0) d = -d;
  const int nf = n_ - q_;
  const Eigen::Index ldj = w_.J.outerStride();
  if (steps) gemvN(n_, nf, w_.J.data() + q_ * ldj, ldj, w_.d.data() + q_, w_.z.data());
  if (steps && q_ > 0) {
    // r = R^-1 d1.
    for (int i = 0; i < q_; ++i) w_.r[i] = w_.d[i];
    backSubstitute(q_, w_.R.data(), w_.R.outerStride(), w_.r.data(), w_.rinv.data());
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
      const Eigen::Index ldj = w_.J.outerStride();
      if (z_current) {
        tmp = w_.z.head(n_) - beta * w_.J.col(q_).head(n_);
      } else {
        gemvN(n_, nf, J2.data(), ldj, v.data(), tmp.data());
      }
      rank1Update(n_, nf, J2.data(), ldj, tmp.data(), v.data(), 2.0 / vtv);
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
    rotateColumns(n_, w_.J.col(j).data(), w_.J.col(j + 1).data(), c, s);
  }
  --q_;
}

void GoldfarbIdnani::refineOnActiveSet() {
  // x = J1 R^-T b_A - J2 J2' g and u = R^-1 (R^-T b_A + J1' g) (J'HJ = I).
  const Eigen::Index ldj = w_.J.outerStride();
  auto jtg = w_.jtg.head(n_);
  gemvT(n_, n_, w_.J.data(), ldj, p_.g.data(), jtg.data());
  auto y = w_.y.head(n_);
  for (int k = 0; k < q_; ++k) y[k] = rhs(w_.active_id[k], w_.active_sign[k]);
  forwardSubstituteTransposed(q_, w_.R.data(), w_.R.outerStride(), y.data());
  y.tail(n_ - q_) = -jtg.tail(n_ - q_);
  gemvN(n_, n_, w_.J.data(), ldj, y.data(), w_.x.data());
  if (q_ > 0) {
    w_.u.head(q_) = y.head(q_) + jtg.head(q_);
    backSubstitute(q_, w_.R.data(), w_.R.outerStride(), w_.u.data(), w_.rinv.data());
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
  const Eigen::Index ldj = w_.J.outerStride();
  auto x = w_.x.head(n_);
  auto r1 = w_.hx.head(n_);
  auto y = w_.y.head(n_);
  auto jtr = w_.jtg.head(n_);
  auto dx = w_.hh.head(n_);
  // r1 = H x + g - N u, with N u = sum_k u_k a_k n_k; y(0:q) = -(N'x - b_A).
  gemvN(n_, n_, p_.H.data(), p_.H.outerStride(), x.data(), r1.data());
  r1 += p_.g;
  // Many dense active rows: N u and N'x through two contiguous products with all of C (cx as
  // scratch for the row weights, then C x); otherwise row by row (sparse rows by their entries).
  int dense_active = 0;
  for (int k = 0; k < q_; ++k) {
    const int id = w_.active_id[k];
    dense_active += id < m_ && w_.row_nnz[id] < 0;
  }
  const bool full = 8 * dense_active >= m_ && dense_active > 0;
  if (full) {
    auto weights = w_.cx.head(m_);
    weights.setZero();
    for (int k = 0; k < q_; ++k) {
      const int id = w_.active_id[k];
      if (id < m_) weights[id] = w_.active_sign[k] * w_.u[k];
    }
    gemvT(m_, n_, p_.C.data(), p_.C.outerStride(), weights.data(), dx.data());
    r1 -= dx;
    gemvN(m_, n_, p_.C.data(), p_.C.outerStride(), x.data(), w_.cx.data());
  }
  for (int k = 0; k < q_; ++k) {
    const int id = w_.active_id[k];
    const int a = w_.active_sign[k];
    const double ua = a * w_.u[k];
    if (id < m_) {
      if (full) {
        y[k] = rhs(id, a) - a * w_.cx[id];
      } else if (w_.row_nnz[id] >= 0) {
        double v = 0.0;
        for (int e = 0; e < w_.row_nnz[id]; ++e) {
          const int col = w_.row_index[id * kSparseRow + e];
          const double c = w_.row_value[id * kSparseRow + e];
          r1[col] -= ua * c;
          v += c * x[col];
        }
        y[k] = rhs(id, a) - a * v;
      } else {
        r1.noalias() -= ua * p_.C.row(id).transpose();
        y[k] = rhs(id, a) - a * p_.C.row(id).dot(x);
      }
    } else {
      r1[id - m_] -= ua;
      y[k] = rhs(id, a) - a * x[id - m_];
    }
  }
  // Correction: dx = J1 R^-T (-r2) - J2 J2' r1, du = R^-1 (R^-T (-r2) + J1' r1).
  gemvT(n_, n_, w_.J.data(), ldj, r1.data(), jtr.data());
  forwardSubstituteTransposed(q_, w_.R.data(), w_.R.outerStride(), y.data());
  y.tail(n_ - q_) = -jtr.tail(n_ - q_);
  gemvN(n_, n_, w_.J.data(), ldj, y.data(), dx.data());
  x += dx;
  if (q_ > 0) {
    y.head(q_) += jtr.head(q_);
    backSubstitute(q_, w_.R.data(), w_.R.outerStride(), y.data(), w_.rinv.data());
    w_.u.head(q_) += y.head(q_);
  }
}

QpStatus GoldfarbIdnani::run(QpResult& result, bool warm_start, bool h_same, bool c_same) {
  auto x = w_.x.head(n_);
  auto z = w_.z.head(n_);
  auto& state = w_.state;
  const double tol = s_.tolerance;

  const bool hot = warm_start && hotStartPossible(h_same, c_same);
  bool warm_added = false;  // the warm start below re-added the previous active set
  hot_ = hot;
  w_.hot_valid = false;
  w_.hot_count = hot ? w_.hot_count + 1 : 0;
  state.head(m_ + n_).setZero();  // before any exit: finish() reads it
  if (!hot && !factorize(h_same)) {
    x.setZero();
    q_ = 0;
    finish(result, QpStatus::NotConvex);
    return QpStatus::NotConvex;
  }
  if (!c_same) analyseRows();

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
    gemvT(n_, n_, w_.J.data(), w_.J.outerStride(), p_.g.data(), w_.y.data());
    gemvN(n_, n_, w_.J.data(), w_.J.outerStride(), w_.y.data(), x.data());
    x = -x;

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
      warm_added = true;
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
  const bool approx_pricing = !hot && !warm_added && m_ > 0 && !w_.all_rows_sparse &&
                              m_ * n_ >= kApproxPricingSize;
  if (approx_pricing && !w_.cf_valid) {
    w_.Cf.topLeftCorner(m_, n_) = p_.C.cast<float>();
    w_.cf_valid = true;
  }
  for (;;) {
    // Step 1: the most violated constraint (violation scaled by the row norm for the choice).
    // For a larger cold solve with a dense row, first on C x in single precision: a choice
    // confirmed on the data is taken, otherwise (or when that finds nothing) the choice is made
    // on the exact C x. (Not for hot and warm starts, which need few pricings.)
    int p = -1;
    int pa = 0;
    for (bool approx = approx_pricing;; approx = false) {
      if (m_ > 0) {
        if (approx) {
          computeCxApprox();
        } else {
          computeCx();
        }
      }
      p = -1;
      double best = 0.0;
      const int row = m_ > 0 ? mostViolated(m_, p_.lb.data(), p_.ub.data(), w_.cx.data(),
                                            w_.row_scale.data(), state.data(), tol, best)
                             : -1;
      const int bound = mostViolated(n_, p_.lx.data(), p_.ux.data(), x.data(), nullptr,
                                     state.data() + m_, tol, best);
      if (bound >= 0) {
        p = m_ + bound;
        pa = p_.lx[bound] - x[bound] > tol ? +1 : -1;
      } else if (row >= 0) {
        p = row;
        pa = p_.lb[row] - w_.cx[row] > tol ? +1 : -1;
      }
      if (!approx || (p >= 0 && rhs(p, pa) - rowValue(p, pa) > tol)) break;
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
  gemvN(n_, n_, p_.H.data(), p_.H.outerStride(), x.data(), hx.data());
  result.objective = 0.5 * x.dot(hx) + p_.g.dot(x);
  hx += p_.g;
  hx += result.y_bounds;
  double viol = 0.0;
  if (m_ > 0) {
    auto cty = w_.hh.head(n_);
    gemvT(m_, n_, p_.C.data(), p_.C.outerStride(), result.y_constraints.data(), cty.data());
    hx += cty;
    gemvN(m_, n_, p_.C.data(), p_.C.outerStride(), x.data(), w_.cx.data());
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
constexpr double kMaxRowEntry = 1e150;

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
  // Entries of C beyond kMaxRowEntry would overflow the squared norms of the method.
  if ((!h_same && !(p.H.allFinite() && qpHessianSymmetric(p.H))) || !p.g.allFinite() ||
      (!c_same && m > 0 && !(p.C.cwiseAbs().maxCoeff() <= kMaxRowEntry)))
    return false;
  for (Eigen::Index j = 0; j < m; ++j) {
    if (std::isnan(p.lb[j]) || std::isnan(p.ub[j]) || p.lb[j] > p.ub[j]) return false;
    if (p.lb[j] >= s.infinity || p.ub[j] <= -s.infinity) return false;  // as the Ipopt backend
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    if (std::isnan(p.lx[i]) || std::isnan(p.ux[i]) || p.lx[i] > p.ux[i]) return false;
    if (p.lx[i] >= s.infinity || p.ux[i] <= -s.infinity) return false;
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

const char* ActiveSetQpSolver::kernels() { return useAvx2Fma() ? "avx2-fma" : "generic"; }

int ActiveSetQpSolver::maxVariables() const { return static_cast<int>(ws_->x.size()); }
int ActiveSetQpSolver::maxConstraints() const { return static_cast<int>(ws_->cx.size()); }

QpStatus ActiveSetQpSolver::solve(const QpProblemRef& problem, QpResult& result, bool warm_start) {
  bool h_same = false, c_same = false;
  if (!validProblem(problem, maxVariables(), maxConstraints(), settings_, *ws_, h_same, c_same)) {
    // Nothing of an earlier solve may look like the answer: vectors zeroed (not resized: no
    // allocation), objective 0, residuals infinite.
    result.status = QpStatus::InvalidInput;
    result.iterations = 0;
    result.hot_started = false;
    result.objective = 0.0;
    result.kkt_residual = result.primal_residual = kInf;
    result.x.setZero();
    result.y_constraints.setZero();
    result.y_bounds.setZero();
    result.active_constraints.setZero();
    result.active_bounds.setZero();
    ws_->prev_q = 0;
    ws_->hot_valid = false;
    return QpStatus::InvalidInput;
  }
  GoldfarbIdnani gi(problem, settings_, *ws_);
  return gi.run(result, warm_start, h_same, c_same);
}

}  // namespace walk
