#pragma once
/// \file
/// Dense convex QP solvers behind one interface: the Goldfarb-Idnani dual active-set method
/// (walk's own, allocation-free after construction) and Ipopt (independent reference).
///
/// Both solve the problem of qp_problem.hpp:
///   minimise 1/2 x'Hx + g'x  subject to  lb <= Cx <= ub,  lx <= x <= ux,
/// with H (n x n) symmetric positive definite, C (m x n), equalities as lb = ub.

#include <memory>
#include <string>

#include <Eigen/Core>

#include <walk/core/qp/qp_problem.hpp>

namespace walk {

/// Which QP backend to use (config key `qp_backend: active_set | ipopt`).
enum class QpBackend {
  ActiveSet,  ///< ActiveSetQpSolver: Goldfarb-Idnani dual active set
  Ipopt,      ///< IpoptQpSolver: interior point through Ipopt (reference; allocates)
};

/// Parse "active_set" or "ipopt"; throws walk::Error naming the value otherwise.
QpBackend parseQpBackend(const std::string& name);
/// "active_set" or "ipopt".
const char* toString(QpBackend backend);

/// Settings shared by the backends.
struct QpSettings {
  /// Active-set backend: maximum number of inequality active-set changes (each constraint
  /// added or dropped counts one) per solve; equalities are always added first (and counted in
  /// QpResult::iterations). Ipopt backend: Ipopt's max_iter.
  int max_iterations = 1000;
  /// Primal feasibility tolerance, absolute, in the units of each constraint row: the solve
  /// stops when no constraint or bound is violated by more than this. Ipopt backend: its
  /// constr_viol_tol; Ipopt's optimality tol is 1e-3 of this value.
  double tolerance = 1e-9;
  /// Active-set backend: a constraint normal n is taken as linearly dependent on the active
  /// normals when the part of J'n outside the active span is below this fraction of |J'n|
  /// (J = L^-T, H = LL'; the sine of the angle between n and the active span in the H^-1 metric).
  double dependence_tolerance = 1e-12;
  /// Bounds with magnitude at or above this value are treated as infinite: an upper bound at
  /// or above it (a lower one at or below minus it) is no bound, a lower bound at or above it
  /// (an upper one at or below minus it) is invalid input.
  double infinity = 1e20;
  /// Active-set backend: keep H and its factor J = L^-T from the last solve and skip the
  /// O(n^3) factorisation when the next H is bit-identical (costs 2 n^2 memory and an n^2
  /// comparison per solve); likewise keep C (m n memory, an m n comparison) and its row
  /// analysis. Required for the hot start (see ActiveSetQpSolver).
  bool reuse_factorization = true;
};

/// Values of QpResult::active_constraints and QpResult::active_bounds.
namespace qp_active {
inline constexpr int kInactive = 0;   ///< not in the active set
inline constexpr int kLower = -1;     ///< lower side active (row = lb, or x_i = lx_i)
inline constexpr int kUpper = 1;      ///< upper side active (row = ub, or x_i = ux_i)
inline constexpr int kEquality = 2;   ///< equality (lb = ub) in the active set
}  // namespace qp_active

/// Abstract dense QP solver. A solver is built for a maximum problem size; solve() accepts any
/// problem up to that size. Multiplier sign convention of qp_problem.hpp: stationarity
/// H x + g + C' y_constraints + y_bounds = 0, y > 0 at an active upper side, y < 0 at a lower.
class QpSolver {
 public:
  virtual ~QpSolver() = default;

  /// Solve `problem` into `result` (its vectors are resized to n / m only if their size differs,
  /// so reusing one QpResult for same-sized problems allocates nothing). With warm_start the
  /// active set of the previous solve of a problem of the same size (n, m) is re-used as the
  /// starting guess; the solution does not depend on it. Never throws, never returns NaN: an
  /// infeasible or ill-posed problem returns its status with a finite x.
  virtual QpStatus solve(const QpProblemRef& problem, QpResult& result, bool warm_start = false) = 0;

  /// Largest number of variables n this solver accepts.
  virtual int maxVariables() const = 0;
  /// Largest number of general constraints m (rows of C) this solver accepts.
  virtual int maxConstraints() const = 0;
};

/// Goldfarb-Idnani (1983) dual active-set method for strictly convex QPs.
///
/// Starts at the unconstrained minimum x = -H^-1 g using H = LL' and J = L^-T, adds equalities,
/// then repeatedly the most violated constraint (two-sided rows and bounds as pairs of one-sided
/// constraints, at most one side active), keeping the QR factorisation J'N = [R; 0] of the active
/// normals N up to date (a Householder reflection when a constraint is added, Givens rotations
/// when one is dropped); an active constraint whose multiplier would turn negative is dropped.
/// The dual objective rises monotonically; an unbounded dual step (no blocking multiplier, new
/// normal dependent on the active ones) proves infeasibility. Linearly dependent equalities are
/// skipped if consistent (else infeasible). The final point and multipliers are recomputed from
/// the active set with one step of iterative refinement. Rows of C with at most 4 nonzeros
/// (friction pyramids) are handled as sparse rows.
///
/// Warm start (solve(..., warm_start = true)), two forms:
/// - Hot start, when QpSettings::reuse_factorization is set, the previous solve (same n, m)
///   ended optimal or at the iteration limit, H and C are bit-identical to it and the rows /
///   bounds with lb = ub are the same: the factors J, R of the previous final active set depend
///   only on H and the active rows, so they are kept. The point and multipliers of the
///   equality-constrained problem on that set are recomputed for the new g and bounds (O(n^2)),
///   sides whose bound became infinite and inequalities with a negative multiplier are dropped
///   (Givens update, then re-solve), and the dual iterations resume. The MPC / force
///   distribution case (only g and bounds change). Every 64th consecutive hot start is replaced
///   by the form below to bound rounding drift in the updated factors. QpResult::hot_started.
/// - Otherwise the previous active set is added to a fresh factorisation (O(n^2) per
///   constraint), the equality-constrained point computed, and constraints with negative
///   multipliers dropped before the dual iterations resume.
/// A warm start from an IterationLimit solve resumes from its active set only: the constraint
/// being added when the limit struck and its multiplier are not kept, so repeated warm solves
/// with a small max_iterations need not make progress (they can alternate between two sets);
/// give such a solve more iterations or solve cold.
/// Cost per solve: one Cholesky factorisation (n^3/3) and one triangular inverse (n^3/6), skipped
/// when H is bit-identical to the previous solve's (QpSettings::reuse_factorization), then
/// O(n^2 + m n) per active-set change; the row analysis of C (norms, sparse rows) is skipped as
/// well when C is bit-identical. All workspace is allocated in the constructor.
class ActiveSetQpSolver final : public QpSolver {
 public:
  /// Workspace for problems with at most max_variables variables and max_constraints rows of C.
  /// Throws walk::Error if a size is negative or max_variables is 0.
  ActiveSetQpSolver(int max_variables, int max_constraints, QpSettings settings = {});
  ~ActiveSetQpSolver() override;
  ActiveSetQpSolver(const ActiveSetQpSolver&) = delete;
  ActiveSetQpSolver& operator=(const ActiveSetQpSolver&) = delete;

  QpStatus solve(const QpProblemRef& problem, QpResult& result, bool warm_start = false) override;
  int maxVariables() const override;
  int maxConstraints() const override;

  const QpSettings& settings() const { return settings_; }

  /// The dense kernels solve() uses: "avx2-fma" on x86-64 CPUs with AVX2 and FMA, else
  /// "generic" (Eigen). The environment variable WALK_QP_KERNELS=generic, read at the first
  /// use, forces the generic ones. Results agree to rounding.
  static const char* kernels();

  struct Workspace;  ///< preallocated buffers (active_set_qp_solver.cpp)

 private:
  QpSettings settings_;
  std::unique_ptr<Workspace> ws_;
};

/// Ipopt (interior point, MUMPS) on the same problem, through a TNLP with constant Jacobian and
/// Hessian. Allocates on every solve; meant as the independent reference and as a user-selectable
/// backend. warm_start starts Ipopt from the previous primal solution (same n, m). Its active set
/// is approximate: a side within 1e-6 (relative) of the solution is reported active.
class IpoptQpSolver final : public QpSolver {
 public:
  IpoptQpSolver(int max_variables, int max_constraints, QpSettings settings = {});
  ~IpoptQpSolver() override;
  IpoptQpSolver(const IpoptQpSolver&) = delete;
  IpoptQpSolver& operator=(const IpoptQpSolver&) = delete;

  QpStatus solve(const QpProblemRef& problem, QpResult& result, bool warm_start = false) override;
  int maxVariables() const override;
  int maxConstraints() const override;

  struct Impl;  ///< Ipopt application and TNLP (ipopt_qp_solver.cpp)

 private:
  std::unique_ptr<Impl> impl_;
};

/// Build a solver of the given backend for the given maximum sizes.
std::unique_ptr<QpSolver> makeQpSolver(QpBackend backend, int max_variables, int max_constraints,
                                       QpSettings settings = {});

}  // namespace walk
