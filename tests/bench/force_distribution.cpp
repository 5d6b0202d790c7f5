// Contact-force distribution benchmarks. Goals: quadruped, 4 point feet (12 variables), median
// <= 5 us; biped, 2 soles x 4 vertices (24 variables), median <= 15 us. Ipopt on the same.
#include <benchmark/benchmark.h>

#include <array>

#include <walk/core/wrench/contact_force_distribution.hpp>

namespace {

using walk::ContactForceDistribution;
using walk::ContactForceDistributionSettings;
using walk::ContactForces;
using walk::QpBackend;
using Vector6 = Eigen::Matrix<double, 6, 1>;

std::array<walk::ContactPoint, 4> feet() {
  std::array<walk::ContactPoint, 4> f;
  const double x = 0.19, y = 0.11, z = -0.3;
  const Eigen::Vector3d p[4] = {{x, -y, z}, {x, y, z}, {-x, -y, z}, {-x, y, z}};
  for (int i = 0; i < 4; ++i) {
    f[i].position = p[i];
    f[i].mu = 0.4;
    f[i].f_max = 120.0;
  }
  return f;
}

std::array<walk::SurfaceContact, 2> soles() {
  std::array<walk::SurfaceContact, 2> s;
  for (int k = 0; k < 2; ++k) {
    s[k].position = Eigen::Vector3d(0.02, k == 0 ? -0.1 : 0.1, -0.8);
    s[k].mu = 0.7;
    s[k].f_max = 1000.0;
    s[k].vertices = walk::SurfaceContact::rectangle(0.22, 0.12);
  }
  return s;
}

ContactForceDistributionSettings settingsFor(bool ipopt, bool warm) {
  ContactForceDistributionSettings s;
  s.backend = ipopt ? QpBackend::Ipopt : QpBackend::ActiveSet;
  s.warm_start = warm;
  return s;
}

// Counters of the last solve; an error unless it was optimal.
void report(benchmark::State& state, const ContactForces& out) {
  state.counters["qp_iterations"] = out.iterations;
  state.counters["variables"] = out.variables;
  if (out.status != walk::QpStatus::Optimal) state.SkipWithError("not optimal");
}

// Desired wrench alternating between two nearby values (a control loop's consecutive ticks),
// with a moment that makes some pyramid rows active.
void BM_QuadrupedBalance(benchmark::State& state) {
  const bool ipopt = state.range(0) != 0, warm = state.range(1) != 0;
  const auto f = feet();
  ContactForceDistribution dist(4, settingsFor(ipopt, warm));
  ContactForces out;
  Vector6 b1, b2;
  b1 << 20, -5, 90, 4, -6, 1;
  b2 << 21, -5, 89, 4.2, -6, 1;
  const walk::BalanceWeights w;
  bool flip = false;
  for (auto _ : state) {
    dist.solveBalance({.points = f}, flip ? b2 : b1, w, out);
    flip = !flip;
    benchmark::DoNotOptimize(out.point_forces.data());
  }
  report(state, out);
}

void BM_QuadrupedPassivity(benchmark::State& state) {
  const bool ipopt = state.range(0) != 0, warm = state.range(1) != 0;
  const auto f = feet();
  ContactForceDistribution dist(4, settingsFor(ipopt, warm));
  ContactForces out;
  const walk::PassivityWeights w;
  bool flip = false;
  for (auto _ : state) {
    dist.solvePassivity({.points = f}, {20, -5, flip ? 90.0 : 89.0}, {4, -6, 1}, w, out);
    flip = !flip;
    benchmark::DoNotOptimize(out.point_forces.data());
  }
  report(state, out);
}

void BM_BipedSoles(benchmark::State& state) {
  const bool ipopt = state.range(0) != 0, warm = state.range(1) != 0;
  const auto s = soles();
  ContactForceDistribution dist(8, settingsFor(ipopt, warm));
  ContactForces out;
  const walk::PassivityWeights w;
  bool flip = false;
  for (auto _ : state) {
    dist.solvePassivity({.surfaces = s}, {150, -60, flip ? 600.0 : 590.0}, {45, -50, 20}, w, out);
    flip = !flip;
    benchmark::DoNotOptimize(out.vertex_forces.data());
  }
  report(state, out);
}

}  // namespace

// Args: {ipopt, warm_start}
BENCHMARK(BM_QuadrupedBalance)->ArgNames({"ipopt", "warm"})->Args({0, 1})->Args({0, 0})->Args({1, 0})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_QuadrupedPassivity)->ArgNames({"ipopt", "warm"})->Args({0, 1})->Args({0, 0})->Args({1, 0})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_BipedSoles)->ArgNames({"ipopt", "warm"})->Args({0, 1})->Args({0, 0})->Args({1, 0})->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
