// The `quadruped_mpc` controller (runner/quadruped_mpc_controller.hpp) on the shipped quadruped
// trotting at 1 m/s in ODE (sim/scenarios/quadruped_trot.yaml with the command schedule
// [stand, then at 0.5 s trot at 1 m/s]): the cost of the 1 kHz control tick (observer + gait
// scheduler + MPC every 30th tick + leg control), amortised over all ticks and at an MPC tick
// alone, with median and p99, and the real-time factor of the trot with the controller in the
// loop.
//
//   bench_quadruped --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// Goal (issue 13): real-time factor 30x while trotting.
//
// tick/<kind>: the control ticks of a real trot as the loop runs them, each update() timed on its
// own in thread CPU time (manual time; the simulation between the ticks is not timed: ignore the
// CPU column), from 1.5 s on (the trot at speed: the command ramps to 1 m/s by 1.0 s). The cost
// of reading the thread clock (a system call, measured once: counter clock_overhead_us of
// real_time_factor) is subtracted from each tick. tick/all: every tick, its mean the cost
// amortised over the MPC period; tick/mpc: only the ticks that solved the MPC
// (controller.mpcSolves() went up); tick/leg: only the others (observer, scheduler, leg
// control). Counters p50_us and p99_us: median and 99th percentile of the repetition's ticks.
// A fixed number of iterations per repetition (4000 ticks of all, 300 MPC ticks = 9 s of trot,
// 4000 leg ticks); the trot is restarted when its 20 s run ends.
// real_time_factor: 3 s of the trot at speed (1.0 s to 4.0 s; the first second is run
// untimed), no log, no clock read in the controller: rtf_cpu = simulated s per thread CPU s;
// controller_share = the controller's part of that CPU time (its ticks timed in a second run of
// the same deterministic trot); the rest is the simulation: ODE, sensors, actuators, fall
// checks.
//
// Measured 12:30 UTC on the shared 2-core machine (load average 8.2-8.5), medians of 5 (thread
// CPU time): tick/all 51.9 us (p50 46.2, p99 137), tick/mpc 113 us (p50 109, p99 202),
// tick/leg 53.1 us (p50 48.6, p99 135); real-time factor 11.8x, controller 63 % of it. An
// earlier run at load 6.1-6.5 (clock cost not yet subtracted, and included in the RTF run): all
// 40.0 us (p50 35.9, p99 94), mpc 73.3 us (p50 66.5, p99 144), leg 38.7 us (p50 36.2, p99 66),
// RTF 13.9x, controller 59 %. The 30x goal is not met, and cannot be by the controller alone
// (the simulation part, 37-41 % of a step, alone would run at ~32-34x). Where a step goes
// (callgrind, walk-sim run sim/scenarios/quadruped_trot.yaml --no-log --set duration=3 with the
// 1 m/s commands: 1.09 M instructions per 1 ms step): ODE's dWorldStep 38 % (the Dantzig LCP
// 27 %), the controller 57 %: the base Kalman filter 28 % (dense 18-state, 28-measurement
// products and the Joseph-form update in dynamic-size Eigen), the full 18 x 18 mass matrix
// computed once per swing leg per tick for the swing feed-forward Lambda
// (legOperationalSpaceInertia -> legMassMatrix -> massMatrix) 24 %, the MPC solves 1 %, the
// rest of the controller 4 %; sensors, actuators and the rest 3 %.
// After legMassMatrix was made to sum the leg's own columns only (13:23 UTC, quiet machine,
// load average 0.8, medians of 5): tick/all 23.9 us (p50 21.9, p99 49.5), tick/mpc 47.5 us
// (p50 45.1, p99 73.8), tick/leg 23.1 us (p50 22.0, p99 46.9); real-time factor 20.9x,
// controller 50 % of it.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <memory>
#include <string>
#include <vector>

#include "sim/sim_test_support.hpp"
#include "walk/core/error.hpp"
#include "walk/runner/controllers.hpp"
#include "walk/runner/quadruped_mpc_controller.hpp"
#include "walk/sim/scenario.hpp"
#include "walk/sim/simulation.hpp"

namespace {

const std::string kScenario =
    std::string(WALK_SOURCE_DIR) + "/sim/scenarios/quadruped_trot.yaml";
const std::string kTrot =
    "controller.config.commands=[{time: 0, gait: stand}, {time: 0.5, gait: trot, velocity: [1.0, 0]}]";
constexpr double kAtSpeed = 1.5;  ///< ticks timed from here on [s]

// CPU time of this thread [s] (the machine is shared: wall time would count other processes).
double threadCpuTime() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// What an empty interval measures with threadCpuTime() [s]: the cost of one clock_gettime call
// (a system call here, ~1.4 us; not in the vDSO for the thread clock). The median of 2001
// back-to-back pairs, measured once.
double clockOverhead() {
  static const double overhead = [] {
    std::vector<double> v(2001);
    for (double& x : v) {
      const double a = threadCpuTime();
      x = threadCpuTime() - a;
    }
    std::nth_element(v.begin(), v.begin() + 1000, v.end());
    return v[1000];
  }();
  return overhead;
}

// Wraps the quadruped_mpc controller and, if `timed`, times each update() (thread CPU time,
// less clockOverhead()): the last one and the sum; tells whether the last tick solved the MPC.
class TimedController final : public walk::sim::Controller {
 public:
  TimedController(std::unique_ptr<walk::sim::Controller> inner, bool timed)
      : timed_(timed),
        inner_(std::move(inner)),
        mpc_(dynamic_cast<walk::runner::QuadrupedMpcController*>(inner_.get())) {
    if (mpc_ == nullptr) throw walk::Error("bench_quadruped: the controller is not quadruped_mpc");
  }
  std::string name() const override { return inner_->name(); }
  void reset(const walk::sim::ControllerContext& context,
             const walk::sim::SensorData& sensors) override {
    inner_->reset(context, sensors);
    solves_ = mpc_->mpcSolves();
  }
  walk::sim::ControlStatus update(const walk::sim::SensorData& sensors,
                                  walk::sim::JointCommand& command) override {
    if (!timed_) {
      const auto status = inner_->update(sensors, command);
      solved_ = mpc_->mpcSolves() != solves_;
      solves_ = mpc_->mpcSolves();
      return status;
    }
    const double t0 = threadCpuTime();
    const auto status = inner_->update(sensors, command);
    last_ = threadCpuTime() - t0 - clockOverhead();
    total_ += last_;
    const int solves = mpc_->mpcSolves();
    solved_ = solves != solves_;
    solves_ = solves;
    return status;
  }
  std::vector<std::string> referenceNames() const override { return inner_->referenceNames(); }
  const Eigen::VectorXd& references() const override { return inner_->references(); }
  std::string failureMessage() const override { return inner_->failureMessage(); }

  double last() const { return last_; }    ///< [s]
  double total() const { return total_; }  ///< [s]
  bool solved() const { return solved_; }  ///< the last tick solved the MPC

 private:
  bool timed_;
  std::unique_ptr<walk::sim::Controller> inner_;
  walk::runner::QuadrupedMpcController* mpc_;
  double last_ = 0.0, total_ = 0.0;
  int solves_ = 0;
  bool solved_ = false;
};

// The trot at 1 m/s, its controller timed.
struct Trot {
  TimedController* controller = nullptr;  // owned by sim
  std::unique_ptr<walk::sim::Simulation> sim;
  double t0 = 0.0;  ///< world time at the start [s]
  double time() const { return sim->world().time() - t0; }
};

Trot trot(double duration, bool timed = true) {
  auto s = walk::sim::loadScenario(kScenario, walk::runner::controllerRegistry(),
                                   &walk::sim::test::shippedPosture,
                                   {kTrot, "duration=" + std::to_string(duration)});
  auto controller = std::make_unique<TimedController>(std::move(s.controller), timed);
  Trot t;
  t.controller = controller.get();
  t.sim = std::make_unique<walk::sim::Simulation>(s.setup, std::move(controller));
  t.t0 = t.sim->world().time();
  return t;
}

// Runs the trot untimed until `time` [s]; false if it stopped before.
bool runUntil(Trot& t, double time) {
  while (t.time() < time - 1e-9) {
    if (!t.sim->step()) return false;
  }
  return true;
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double r = p * static_cast<double>(v.size() - 1);
  const auto i = static_cast<std::size_t>(std::floor(r));
  const std::size_t j = std::min(i + 1, v.size() - 1);
  return v[i] + (r - static_cast<double>(i)) * (v[j] - v[i]);
}

enum class Kind { All, Mpc, Leg };

void tick(benchmark::State& state, Kind kind) {
  std::vector<double> us;
  us.reserve(static_cast<std::size_t>(state.max_iterations));
  Trot t = trot(20.0);
  if (!runUntil(t, kAtSpeed)) {
    state.SkipWithError("the trot stopped before it was at speed");
    return;
  }
  for (auto _ : state) {
    // Steps until a control tick of the kind has run (1 kHz control, 1 ms steps).
    for (;;) {
      if (!t.sim->step()) {
        if (t.sim->status() != walk::sim::RunStatus::Completed || t.sim->result().fell) {
          state.SkipWithError("the trot did not complete");
          return;
        }
        t = trot(20.0);
        if (!runUntil(t, kAtSpeed)) {
          state.SkipWithError("the trot stopped before it was at speed");
          return;
        }
        continue;
      }
      const bool solved = t.controller->solved();
      if (kind == Kind::All || (kind == Kind::Mpc) == solved) break;
    }
    state.SetIterationTime(t.controller->last());
    us.push_back(1e6 * t.controller->last());
  }
  state.counters["p50_us"] = percentile(us, 0.5);
  state.counters["p99_us"] = percentile(us, 0.99);
}

// The trot at 1 m/s run untimed to 1 s.
Trot trotAtSpeed(bool timed) {
  Trot t = trot(4.0, timed);
  if (!runUntil(t, 1.0)) throw walk::Error("bench_quadruped: the trot stopped before 1 s");
  return t;
}

// Runs `t` to its end (4 s): the thread CPU time of it [s]. Throws if it does not complete.
double runToEnd(Trot& t) {
  const double c0 = threadCpuTime();
  while (t.sim->step()) {
  }
  const double cpu = threadCpuTime() - c0;
  if (t.sim->status() != walk::sim::RunStatus::Completed || t.sim->result().fell) {
    throw walk::Error("bench_quadruped: the trot did not complete");
  }
  return cpu;
}

// The timed part of an iteration: the trot from 1 s to 4 s with no clock in the controller.
// The controller's part is taken from a second, untimed run of the same (deterministic) trot
// with every tick timed.
void realTimeFactor(benchmark::State& state) {
  double simulated = 0.0, cpu = 0.0, controller = 0.0;
  try {
    for (auto _ : state) {
      state.PauseTiming();
      Trot plain = trotAtSpeed(false);
      const double start = plain.time();
      state.ResumeTiming();
      cpu += runToEnd(plain);
      state.PauseTiming();
      simulated += plain.time() - start;
      Trot timed = trotAtSpeed(true);
      const double ctl0 = timed.controller->total();
      runToEnd(timed);
      controller += timed.controller->total() - ctl0;
      state.ResumeTiming();
    }
  } catch (const walk::Error& e) {
    state.SkipWithError(e.what());
    return;
  }
  state.counters["real_time_factor"] =
      benchmark::Counter(simulated, benchmark::Counter::kIsRate);
  state.counters["rtf_cpu"] = simulated / cpu;
  state.counters["controller_share"] = controller / cpu;
  state.counters["clock_overhead_us"] = 1e6 * clockOverhead();
}

}  // namespace

BENCHMARK_CAPTURE(tick, all, Kind::All)
    ->Name("tick/all")
    ->Iterations(4000)
    ->UseManualTime()
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(tick, mpc, Kind::Mpc)
    ->Name("tick/mpc")
    ->Iterations(300)
    ->UseManualTime()
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(tick, leg, Kind::Leg)
    ->Name("tick/leg")
    ->Iterations(4000)
    ->UseManualTime()
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(realTimeFactor)->Name("real_time_factor")->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
