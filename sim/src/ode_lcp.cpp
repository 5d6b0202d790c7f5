// walk/sim/ode_lcp.hpp: the switch and the counts of the reduced LCP solve (the solver itself
// is ode_lcp_schur.cpp, compiled when WALK_SIM_ODE_LCP_REDUCTION is 1).
#include "walk/sim/ode_lcp.hpp"

#include <atomic>
#include <cstdlib>
#include <cstring>

#include "ode_lcp_counts.hpp"

#ifndef WALK_SIM_ODE_LCP_REDUCTION
#define WALK_SIM_ODE_LCP_REDUCTION 0
#endif

namespace walk::sim {
namespace {

std::atomic<std::int64_t> g_reduced{0};
std::atomic<std::int64_t> g_full{0};
std::atomic<std::int64_t> g_box_rows_free{0};

// The switch, initialised from the environment at its first use.
std::atomic<bool>& switchedOn() {
  static std::atomic<bool> on{[] {
    const char* v = std::getenv("WALK_ODE_LCP");
    return !(v && std::strcmp(v, "dantzig") == 0);
  }()};
  return on;
}

}  // namespace

bool odeLcpReductionCompiled() { return WALK_SIM_ODE_LCP_REDUCTION != 0; }

bool odeLcpReductionEnabled() {
  return odeLcpReductionCompiled() && switchedOn().load(std::memory_order_relaxed);
}

void setOdeLcpReductionEnabled(bool enabled) {
  switchedOn().store(enabled, std::memory_order_relaxed);
}

OdeLcpCounts odeLcpCounts() {
  return {g_reduced.load(std::memory_order_relaxed), g_full.load(std::memory_order_relaxed),
          g_box_rows_free.load(std::memory_order_relaxed)};
}

namespace detail {

bool odeLcpReductionSwitchedOn() { return switchedOn().load(std::memory_order_relaxed); }

void countOdeLcpSolve(bool reduced) {
  (reduced ? g_reduced : g_full).fetch_add(1, std::memory_order_relaxed);
}

void countOdeLcpBoxRowsFree() { g_box_rows_free.fetch_add(1, std::memory_order_relaxed); }

}  // namespace detail
}  // namespace walk::sim
