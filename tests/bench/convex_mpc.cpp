// Benchmark of the whole convex MPC call (model, condensing, QP) on the standard problem of
// issue 6: all four feet in stance, trot with the phase cycling, trot after a push; horizons
// 10, 20, 30. Every call is timed individually; the counters report the median and the 99th
// percentile of the per-call times (us), the mean time in condensing and in the QP, the QP size
// and the mean number of active-set changes.
//
//   bench_convex_mpc --benchmark_min_time=2
//
// Consecutive calls see slightly different states (the forward velocity cycles by +-0.01 m/s)
// and, for the trot cases, the next gait phase, so warm starts only help as far as the
// contact pattern repeats.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

#include <walk/planners/convex_mpc.hpp>

#include "planners/test_convex_mpc_standard.hpp"

namespace {

using walk_test::MpcCase;

void BM_ConvexMpc(benchmark::State& state) {
  const int horizon = static_cast<int>(state.range(0));
  const auto which = static_cast<MpcCase>(state.range(1));
  walk::ConvexMpc mpc(walk_test::standardConfig(horizon));
  // One problem per gait phase (10 segments per trot cycle) and per velocity perturbation.
  const int phases = which == MpcCase::AllStance ? 1 : 10;
  const int perturbations = 7;
  std::vector<walk::ConvexMpcProblem> problems;
  for (int p = 0; p < phases; ++p) {
    for (int d = 0; d < perturbations; ++d) {
      auto pb = mpc.makeProblem();
      walk_test::standardProblem(mpc, which, p, pb);
      pb.state(9) += 0.01 * std::sin(1.0 + d);
      problems.push_back(pb);
    }
  }
  // Visit phases in order (the gait advances one segment per call), perturbations interleaved.
  std::vector<int> order;
  for (int i = 0; i < phases * perturbations; ++i)
    order.push_back((i % phases) * perturbations + (i % perturbations));
  auto sol = mpc.makeSolution();
  std::vector<double> times;
  times.reserve(1 << 22);
  double setup = 0.0, qp = 0.0, iterations = 0.0;
  long failures = 0;
  size_t i = 0;
  for (auto _ : state) {
    const auto& pb = problems[order[i % order.size()]];
    const auto t0 = std::chrono::steady_clock::now();
    const walk::QpStatus status = mpc.solve(pb, sol);
    const auto t1 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(sol.first_forces.data());
    if (status != walk::QpStatus::Optimal) ++failures;
    if (times.size() < times.capacity())
      times.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    setup += sol.setup_seconds;
    qp += sol.qp_seconds;
    iterations += sol.qp_iterations;
    ++i;
  }
  std::sort(times.begin(), times.end());
  auto pct = [&](double p) {
    return times.empty() ? 0.0 : times[std::min(times.size() - 1, size_t(p * (times.size() - 1)))];
  };
  state.counters["median_us"] = pct(0.5);
  state.counters["p99_us"] = pct(0.99);
  state.counters["setup_us"] = 1e6 * setup / std::max<size_t>(i, 1);
  state.counters["qp_us"] = 1e6 * qp / std::max<size_t>(i, 1);
  state.counters["qp_iter"] = iterations / std::max<size_t>(i, 1);
  state.counters["n"] = sol.variables;
  state.counters["failures"] = double(failures);
  state.SetLabel(which == MpcCase::AllStance ? "all-stance"
                 : which == MpcCase::Trot    ? "trot"
                                             : "trot-push");
}

BENCHMARK(BM_ConvexMpc)
    ->ArgNames({"horizon", "case"})
    ->ArgsProduct({{10, 20, 30}, {0, 1, 2}})
    ->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
