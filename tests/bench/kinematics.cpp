// Full kinematic update of the shipped robots: forward kinematics, every foot Jacobian, CoM and
// CoM Jacobian (issue 2 goal: at most 5 us median each).
//   build/bin/bench_kinematics --benchmark_repetitions=10 --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>

#include <random>

#include "walk/core/data_path.hpp"
#include "walk/core/robot/kinematics.hpp"

namespace {

void fullKinematicUpdate(benchmark::State& state, const char* file) {
  const auto model = walk::RobotModel::fromUrdfFile(walk::dataPath(file));
  walk::RobotData data(model);
  walk::Matrix6X foot_jacobian(6, model.nv());
  Eigen::Matrix3Xd com_jacobian(3, model.nv());
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  Eigen::VectorXd q(model.nq());
  for (int j = 0; j < model.nq(); ++j) q(j) = u(rng);
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translation() << 0.1, 0.2, 0.5;
  double sink = 0.0;
  for (auto _ : state) {
    q(0) += 1e-9;  // a new configuration every call
    walk::forwardKinematics(model, data, base, q);
    for (const auto& leg : model.legs()) {
      walk::frameJacobian(model, data, leg.foot, foot_jacobian);
      sink += foot_jacobian(0, 0);
    }
    walk::comJacobian(model, data, com_jacobian);
    sink += com_jacobian(0, 6) + data.com.x();
    benchmark::DoNotOptimize(sink);
  }
}

void BM_QuadrupedKinematicUpdate(benchmark::State& state) {
  fullKinematicUpdate(state, "models/robots/quadruped.urdf");
}
void BM_BipedKinematicUpdate(benchmark::State& state) {
  fullKinematicUpdate(state, "models/robots/biped.urdf");
}
BENCHMARK(BM_QuadrupedKinematicUpdate);
BENCHMARK(BM_BipedKinematicUpdate);

}  // namespace

BENCHMARK_MAIN();
