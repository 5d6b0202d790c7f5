// The `balance` controller (runner/position_balance_controller.hpp) on the shipped biped: the
// cost of one 1 kHz control tick (state observer + stabilizer + foot admittance + whole-body IK)
// per position stabilizer, and the real-time factor of the balance scenario standing 1 s with it
// in the loop (and with torque_balance / passivity on the torque-actuated biped; its tick is in
// bench_passivity).
//
//   bench_balance --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// Goal (issue 11): 30 us per tick for zmp_admittance and dcm_feedback including whole-body IK.
// The tick is measured on a sample taken after 0.3 s of standing (contacts loaded); the IK is
// warm-started from the previous tick's solution, as in the loop.
#include <benchmark/benchmark.h>

#include <ctime>
#include <string>
#include <vector>

#include "sim/sim_test_support.hpp"
#include "walk/runner/controllers.hpp"
#include "walk/sim/scenario.hpp"
#include "walk/sim/simulation.hpp"

namespace {

const std::string kScenario = std::string(WALK_SOURCE_DIR) + "/sim/scenarios/biped_stand_balance.yaml";

walk::sim::Scenario scenario(const std::string& stabilizer, std::vector<std::string> overrides) {
  if (stabilizer == "passivity") {  // the torque-controlled biped under torque_balance
    overrides.push_back("robot.actuation=torque");
    overrides.push_back("controller={type: torque_balance, rate: 1000}");
  } else if (stabilizer != "zmp_admittance") {
    overrides.push_back("controller.config.stabilizer={type: " + stabilizer + "}");
  }
  return walk::sim::loadScenario(kScenario, walk::runner::controllerRegistry(),
                                 &walk::sim::test::shippedPosture, overrides);
}

void tick(benchmark::State& state, const std::string& stabilizer) {
  auto s = scenario(stabilizer, {"duration=2"});
  walk::sim::Simulation sim(s.setup, std::move(s.controller));
  for (int i = 0; i < 300; ++i) sim.step();
  const walk::sim::SensorData sensors = sim.sensors();
  walk::sim::JointCommand command = walk::sim::JointCommand::zero(sensors.q);
  for (auto _ : state) {
    const auto status = sim.controller().update(sensors, command);
    benchmark::DoNotOptimize(status);
    benchmark::DoNotOptimize(command.q.data());
  }
}

void realTimeFactor(benchmark::State& state, const std::string& stabilizer) {
  double simulated = 0.0, cpu = 0.0;
  for (auto _ : state) {
    state.PauseTiming();
    auto s = scenario(stabilizer, {"duration=1.0", "disturbances=[]"});
    walk::sim::Simulation sim(s.setup, std::move(s.controller));
    state.ResumeTiming();
    const std::clock_t c0 = std::clock();
    const auto result = sim.run();
    cpu += static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    simulated += result.simulated_time;
  }
  state.counters["real_time_factor"] =
      benchmark::Counter(simulated, benchmark::Counter::kIsRate);
  state.counters["rtf_cpu"] = simulated / cpu;
}

}  // namespace

BENCHMARK_CAPTURE(tick, zmp_admittance, std::string("zmp_admittance"))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(tick, dcm_feedback, std::string("dcm_feedback"))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(tick, hip_strategy, std::string("hip_strategy"))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(realTimeFactor, zmp_admittance, std::string("zmp_admittance"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(realTimeFactor, dcm_feedback, std::string("dcm_feedback"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(realTimeFactor, hip_strategy, std::string("hip_strategy"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(realTimeFactor, passivity, std::string("passivity"))
    ->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
