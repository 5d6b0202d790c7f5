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
// own in thread CPU time (manual time; the simulation between the ticks is not timed), from
// 1.5 s on (the trot at speed: the command ramps to 1 m/s by 1.0 s). tick/all: every tick, its
// mean the cost amortised over the MPC period; tick/mpc: only the ticks that solved the MPC
// (controller.mpcSolves() went up); tick/leg: only the others (observer, scheduler, leg
// control). Counters p50_us and p99_us: median and 99th percentile of the repetition's ticks.
// A fixed number of iterations per repetition (4000 ticks of all, 300 MPC ticks = 9 s of trot,
// 4000 leg ticks); the trot is restarted when its 20 s run ends.
// real_time_factor: 3 s of the trot at speed (1.0 s to 4.0 s; the first second is run
// untimed), no log: rtf_cpu = simulated s per thread CPU s, controller_share = the controller's
// part of that CPU time (the rest is the simulation: ODE, sensors, actuators, fall checks).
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

// Wraps the quadruped_mpc controller and times each update() (thread CPU time): the last one
// and the sum; tells whether the last tick solved the MPC.
class TimedController final : public walk::sim::Controller {
 public:
  explicit TimedController(std::unique_ptr<walk::sim::Controller> inner)
      : inner_(std::move(inner)),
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
    const double t0 = threadCpuTime();
    const auto status = inner_->update(sensors, command);
    last_ = threadCpuTime() - t0;
    total_ += last_;
    ++ticks_;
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
  long ticks() const { return ticks_; }
  bool solved() const { return solved_; }  ///< the last tick solved the MPC

 private:
  std::unique_ptr<walk::sim::Controller> inner_;
  walk::runner::QuadrupedMpcController* mpc_;
  double last_ = 0.0, total_ = 0.0;
  long ticks_ = 0;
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

Trot trot(double duration) {
  auto s = walk::sim::loadScenario(kScenario, walk::runner::controllerRegistry(),
                                   &walk::sim::test::shippedPosture,
                                   {kTrot, "duration=" + std::to_string(duration)});
  auto timed = std::make_unique<TimedController>(std::move(s.controller));
  Trot t;
  t.controller = timed.get();
  t.sim = std::make_unique<walk::sim::Simulation>(s.setup, std::move(timed));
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

void realTimeFactor(benchmark::State& state) {
  double simulated = 0.0, cpu = 0.0, controller = 0.0;
  for (auto _ : state) {
    state.PauseTiming();
    Trot t = trot(4.0);
    if (!runUntil(t, 1.0)) {
      state.SkipWithError("the trot stopped before 1 s");
      return;
    }
    const double sim0 = t.time(), ctl0 = t.controller->total();
    state.ResumeTiming();
    const double c0 = threadCpuTime();
    while (t.sim->step()) {
    }
    cpu += threadCpuTime() - c0;
    state.PauseTiming();
    if (t.sim->status() != walk::sim::RunStatus::Completed || t.sim->result().fell) {
      state.SkipWithError("the trot did not complete");
      return;
    }
    simulated += t.time() - sim0;
    controller += t.controller->total() - ctl0;
    state.ResumeTiming();
  }
  state.counters["real_time_factor"] =
      benchmark::Counter(simulated, benchmark::Counter::kIsRate);
  state.counters["rtf_cpu"] = simulated / cpu;
  state.counters["controller_share"] = controller / cpu;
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
