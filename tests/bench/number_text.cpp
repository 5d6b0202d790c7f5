// Text for doubles in the CSV logs: walk::text::writeGeneral ("%.9g" byte for byte) against
// shortest round-trip std::to_chars (what the logs wrote before) and snprintf("%.9g").
//
//   bench_number_text --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// Values: a robot log's mix, N(0, 1) x 10^U(-6, 3); time per number (1024 per iteration).
#include <benchmark/benchmark.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include <walk/core/text/number_text.hpp>

namespace {

std::vector<double> logLikeValues() {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> N(0.0, 1.0);
  std::uniform_real_distribution<double> E(-6.0, 3.0);
  std::vector<double> v(1024);
  for (double& x : v) x = N(rng) * std::pow(10.0, E(rng));
  return v;
}

template <typename Write>
void run(benchmark::State& state, Write write) {
  const std::vector<double> values = logLikeValues();
  char buf[64];
  std::size_t chars = 0;
  for (auto _ : state) {
    for (double v : values) {
      chars += static_cast<std::size_t>(write(buf, v) - buf);
      benchmark::DoNotOptimize(buf);
    }
  }
  benchmark::DoNotOptimize(chars);
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(values.size()));
}

void BM_WriteGeneral(benchmark::State& state) {
  const int digits = static_cast<int>(state.range(0));
  run(state, [digits](char* b, double v) { return walk::text::writeGeneral(b, v, digits); });
}
void BM_ToCharsShortest(benchmark::State& state) {
  run(state, [](char* b, double v) { return std::to_chars(b, b + 64, v).ptr; });
}
void BM_ToCharsGeneral(benchmark::State& state) {
  const int digits = static_cast<int>(state.range(0));
  run(state, [digits](char* b, double v) {
    return std::to_chars(b, b + 64, v, std::chars_format::general, digits).ptr;
  });
}
void BM_Snprintf(benchmark::State& state) {
  const int digits = static_cast<int>(state.range(0));
  run(state, [digits](char* b, double v) { return b + std::snprintf(b, 64, "%.*g", digits, v); });
}

}  // namespace

BENCHMARK(BM_WriteGeneral)->ArgName("digits")->Arg(6)->Arg(9)->Arg(12)->Arg(15);
BENCHMARK(BM_ToCharsShortest);
BENCHMARK(BM_ToCharsGeneral)->ArgName("digits")->Arg(9);
BENCHMARK(BM_Snprintf)->ArgName("digits")->Arg(9);

BENCHMARK_MAIN();
