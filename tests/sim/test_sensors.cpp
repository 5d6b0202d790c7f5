// Sensors: IMU noise and bias statistics from the seeded generator, specific force at rest and
// in free fall, gyro of a spinning body, and several simulations in parallel threads.
#include <gtest/gtest.h>

#include <cmath>
#include <thread>

#include "sim/sim_test_support.hpp"
#include "walk/models/robots.hpp"
#include "walk/sim/hold_controller.hpp"
#include "walk/sim/sensors.hpp"
#include "walk/sim/simulation.hpp"

namespace {

using walk::sim::ImuConfig;
using walk::sim::Robot;
using walk::sim::RobotConfig;
using walk::sim::Sensors;
using walk::sim::World;

RobotConfig fixedPendulum() {
  RobotConfig rc;
  rc.urdf_xml = walk::sim::test::pendulumUrdf(1.0, 0.3, 0.01);
  rc.base = walk::BaseType::Fixed;
  rc.base_pose.translation() = Eigen::Vector3d(0, 0, 2);
  return rc;
}

TEST(Sensors, ImuNoiseAndBiasHaveTheConfiguredStatistics) {
  World world;
  Robot robot(world, fixedPendulum());
  ImuConfig imu;
  imu.link = "base";
  imu.gyro_noise = 0.01;
  imu.gyro_bias = 0.05;
  imu.accel_noise = 0.1;
  imu.accel_bias = 0.2;
  Sensors sensors(robot, imu, 42);
  walk::sim::SensorData s;
  sensors.resize(s);
  const int n = 20000;
  Eigen::Vector3d sum_g = Eigen::Vector3d::Zero(), sum_a = Eigen::Vector3d::Zero();
  Eigen::Vector3d sq_g = Eigen::Vector3d::Zero(), sq_a = Eigen::Vector3d::Zero();
  const Eigen::Vector3d up(0, 0, 9.81);  // welded base at rest: specific force +g
  for (int k = 0; k < n; ++k) {
    sensors.read(0.0, s);
    const Eigen::Vector3d eg = s.imu.gyro - sensors.gyroBias();
    const Eigen::Vector3d ea = s.imu.accel - up - sensors.accelBias();
    sum_g += eg;
    sum_a += ea;
    sq_g += eg.cwiseProduct(eg);
    sq_a += ea.cwiseProduct(ea);
  }
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(sum_g[i] / n, 0.0, 4 * 0.01 / std::sqrt(n));
    EXPECT_NEAR(sum_a[i] / n, 0.0, 4 * 0.1 / std::sqrt(n));
    EXPECT_NEAR(std::sqrt(sq_g[i] / n), 0.01, 0.03 * 0.01);
    EXPECT_NEAR(std::sqrt(sq_a[i] / n), 0.1, 0.03 * 0.1);
  }
  // Biases are drawn (non-zero) and reproducible from the seed.
  EXPECT_GT(sensors.gyroBias().norm(), 0.0);
  Sensors same(robot, imu, 42), other(robot, imu, 43);
  EXPECT_EQ(same.gyroBias(), sensors.gyroBias());
  EXPECT_EQ(same.accelBias(), sensors.accelBias());
  EXPECT_NE(other.gyroBias(), sensors.gyroBias());
}

TEST(Sensors, SpecificForceAtRestInAnyOrientationAndInFreeFall) {
  // At rest, welded in a tilted pose with a rotated IMU: accel = R_I^T (0, 0, g).
  World world;
  RobotConfig rc = fixedPendulum();
  rc.base_pose.linear() = walk::sim::rotationFromRpy(Eigen::Vector3d(0.3, -0.2, 1.0));
  Robot robot(world, rc);
  ImuConfig imu;
  imu.link = "base";
  imu.rpy = Eigen::Vector3d(0.0, 0.1, 1.5708);
  Sensors sensors(robot, imu, 1);
  walk::sim::SensorData s;
  sensors.resize(s);
  for (int k = 0; k < 10; ++k) world.step();
  sensors.read(world.time(), s);
  const Eigen::Matrix3d r_imu = rc.base_pose.linear() * walk::sim::rotationFromRpy(imu.rpy);
  EXPECT_LT((s.imu.accel - r_imu.transpose() * Eigen::Vector3d(0, 0, 9.81)).norm(), 1e-6);

  // Free fall of a floating robot spinning about its base: accel = 0, gyro = R^T omega.
  World w2;
  RobotConfig fall;
  fall.urdf = walk::robots::quadrupedUrdfPath();
  fall.base_pose.translation() = Eigen::Vector3d(0, 0, 10);
  fall.q = walk::robots::quadrupedNominalStance();
  Robot quad(w2, fall);
  Sensors qs(quad, ImuConfig{}, 1);
  walk::sim::SensorData d;
  qs.resize(d);
  for (int k = 0; k < 50; ++k) w2.step();
  qs.read(w2.time(), d);
  EXPECT_LT(d.imu.accel.norm(), 1e-6);
  EXPECT_LT(d.imu.gyro.norm(), 1e-9);

  // Spinning in free fall: the gyro reads the base angular velocity in IMU (= base) axes.
  World w3;
  fall.base_angular_velocity = Eigen::Vector3d(0.3, -0.2, 0.5);
  Robot spin(w3, fall);
  Sensors ss(spin, ImuConfig{}, 1);
  ss.resize(d);
  for (int k = 0; k < 50; ++k) w3.step();
  ss.read(w3.time(), d);
  EXPECT_GT(d.imu.gyro.norm(), 0.1);
  const Eigen::Matrix3d rb = spin.basePose().linear();
  EXPECT_LT((d.imu.gyro - rb.transpose() * spin.baseTwist().angular).norm(), 1e-12);
}

TEST(Sensors, SimulationsInParallelThreadsMatchASequentialRun) {
  walk::sim::SimulationSetup s;
  s.robot = walk::sim::test::standingRobot(false);
  s.imu.gyro_noise = 0.01;
  s.run.duration = 0.3;
  walk::sim::Push push;
  push.magnitude = 20;
  push.start = 0.05;
  s.pushes = {push};
  auto runOnce = [&s]() {
    walk::sim::HoldConfig hold;
    hold.kp = 300;
    hold.kd = 8;
    walk::sim::Simulation sim(s, std::make_unique<walk::sim::HoldController>(hold));
    sim.run();
    return std::pair{sim.robot().basePose().translation(), Eigen::Vector3d(sim.sensors().imu.gyro)};
  };
  const auto reference = runOnce();
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> results(3);
  std::vector<std::thread> threads;
  for (auto& r : results) threads.emplace_back([&r, &runOnce] { r = runOnce(); });
  for (auto& t : threads) t.join();
  for (const auto& r : results) {
    EXPECT_EQ(r.first, reference.first);
    EXPECT_EQ(r.second, reference.second);
  }
}

}  // namespace
