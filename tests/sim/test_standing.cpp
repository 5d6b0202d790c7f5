// The shipped robots standing under `hold`: foot forces carry the weight, the CoP from the
// foot sensors is below the CoM, the IMU reads +g; pushes change the momentum by their impulse.
#include <gtest/gtest.h>

#include <cmath>

#include "walk/models/robots.hpp"
#include "walk/sim/hold_controller.hpp"
#include "walk/sim/simulation.hpp"

namespace {

using walk::sim::Simulation;
using walk::sim::SimulationSetup;

SimulationSetup bipedSetup(walk::sim::StepMethod method) {
  SimulationSetup s;
  s.world.method = method;
  s.robot.urdf = walk::robots::bipedUrdfPath();
  s.robot.base_pose.translation() = Eigen::Vector3d(0, 0, walk::robots::bipedNominalBaseHeight());
  s.robot.q = walk::robots::bipedNominalStance();
  s.robot.feet = {"r_sole", "l_sole"};
  s.imu.link = "imu";
  s.run.duration = 2.0;
  return s;
}

SimulationSetup quadrupedSetup(walk::sim::StepMethod method) {
  SimulationSetup s;
  s.world.method = method;
  s.robot.urdf = walk::robots::quadrupedUrdfPath();
  s.robot.base_pose.translation() =
      Eigen::Vector3d(0, 0, walk::robots::quadrupedNominalBaseHeight());
  s.robot.q = walk::robots::quadrupedNominalStance();
  s.robot.feet = {"FR_foot", "FL_foot", "HR_foot", "HL_foot"};
  s.imu.link = "imu";
  s.run.duration = 2.0;
  return s;
}

struct Standing {
  double normal_force = 0.0;  // mean total foot F_z [N]
  double weight = 0.0;        // M g [N]
  Eigen::Vector2d cop = Eigen::Vector2d::Zero();  // mean measured ZMP [m]
  Eigen::Vector2d com = Eigen::Vector2d::Zero();  // mean CoM ground projection [m]
  Eigen::Vector3d accel = Eigen::Vector3d::Zero();  // mean IMU specific force
  Eigen::Vector3d gyro = Eigen::Vector3d::Zero();
  Eigen::Vector3d up = Eigen::Vector3d::Zero();  // mean of R_imu^T (0, 0, g)
  bool completed = false;
};

// Settles for 1.5 s, then averages over the last 0.5 s.
Standing stand(const SimulationSetup& setup, double kp, double kd) {
  walk::sim::HoldConfig hold;
  hold.kp = kp;
  hold.kd = kd;
  Simulation sim(setup, std::make_unique<walk::sim::HoldController>(hold));
  Standing r;
  r.weight = sim.robot().totalMass() * 9.81;
  int samples = 0;
  while (sim.step()) {
    if (sim.world().time() <= 1.5) continue;
    const auto& s = sim.sensors();
    // Summed normal force: the foot forces rotated from the sole frames to world.
    double fz = 0.0;
    for (std::size_t i = 0; i < s.feet.size(); ++i) {
      const auto sole = sim.robot().linkPose(sim.robot().footLink(static_cast<int>(i)));
      fz += (sole.linear() * s.feet[i].force).z();
    }
    r.normal_force += fz;
    // Expected specific force at rest: world up (+g) in IMU axes.
    r.up += s.imu.orientation.inverse() * Eigen::Vector3d(0, 0, 9.81);
    r.cop += s.zmp.head<2>();
    r.com += s.com.head<2>();
    r.accel += s.imu.accel;
    r.gyro += s.imu.gyro;
    ++samples;
  }
  r.completed = sim.status() == walk::sim::RunStatus::Completed;
  r.normal_force /= samples;
  r.cop /= samples;
  r.com /= samples;
  r.accel /= samples;
  r.gyro /= samples;
  r.up /= samples;
  return r;
}

void expectStanding(const Standing& r, const char* what) {
  EXPECT_TRUE(r.completed) << what;
  EXPECT_NEAR(r.normal_force, r.weight, 0.01 * r.weight) << what;
  EXPECT_LT((r.cop - r.com).norm(), 2e-3) << what << " cop " << r.cop.transpose() << " com "
                                         << r.com.transpose();
  // IMU at rest (noise off): +g along the world up axis seen in IMU axes, nearly the IMU z.
  EXPECT_LT((r.accel - r.up).norm(), 1e-3 * 9.81) << what << " accel " << r.accel.transpose();
  EXPECT_GT(r.up.z(), 0.99 * 9.81) << what;
  EXPECT_LT(r.gyro.norm(), 1e-3) << what;
}

TEST(Standing, BipedUnderHold) {
  // (QuickStep with 8 sweeps is too soft for a 41 kg biped on stiff servos: Dantzig only.)
  expectStanding(stand(bipedSetup(walk::sim::StepMethod::Dantzig), 3000.0, 300.0), "biped");
}

TEST(Standing, QuadrupedUnderHold) {
  expectStanding(stand(quadrupedSetup(walk::sim::StepMethod::Dantzig), 300.0, 8.0), "quadruped");
}

TEST(Push, ChangesTheBaseMomentumByItsImpulse) {
  // The quadruped falling freely (no contact yet) with a push on its body: the total linear
  // momentum changes by F * T + M g t.
  SimulationSetup s = quadrupedSetup(walk::sim::StepMethod::Dantzig);
  s.robot.base_pose.translation().z() = 5.0;
  s.run.duration = 0.3;
  s.run.fall_height_ratio = 0.0;
  walk::sim::Push push;
  push.point = Eigen::Vector3d(0.05, 0.02, 0.03);
  push.direction = Eigen::Vector3d(1.0, 0.5, 0.2);
  push.magnitude = 80.0;
  push.start = 0.1;
  push.duration = 0.1;
  s.pushes = {push};
  Simulation sim(s, std::make_unique<walk::sim::HoldController>());
  const Eigen::Vector3d p0 = sim.robot().linearMomentum();
  const auto result = sim.run();
  ASSERT_EQ(result.status, walk::sim::RunStatus::Completed) << result.message;
  const double mass = sim.robot().totalMass();
  const Eigen::Vector3d impulse = push.force() * push.duration;
  const Eigen::Vector3d change =
      sim.robot().linearMomentum() - p0 - mass * s.world.gravity * result.simulated_time;
  EXPECT_LT((change - impulse).norm(), 0.02 * impulse.norm())
      << change.transpose() << " vs " << impulse.transpose();
}

}  // namespace
