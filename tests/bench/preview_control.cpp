// Preview-control pattern generation speed (goals from issue 4):
//   - a 20-step plan (about 24 s at T = 5 ms, 1.6 s preview): generation without output,
//     goal <= 0.5 ms median (BM_Generate20Steps);
//   - the preview sum by the backward recursion against the direct O(N) sum
//     (BM_PreviewSum/recursion vs BM_PreviewSum/direct, and the whole CoM generation with each);
//   - the whole walk-pattern process writing CSV, goal <= 30 ms (BM_WalkPatternProcess).
// Run: build/bin/bench_preview_control --benchmark_repetitions=10
// --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <climits>
#include <cstdio>
#include <fstream>
#include <string>

#include "walk/planners/footstep_plan.hpp"
#include "walk/planners/walking_pattern.hpp"
#include "walk/planners/zmp_reference.hpp"

extern char** environ;

namespace {

walk::FootstepPlan plan20() { return walk::straightFootstepPlan(20, 0.2, 0.2); }

void BM_Generate20Steps(benchmark::State& state) {
  walk::WalkingPatternGenerator generator(plan20());
  for (auto _ : state) {
    generator.generate();
    benchmark::DoNotOptimize(generator.pattern().com_position.data());
    benchmark::ClobberMemory();
  }
  state.counters["samples"] = static_cast<double>(generator.samples());
}
BENCHMARK(BM_Generate20Steps)->Unit(benchmark::kMicrosecond);

void BM_GenerateCom20Steps(benchmark::State& state) {
  walk::WalkingPatternGenerator generator(plan20());
  for (auto _ : state) {
    generator.generateCom();
    benchmark::DoNotOptimize(generator.pattern().com_position.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_GenerateCom20Steps)->Unit(benchmark::kMicrosecond);

// CoM generation of both axes with the preview sum evaluated directly (the O(N) reference):
// the same work as BM_GenerateCom20Steps except for the preview sum.
void BM_GenerateComDirectSum20Steps(benchmark::State& state) {
  const walk::FootstepPlan plan = plan20();
  walk::WalkingPatternGenerator generator(plan);
  const walk::PreviewController& controller = generator.controller();
  const walk::StepSchedule& schedule = generator.schedule();
  const Eigen::Index n = generator.samples();
  Eigen::Matrix2Xd zmp_ref(2, n);
  Eigen::VectorXd ref(n), sums(n), zmp(n), jerk(n);
  Eigen::Matrix3Xd states(3, n);
  for (auto _ : state) {
    walk::sampleZmpReference(schedule, plan.sample_period, zmp_ref);
    for (int axis = 0; axis < 2; ++axis) {
      ref = zmp_ref.row(axis).transpose().array() - zmp_ref(axis, 0);
      controller.previewSumsDirect(ref, sums);
      controller.track(ref, sums, Eigen::Vector3d::Zero(), states, zmp, jerk);
    }
    benchmark::DoNotOptimize(states.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_GenerateComDirectSum20Steps)->Unit(benchmark::kMicrosecond);

// The preview sum alone, one axis: arg 0 = backward recursion, 1 = direct sum.
void BM_PreviewSum(benchmark::State& state) {
  const walk::FootstepPlan plan = plan20();
  walk::WalkingPatternGenerator generator(plan);
  generator.generateCom();
  const Eigen::VectorXd ref = generator.pattern().zmp_reference.row(1).transpose();
  Eigen::VectorXd sums(ref.size());
  const bool direct = state.range(0) == 1;
  for (auto _ : state) {
    if (direct) {
      generator.controller().previewSumsDirect(ref, sums);
    } else {
      generator.controller().previewSums(ref, sums);
    }
    benchmark::DoNotOptimize(sums.data());
    benchmark::ClobberMemory();
  }
  state.SetLabel(direct ? "direct O(N)" : "recursion O(1)");
}
BENCHMARK(BM_PreviewSum)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

std::string programPath() {
  char buf[PATH_MAX];
  const ssize_t len = readlink("/proc/self/exe", buf, sizeof(buf) - 1);
  if (len <= 0) return "walk-pattern";
  std::string self(buf, static_cast<std::size_t>(len));
  return self.substr(0, self.rfind('/')) + "/walk-pattern";
}

// The whole process: start walk-pattern on the 20-step plan file, write the CSV, exit.
void BM_WalkPatternProcess(benchmark::State& state) {
  const std::string program = programPath();
  const std::string dir = "/tmp/walk_bench_preview_" + std::to_string(getpid());
  const std::string plan_file = dir + ".yaml";
  const std::string csv_file = dir + ".csv";
  std::ofstream(plan_file) << walk::footstepPlanToYaml(plan20());
  std::string a0 = program, a1 = plan_file, a2 = "--out", a3 = csv_file;
  char* argv[] = {a0.data(), a1.data(), a2.data(), a3.data(), nullptr};
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  for (auto _ : state) {
    pid_t pid = 0;
    if (posix_spawn(&pid, program.c_str(), &actions, nullptr, argv, environ) != 0) {
      state.SkipWithError(("cannot start " + program).c_str());
      break;
    }
    int status = 0;
    waitpid(pid, &status, 0);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
      state.SkipWithError("walk-pattern failed");
      break;
    }
  }
  posix_spawn_file_actions_destroy(&actions);
  std::remove(plan_file.c_str());
  std::remove(csv_file.c_str());
}
BENCHMARK(BM_WalkPatternProcess)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
