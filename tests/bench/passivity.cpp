// Per-tick cost of passivity balancing (bench_passivity). Goal (issue): the passivity stabilizer with its QP
// (biped, 2 soles x 4 corners = 24 variables) median <= 20 us.
//  - passivity/biped: Passivity::update on a stream of standing states (CoM, velocity and tilt
//    perturbed by a few millimetres / milliradians per tick, both feet in contact), with the
//    warm start of the force-distribution QP as in a run.
//  - torque_balance/biped: the whole TorqueBalanceController::update (state observer with the
//    estimator, passivity, gravity torques, sole Jacobians, null-space posture) on sensor
//    samples recorded from sim/scenarios/biped_stand_passivity.yaml (standing and the push).
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <random>
#include <vector>

#include "walk/models/robots.hpp"
#include "walk/runner/controllers.hpp"
#include "walk/runner/torque_balance_controller.hpp"
#include "walk/sim/scenario.hpp"
#include "walk/sim/simulation.hpp"
#include "walk/stabilizers/passivity.hpp"

namespace {

std::vector<walk::StabilizerInput> standingInputs(int count) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> n(0.0, 1.0);
  std::vector<walk::StabilizerInput> inputs(static_cast<std::size_t>(count));
  for (auto& in : inputs) {
    in.reference.com_position = Eigen::Vector3d(0.0, 0.0, 0.8);
    in.estimate.com_position = in.reference.com_position + 0.003 * Eigen::Vector3d(n(rng), n(rng), n(rng));
    in.estimate.com_velocity = 0.01 * Eigen::Vector3d(n(rng), n(rng), n(rng));
    const Eigen::Vector3d tilt = 0.005 * Eigen::Vector3d(n(rng), n(rng), n(rng));
    in.estimate.base_orientation = Eigen::Quaterniond(Eigen::AngleAxisd(tilt.norm(), tilt.normalized()));
    in.estimate.base_angular_velocity = 0.02 * Eigen::Vector3d(n(rng), n(rng), n(rng));
    in.foot_count = 2;
    for (int i = 0; i < 2; ++i) {
      auto& f = in.feet[static_cast<std::size_t>(i)];
      f.in_contact = true;
      f.sole.translation() = Eigen::Vector3d(0.0, i == 0 ? -0.1 : 0.1, 0.0);
      f.wrench.point = f.sole.translation();
      f.wrench.force = Eigen::Vector3d(0.0, 0.0, 202.0);
    }
  }
  return inputs;
}

void passivity(benchmark::State& state) {
  walk::PassivityConfig c;  // the biped's defaults: 41.21 kg, 0.19 m x 0.095 m soles
  walk::Passivity stab(c);
  const auto inputs = standingInputs(1000);
  walk::StabilizerOutput out;
  std::size_t k = 0;
  int failed = 0;
  for (auto _ : state) {
    failed += stab.update(inputs[k], out) != walk::StabilizerStatus::Ok;
    benchmark::DoNotOptimize(out.foot_wrenches[0].force.data());
    k = (k + 1) % inputs.size();
  }
  state.counters["failed"] = failed;
}
BENCHMARK(passivity)->Name("passivity/biped")->Repetitions(5)->ReportAggregatesOnly(true);

void torqueBalance(benchmark::State& state) {
  const auto path = std::filesystem::path(WALK_SOURCE_DIR) / "sim" / "scenarios" /
                    "biped_stand_passivity.yaml";
  auto posture = [](const std::string& name, const std::string& urdf)
      -> std::optional<walk::sim::Posture> {
    if (name != "nominal") return std::nullopt;
    const auto p = walk::robots::shippedNominalPosture(urdf);
    if (!p) return std::nullopt;
    return walk::sim::Posture{p->q, p->base_height};
  };
  auto scenario = walk::sim::loadScenario(path.string(), walk::runner::controllerRegistry(), posture);
  walk::sim::Simulation sim(scenario.setup, std::move(scenario.controller));
  std::vector<walk::sim::SensorData> samples;
  for (int k = 0; k < 2000 && sim.step(); ++k) {
    if (k >= 200) samples.push_back(sim.sensors());  // standing, then the push at 1 s
  }
  auto& controller = dynamic_cast<walk::runner::TorqueBalanceController&>(sim.controller());
  walk::sim::JointCommand command = walk::sim::JointCommand::zero(sim.sensors().q);
  std::size_t k = 0;
  int failed = 0;
  for (auto _ : state) {
    failed += controller.update(samples[k], command) != walk::sim::ControlStatus::Ok;
    benchmark::DoNotOptimize(command.tau.data());
    k = (k + 1) % samples.size();
  }
  state.counters["failed"] = failed;  // must be 0: a failed controller returns early
}
BENCHMARK(torqueBalance)->Name("torque_balance/biped")->Repetitions(5)->ReportAggregatesOnly(true);

}  // namespace

BENCHMARK_MAIN();
