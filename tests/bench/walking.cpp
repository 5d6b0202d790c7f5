// The `walking` controller (runner/walking_controller.hpp) on the shipped biped walking the
// default plan in ODE (sim/scenarios/biped_walk.yaml): the cost of one 1 kHz control tick
// (pattern lookup + state observer + stabilizer + swing feet and touch-down + feed-forward +
// whole-body IK) per pattern generator (and with dcm_feedback, whose desired ZMP the CoM-ZMP
// admittance tracks, runner/zmp_tracking.hpp), during single support, and the real-time factor
// of 4 s of the walk with the controller in the loop.
//
//   bench_walking --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// Goals (issue 12): 50 us per tick including whole-body IK; real-time factor 20x (both met).
//
// tick/<generator>: one sample taken at mid single support of the first step (0.4 s into it,
// the swing foot in the air), update() repeated on it; the IK is warm-started from the previous
// solution of the same sample, so this is the cost of a converged tick (as bench_balance).
// tick_in_loop/<generator>: every tick of single support of the walk as the loop runs it
// (targets moving, IK warm-started from the last tick), timed one by one in thread CPU time
// (manual time); the simulation between the ticks is not timed. The walk is restarted when it
// ends.
// real_time_factor/<generator>: 4 s of the walk (no log); rtf_cpu = simulated s per CPU s,
// controller_share = the controller's part of the run's CPU time (the rest is the simulation:
// ODE, sensors, actuators, scoring).
//
// Measured 11:44 UTC on the shared 2-core machine (load average 3.6), medians of 5 (CPU time):
// tick 28.6 us (preview) / 30.5 us (dcm); tick_in_loop 38.8 us / 33.4 us: the 50 us goal is met.
// Real-time factor 6.4x (preview) / 6.9x (dcm), controller 26-27 % of it (at load 3.4 a single
// repetition gave 9.2x): the 20x goal is not met, and cannot be by the controller alone (without
// it the walk would run at ~1 / (1 - 0.26) = 1.36 times the speed). Where a step of the walk
// goes (callgrind, walk-sim run sim/scenarios/biped_walk.yaml --set duration=3 --no-log: 1.8 M
// instructions per 1 ms step): ODE's dWorldStep 78 % (the Dantzig LCP 69 %: dLCP::solve1 48 %,
// its LDLT factorisation 8 %), the walking controller 19 % (whole-body IK 12 %, of it the leg
// IK 10 %; state observer 6 %), sensors, actuators, scoring and the rest 3 %. The former
// QuickStep setting (8 sweeps, sor 1.0, warm start 0.9) runs ~2.6x faster but does not walk
// the plan (the controller stops at 3.2 s, CoM off the pattern).
// On a quiet machine (13:24 UTC, load average 0.9, medians of 5): tick 22.3 us / 22.7 us,
// tick_in_loop 32.6 us / 32.6 us, real-time factor 8.8x / 8.8x, controller 26 % of it.
// With the dcm_feedback variants (load average 0.5, medians of 5): tick 20.2 / 20.5 us
// (zmp_admittance), 17.1 / 15.8 us (dcm_feedback); tick_in_loop 29.4 / 29.4 / 29.9 / 30.1 us;
// real-time factor 9.77x / 9.74x / 9.59x / 9.41x, controller 26 % of it.
// With footholds, stance anchoring and tilt compensation (load average 0.9, medians of 5):
// tick 12.0 / 12.0 / 13.7 / 14.0 us; tick_in_loop 30.2 / 30.0 / 30.8 / 31.1 us; real-time
// factor 9.75x / 9.81x / 9.50x / 9.43x, controller 26 % of it. With QuickStep (15-30 sweeps,
// warm start 0.9-1; walk-sim run sim/scenarios/biped_walk.yaml --set world.method=quickstep
// --set world.iterations=20 --set world.warm_start=0.9) the walk runs at 15-21x but stops
// (tracking limit) or lands 1-15 cm off the plan.
// With the leg IK iterating on the leg's own chain instead of the whole robot (load average 2.5,
// medians of 5): tick_in_loop 24.9 / 24.8 / 24.0 / 24.8 us (30.8 / 30.9 / 31.2 / 31.4 us before,
// same load); real-time factor 10.2x / 10.1x / 10.1x / 9.9x, controller 22 % of it. Callgrind
// (as above): the walking controller 16 % of a step (whole-body IK 9 %, of it the leg IK 7 %;
// 120 k instructions per tick, was 188 k).
// With the reduced dWorldStep LCP (walk/sim/ode_lcp.hpp) and the landing compliance
// (sole_compliance) on (load average 3.2, another build at nice 10, medians of 5): tick 12.0 /
// 12.0 / 13.2 / 13.2 us; tick_in_loop 24.5 / 25.7 / 24.9 / 24.8 us; real-time factor 15.3x /
// 14.8x / 15.3x / 15.2x, controller 34 % of it. The same run with WALK_ODE_LCP=dantzig (ODE's
// solver on the whole LCP): 10.0x / 10.1x / 10.0x / 10.0x, controller 22 %. The 20x goal is
// still not met: the controller alone is 34 % of a step (20x would need the whole step at
// 50 us; it is 65 us).
// With the Kalman filter's products per axis, the leg IK reusing its chain's orientations when
// only the base moved, and the CoM iteration taking the legs' poses from the leg IK (all bit for
// bit the same results; load average 3-7, medians of 5, before / after run back to back):
// tick 18.7-20.4 -> 9.9-11.8 us; tick_in_loop 25.3-25.7 -> 19.6-20.2 us; real-time factor
// 14.8-15.0x -> 16.0-16.6x, controller 34 % -> 29 % of it. Callgrind (biped_walk duration=2):
// the controller 252 k -> 190 k instructions per tick, a whole 1 ms step 963 k -> 901 k.
// With the reduced LCP also eliminating the servo motors' rows while they are within their
// effort limits (walk/sim/ode_lcp.hpp: the Dantzig pivoting on the 9-24 contact rows only),
// its joint rows factored as dense blocks, and the controller speed-ups above (load average
// 1.1-2.6, no other job running, medians of 5): tick 9.6 / 9.7 / 10.4 / 10.2 us; tick_in_loop
// 19.5 / 19.5 / 19.7 / 19.7 us; real-time factor 21.5x / 21.5x / 21.3x / 21.3x (a second
// series: 21.3x / 21.4x / 21.2x / 21.1x), controller 37 % of it. The same with
// WALK_ODE_LCP=dantzig: 10.6x / 10.6x / 10.5x / 10.5x (the reduction: 2.0 times as fast). The
// 20x goal is met. Callgrind (biped_walk duration=3, Simulation::run / 3000): 674 k
// instructions per 1 ms step, from 957 k before this paragraph's changes (the reduced LCP
// solve 324 k -> 218 k without ODE's Dantzig part, which fell from 127 k to 52 k).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <ctime>
#include <memory>
#include <string>
#include <vector>

#include "sim/sim_test_support.hpp"
#include "walk/core/error.hpp"
#include "walk/runner/controllers.hpp"
#include "walk/sim/scenario.hpp"
#include "walk/sim/simulation.hpp"

namespace {

const std::string kScenario = std::string(WALK_SOURCE_DIR) + "/sim/scenarios/biped_walk.yaml";

// CPU time of this thread [s] (the machine is shared: wall time would count other processes).
double threadCpuTime() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// Wraps a controller and times each update() (thread CPU time): the last one and the sum; tells
// whether the last tick's planned support (reference `support`: 0 double, 1 right, 2 left) was
// single support.
class TimedController final : public walk::sim::Controller {
 public:
  explicit TimedController(std::unique_ptr<walk::sim::Controller> inner)
      : inner_(std::move(inner)) {}
  std::string name() const override { return inner_->name(); }
  void reset(const walk::sim::ControllerContext& context,
             const walk::sim::SensorData& sensors) override {
    inner_->reset(context, sensors);
    const auto names = inner_->referenceNames();
    const auto it = std::find(names.begin(), names.end(), "support");
    if (it == names.end()) throw walk::Error("bench_walking: no reference 'support'");
    support_ = static_cast<Eigen::Index>(it - names.begin());
  }
  walk::sim::ControlStatus update(const walk::sim::SensorData& sensors,
                                  walk::sim::JointCommand& command) override {
    const double t0 = threadCpuTime();
    const auto status = inner_->update(sensors, command);
    last_ = threadCpuTime() - t0;
    total_ += last_;
    return status;
  }
  std::vector<std::string> referenceNames() const override { return inner_->referenceNames(); }
  const Eigen::VectorXd& references() const override { return inner_->references(); }
  std::string failureMessage() const override { return inner_->failureMessage(); }

  bool singleSupport() const { return inner_->references()[support_] != 0.0; }
  double last() const { return last_; }      ///< [s]
  double total() const { return total_; }    ///< [s]

 private:
  std::unique_ptr<walk::sim::Controller> inner_;
  Eigen::Index support_ = 0;
  double last_ = 0.0, total_ = 0.0;
};

// The walking scenario with `generator`, its controller timed.
struct Walk {
  TimedController* controller = nullptr;  // owned by sim
  std::unique_ptr<walk::sim::Simulation> sim;
};

// `variant`: a generator name, optionally "+" a stabilizer (e.g. "dcm+dcm_feedback"; without
// it the scenario's zmp_admittance).
Walk walk(const std::string& variant, std::vector<std::string> overrides) {
  const auto plus = variant.find('+');
  overrides.push_back("controller.config.generator=" + variant.substr(0, plus));
  if (plus != std::string::npos) {
    overrides.push_back("controller.config.stabilizer={type: " + variant.substr(plus + 1) + "}");
  }
  auto s = walk::sim::loadScenario(kScenario, walk::runner::controllerRegistry(),
                                   &walk::sim::test::shippedPosture, overrides);
  auto timed = std::make_unique<TimedController>(std::move(s.controller));
  Walk w;
  w.controller = timed.get();
  w.sim = std::make_unique<walk::sim::Simulation>(s.setup, std::move(timed));
  return w;
}

void tick(benchmark::State& state, const std::string& generator) {
  Walk w = walk(generator, {});
  // Into the first single support, then 0.4 s on (its middle: 0.8 s single support).
  int single = 0;
  while (single < 400) {
    if (!w.sim->step()) {
      state.SkipWithError("the walk stopped before mid single support");
      return;
    }
    single = w.controller->singleSupport() ? single + 1 : 0;
  }
  const walk::sim::SensorData sensors = w.sim->sensors();
  walk::sim::JointCommand command = walk::sim::JointCommand::zero(sensors.q);
  walk::sim::Controller& controller = w.sim->controller();
  for (auto _ : state) {
    const auto status = controller.update(sensors, command);
    benchmark::DoNotOptimize(status);
    benchmark::DoNotOptimize(command.q.data());
  }
}

void tickInLoop(benchmark::State& state, const std::string& generator) {
  Walk w = walk(generator, {});
  for (auto _ : state) {
    // Steps until a control tick in single support has run (1 kHz control, 1 ms steps).
    for (;;) {
      if (!w.sim->step()) {
        if (w.sim->status() != walk::sim::RunStatus::Completed) {
          state.SkipWithError("the walk did not complete");
          return;
        }
        w = walk(generator, {});
        continue;
      }
      if (w.controller->singleSupport()) break;
    }
    state.SetIterationTime(w.controller->last());
  }
}

void realTimeFactor(benchmark::State& state, const std::string& generator) {
  double simulated = 0.0, cpu = 0.0, controller = 0.0;
  for (auto _ : state) {
    state.PauseTiming();
    Walk w = walk(generator, {"duration=4"});
    state.ResumeTiming();
    const double c0 = threadCpuTime();
    const auto result = w.sim->run();
    cpu += threadCpuTime() - c0;
    if (result.status != walk::sim::RunStatus::Completed || result.fell) {
      state.SkipWithError("the walk did not complete");
      return;
    }
    simulated += result.simulated_time;
    controller += w.controller->total();
  }
  state.counters["real_time_factor"] =
      benchmark::Counter(simulated, benchmark::Counter::kIsRate);
  state.counters["rtf_cpu"] = simulated / cpu;
  state.counters["controller_share"] = controller / cpu;
}

}  // namespace

#define WALK_BENCHMARKS(tag, variant)                                                   \
  BENCHMARK_CAPTURE(tick, tag, std::string(variant))->Unit(benchmark::kMicrosecond);     \
  BENCHMARK_CAPTURE(tickInLoop, tag, std::string(variant))                               \
      ->Name("tick_in_loop/" #tag)                                                       \
      ->UseManualTime()                                                                  \
      ->Unit(benchmark::kMicrosecond);                                                   \
  BENCHMARK_CAPTURE(realTimeFactor, tag, std::string(variant))                           \
      ->Name("real_time_factor/" #tag)                                                   \
      ->Unit(benchmark::kMillisecond)

WALK_BENCHMARKS(preview, "preview");
WALK_BENCHMARKS(dcm, "dcm");
WALK_BENCHMARKS(preview_dcm_feedback, "preview+dcm_feedback");
WALK_BENCHMARKS(dcm_dcm_feedback, "dcm+dcm_feedback");

BENCHMARK_MAIN();
