#pragma once
/// \file
/// The reduced LCP solve of StepMethod::Dantzig (dWorldStep): whether it is built in, a switch,
/// and how many of ODE's LCP solves it took.
///
/// dWorldStep hands its whole constraint problem to ODE's Dantzig solver: the mixed LCP
///   A x = b + w,   lo <= x <= hi (the bounds of row i scaled by x[findex[i]] for friction),
/// A = J M^-1 J' + CFM (m x m, positive definite with a positive CFM). For a legged robot most
/// rows are the unbounded equality rows of the joints (U: lo = -inf, hi = +inf, no friction
/// index; 5 of a hinge's rows), the rest are the bounded rows (B: contacts, joint motors and
/// limits). With w_U = 0,
///   x_U = A_UU^-1 (b_U - A_UB x_B),
/// and x_B solves the LCP of the same bounds and friction indices with the Schur complement
///   S = A_BB - A_BU A_UU^-1 A_UB,   r = b_B - A_BU A_UU^-1 b_U.
/// walk::sim factors A_UU with a sparse Cholesky factor (the rows of a joint as one dense
/// block, blocks in minimum-degree order, the symbolic factor kept while the rows and the
/// coupling of the blocks stay) and runs ODE's own Dantzig solver on S, r only.
///
/// Free box rows. A row with fixed finite bounds (a joint motor's force limit, no friction row
/// scaled by it) whose solution lies within its bounds has w = 0 there, like an unbounded
/// row. So each solve first takes the box rows into U as well; when the solution
/// of that problem has every box row within its bounds, it satisfies the whole LCP and is
/// its (unique) solution; otherwise the solve is repeated with U = the unbounded rows only.
/// For the walking biped the servos are within their limits on nearly every step, and the
/// Dantzig pivoting runs on the contact rows alone (the biped: 9..24 of 84..96 rows, against
/// 24..36 without the motors; the real-time factor of a walk about 2x that of ODE's solver).
///
/// Exactness: it is the same problem with one solution (A positive definite), so the result
/// is ODE's up to round-off (a different factorisation and pivot order), and the simulated
/// trajectories agree to round-off (3 s of biped walking and 1.5 s of quadruped trotting end
/// 1.7e-15 and 2.5e-15 m apart, 0.5 s of the biped with its motors at their limits 1.3e-13 m;
/// the test, tests/sim/test_ode_lcp_reduction.cpp, allows 1e-9 m).
/// It is not bit-identical to ODE's solver: a run that depends on the last bit (a chaotic
/// fall) may take another course.
///
/// Limits:
///   - It replaces ODE 0.16's internal function dxSolveLCP (src/lcp.h) by ELF symbol
///     interposition (libwalk_sim comes before libode in the symbol lookup order) and reaches
///     ODE's own solver with dlsym(RTLD_NEXT). This is tied to ODE 0.16's internal signature
///     and its b/x, lo/hi pair layout: it is compiled only when the ODE found at configure time
///     is 0.16.x in double precision (sim/CMakeLists.txt, option WALK_ODE_LCP_REDUCTION);
///     otherwise ODE's solver runs unchanged and both counts stay 0.
///   - If the interposition does not take effect (ODE linked statically or with its internal
///     symbols hidden, or libode ahead of libwalk_sim in the lookup order), ODE's solver runs
///     on the whole problem and both counts stay 0. If it takes effect but ODE's own solver
///     cannot be found, the process stops with a message (nothing could solve the step).
///   - A solve falls back to ODE's solver on the whole problem (counted as full) when the
///     reduction does not apply: no unbounded or no bounded rows (e.g. free bodies on the
///     terrain), a friction index into an unbounded row, a caller that asks for w, an unbounded
///     row among ODE's first nub rows that is not +-inf, a non-positive Cholesky pivot; and
///     when the reduction is switched off.
///   - StepMethod::QuickStep (dWorldQuickStep) never calls the LCP solver: neither count
///     changes.
///
/// The environment variable WALK_ODE_LCP=dantzig switches the reduction off for the process
/// (read once, at the first use); setOdeLcpReductionEnabled() overrides it.

#include <cstdint>

namespace walk::sim {

/// Solves of ODE's LCP seen by walk::sim since the process started (all threads, all worlds).
struct OdeLcpCounts {
  std::int64_t reduced = 0;  ///< solved with the Schur reduction
  std::int64_t full = 0;     ///< handed to ODE's solver on the whole problem
  /// Of the reduced solves, those in which the box rows (joint motors) came out within their
  /// bounds with the unbounded ones, and so were eliminated with them.
  std::int64_t box_rows_free = 0;
};

/// True when this build of walk::sim contains the reduction (ODE 0.16.x, double precision).
bool odeLcpReductionCompiled();

/// True when the reduction is compiled and switched on (WALK_ODE_LCP=dantzig switches it off).
bool odeLcpReductionEnabled();

/// Switches the reduction on or off for every world of the process from the next LCP solve on
/// (no effect when it is not compiled). A step in flight in another thread may still use the
/// previous setting.
void setOdeLcpReductionEnabled(bool enabled);

/// The counts so far (relaxed atomic reads; take differences around the steps of interest).
OdeLcpCounts odeLcpCounts();

}  // namespace walk::sim
