#pragma once
// Private to walk::sim: the state behind walk/sim/ode_lcp.hpp that the interposed LCP solver
// (ode_lcp_schur.cpp, built only for ODE 0.16.x double precision) reads and updates.

namespace walk::sim::detail {

/// The switch of walk::sim::setOdeLcpReductionEnabled() (first read: WALK_ODE_LCP).
bool odeLcpReductionSwitchedOn();

/// Counts one LCP solve, reduced or handed to ODE's solver on the whole problem.
void countOdeLcpSolve(bool reduced);

/// Counts one reduced solve in which the box rows were eliminated with the unbounded ones.
void countOdeLcpBoxRowsFree();

}  // namespace walk::sim::detail
