// Timings of the math and contact core: exact discretisation of the single-rigid-body MPC
// model size (13 states, 12 inputs), SO(3) exp/log, support polygon of two soles, combined ZMP.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include <Eigen/Geometry>

#include "walk/core/contact/support_polygon.hpp"
#include "walk/core/contact/zmp.hpp"
#include "walk/core/math/discretization.hpp"
#include "walk/core/math/so3.hpp"

namespace {

void BM_DiscretizeFixed13x12(benchmark::State& state) {
  const Eigen::Matrix<double, 13, 13> A = Eigen::Matrix<double, 13, 13>::Random() * 0.5;
  const Eigen::Matrix<double, 13, 12> B = Eigen::Matrix<double, 13, 12>::Random();
  walk::ExactDiscretizer<13, 12> d;
  Eigen::Matrix<double, 13, 13> Ad;
  Eigen::Matrix<double, 13, 12> Bd;
  for (auto _ : state) {
    benchmark::DoNotOptimize(d.discretize(A, B, 0.03, Ad, Bd));
    benchmark::DoNotOptimize(Ad.data());
  }
}
BENCHMARK(BM_DiscretizeFixed13x12);

void BM_DiscretizeDynamic13x12(benchmark::State& state) {
  const Eigen::MatrixXd A = Eigen::MatrixXd::Random(13, 13) * 0.5;
  const Eigen::MatrixXd B = Eigen::MatrixXd::Random(13, 12);
  walk::ExactDiscretizer<> d(13, 12);
  Eigen::MatrixXd Ad(13, 13), Bd(13, 12);
  for (auto _ : state) {
    benchmark::DoNotOptimize(d.discretize(A, B, 0.03, Ad, Bd));
    benchmark::DoNotOptimize(Ad.data());
  }
}
BENCHMARK(BM_DiscretizeDynamic13x12);

void BM_So3ExpLog(benchmark::State& state) {
  Eigen::Vector3d w(0.3, -1.2, 0.7);
  for (auto _ : state) {
    w = walk::so3Log(walk::so3Exp(w));
    benchmark::DoNotOptimize(w.data());
  }
}
BENCHMARK(BM_So3ExpLog);

void BM_SupportPolygonTwoSoles(benchmark::State& state) {
  std::vector<walk::SurfaceContact> feet(2);
  for (int i = 0; i < 2; ++i) {
    feet[std::size_t(i)].vertices = walk::SurfaceContact::rectangle(0.19, 0.095);
    feet[std::size_t(i)].position = Eigen::Vector3d(0.1 * i, i == 0 ? -0.1 : 0.1, 0.0);
    feet[std::size_t(i)].orientation =
        Eigen::AngleAxisd(0.2 * i, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  }
  walk::SupportPolygon poly(16);
  for (auto _ : state) {
    benchmark::DoNotOptimize(poly.compute(std::span<const walk::SurfaceContact>(feet)));
    benchmark::DoNotOptimize(poly.signedDistance(Eigen::Vector2d(0.05, 0.01)));
  }
}
BENCHMARK(BM_SupportPolygonTwoSoles);

void BM_CombinedZmpTwoFeet(benchmark::State& state) {
  const std::vector<walk::ContactWrench> feet{
      {{0.0, -0.1, 0.1}, {10.0, 5.0, 200.0}, {1.0, -2.0, 0.5}},
      {{0.1, 0.1, 0.1}, {-5.0, 2.0, 180.0}, {-1.5, 0.5, 0.2}}};
  for (auto _ : state) benchmark::DoNotOptimize(walk::combinedZmp(feet, 0.0));
}
BENCHMARK(BM_CombinedZmpTwoFeet);

}  // namespace

BENCHMARK_MAIN();
