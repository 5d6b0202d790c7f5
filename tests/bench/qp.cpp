// Dense QP benchmarks: the Goldfarb-Idnani active-set solver (cold and warm) against Ipopt on
// the same seeded random problems. Goal: 60 variables, 100 inequalities, median <= 30 us.
#include <benchmark/benchmark.h>

#include <random>

#include <walk/core/qp/qp_solver.hpp>

#include "core/test_qp_random.hpp"

namespace {

using walk::QpResult;
using walk::QpStatus;

// The benchmark problem: n variables, m one-sided inequalities C x <= ub and no bounds
// (range(2) = 0, the "60 variables and 100 inequalities"), or in addition box bounds on
// half of the variables and a gradient three times larger (range(2) = 1, "hard": almost n
// constraints active). Two slightly different copies so that a warm start re-solves a perturbed
// problem, as in a control loop. What differs between the copies (`perturb`):
//   0: g (1e-2 N(0,1) per entry) and ub (1e-3 N(0,1) per row); H and C bit-identical: the MPC /
//      force-distribution case, served by the hot start (kept factorisation of the active set);
//   1: as 0, and every entry of C by 1e-6 N(0,1): the warm start re-adds the previous active set
//      to a fresh factorisation (H's factor still re-used);
//   2: as 1, and H by 1e-6 N(0,1) (kept symmetric, positive definite): H refactorised as well.
struct Pair {
  walk::test::RandomQp a, b;
};

Pair makePair(int n, int m, unsigned seed, bool hard, int perturb = 0) {
  walk::test::RandomQpOptions o;
  o.only_upper = true;
  o.bound_fraction = hard ? 0.5 : 0.0;
  o.gradient_scale = hard ? 3.0 : 1.0;
  Pair p{walk::test::makeRandomQp(n, m, seed, o), {}};
  p.b = p.a;
  std::mt19937 rng(seed + 1000);
  std::normal_distribution<double> N(0.0, 1.0);
  for (int i = 0; i < n; ++i) p.b.g[i] += 1e-2 * N(rng);
  for (int j = 0; j < m; ++j) p.b.ub[j] += 1e-3 * N(rng);
  if (perturb >= 1) {
    for (int j = 0; j < m; ++j)
      for (int i = 0; i < n; ++i) p.b.C(j, i) += 1e-6 * N(rng);
  }
  if (perturb >= 2) {
    for (int i = 0; i < n; ++i)
      for (int k = 0; k <= i; ++k) p.b.H(i, k) = p.b.H(k, i) = p.b.H(k, i) + 1e-6 * N(rng);
  }
  return p;
}

void counters(benchmark::State& state, const QpResult& r, int n, int m) {
  state.counters["n"] = n;
  state.counters["m"] = m;
  state.counters["qp_iterations"] = r.iterations;
  state.counters["hot_started"] = r.hot_started;
  state.counters["active"] = static_cast<double>((r.active_constraints.array() != 0).count() +
                                                 (r.active_bounds.array() != 0).count());
}

// Alternates solver between the two problems of p (after one untimed solve of the first);
// warm_start as given.
void solveAlternating(benchmark::State& state, walk::QpSolver& solver, const Pair& p,
                      bool warm_start) {
  const int n = static_cast<int>(p.a.g.size()), m = static_cast<int>(p.a.C.rows());
  QpResult r;
  if (solver.solve(p.a.ref(), r) != QpStatus::Optimal) state.SkipWithError("not optimal");
  bool flip = false;
  for (auto _ : state) {
    solver.solve(flip ? p.b.ref() : p.a.ref(), r, warm_start);
    flip = !flip;
    benchmark::DoNotOptimize(r.x.data());
  }
  counters(state, r, n, m);
}

void BM_ActiveSetCold(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0)), m = static_cast<int>(state.range(1));
  walk::QpSettings settings;
  settings.reuse_factorization = state.range(3) != 0;
  walk::ActiveSetQpSolver solver(n, m, settings);
  solveAlternating(state, solver, makePair(n, m, 42, state.range(2) != 0), false);
}

void BM_ActiveSetWarm(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0)), m = static_cast<int>(state.range(1));
  walk::ActiveSetQpSolver solver(n, m);
  solveAlternating(state, solver,
                   makePair(n, m, 42, state.range(2) != 0, static_cast<int>(state.range(3))),
                   true);
}

void BM_Ipopt(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0)), m = static_cast<int>(state.range(1));
  walk::IpoptQpSolver solver(n, m);
  solveAlternating(state, solver, makePair(n, m, 42, state.range(2) != 0), false);
}

}  // namespace

// Args: {n, m, hard} (and for the cold solve: reuse of the factorisation of the unchanged H;
// 0 = factorise H on every solve).
BENCHMARK(BM_ActiveSetCold)
    ->ArgNames({"n", "m", "hard", "reuse"})
    ->Args({60, 100, 0, 0})->Args({60, 100, 0, 1})->Args({60, 100, 1, 0})->Args({60, 100, 1, 1})
    ->Args({12, 20, 0, 1})->Args({30, 60, 0, 1})->Args({150, 300, 0, 1})
    ->Unit(benchmark::kMicrosecond);
// Warm: {n, m, hard, perturb} (perturb: what differs between the two alternating problems,
// see makePair; 0 = g and ub only, the hot-start case).
BENCHMARK(BM_ActiveSetWarm)
    ->ArgNames({"n", "m", "hard", "perturb"})
    ->Args({60, 100, 0, 0})->Args({60, 100, 1, 0})->Args({12, 20, 0, 0})->Args({30, 60, 0, 0})
    ->Args({150, 300, 0, 0})
    ->Args({60, 100, 0, 1})->Args({60, 100, 1, 1})->Args({60, 100, 0, 2})
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Ipopt)
    ->ArgNames({"n", "m", "hard"})
    ->Args({60, 100, 0})->Args({60, 100, 1})->Args({12, 20, 0})
    ->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
