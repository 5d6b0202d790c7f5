// The shipped robots standing under `hold`: foot forces carry the weight, the CoP from the
// foot sensors is below the CoM, the IMU reads +g; pushes change the momentum by their impulse.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/sim_test_support.hpp"
#include "walk/sim/hold_controller.hpp"
#include "walk/sim/scenario.hpp"
#include "walk/sim/simulation.hpp"

namespace {

using walk::sim::Simulation;
using walk::sim::SimulationSetup;

SimulationSetup bipedSetup(walk::sim::StepMethod method) {
  SimulationSetup s;
  s.world.method = method;
  s.robot = walk::sim::test::standingRobot(true);
  s.imu.link = "imu";
  s.run.duration = 2.0;
  return s;
}

SimulationSetup quadrupedSetup(walk::sim::StepMethod method) {
  SimulationSetup s;
  s.world.method = method;
  s.robot = walk::sim::test::standingRobot(false);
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
    const auto& truth = sim.groundTruth();
    r.up += truth.imu_orientation.inverse() * Eigen::Vector3d(0, 0, 9.81);
    r.cop += truth.zmp.head<2>();
    r.com += truth.com.head<2>();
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

TEST(WarmStart, ChangesNothingButRoundOffInAnExactSolve) {
  // Dantzig solves each step exactly, so starting the joints from their last wrenches (the
  // unknowns shifted by a known part) must give the same motion.
  SimulationSetup cold = bipedSetup(walk::sim::StepMethod::Dantzig);
  cold.run.duration = 0.5;
  SimulationSetup warm = cold;
  warm.world.warm_start = 1.0;
  walk::sim::HoldConfig hold{3000.0, 300.0};
  Simulation a(cold, std::make_unique<walk::sim::HoldController>(hold));
  Simulation b(warm, std::make_unique<walk::sim::HoldController>(hold));
  a.run();
  b.run();
  ASSERT_EQ(a.status(), walk::sim::RunStatus::Completed);
  ASSERT_EQ(b.status(), walk::sim::RunStatus::Completed);
  // The two runs did move (settling on the contacts) and moved alike.
  EXPECT_GT((a.robot().jointPositions() - cold.robot.q).norm(), 1e-4);
  EXPECT_LT((a.robot().jointPositions() - b.robot().jointPositions()).norm(), 1e-8);
  EXPECT_LT((a.robot().basePose().translation() - b.robot().basePose().translation()).norm(),
            1e-9);
  EXPECT_LT((a.robot().jointTorques() - b.robot().jointTorques()).norm(), 1e-5);
}

using walk::sim::test::shippedPosture;

// The shipped standing scenarios with the fast QuickStep settings they shipped before the exact
// solver (8 sweeps biped, 4 quadruped, sor 1, warm start 0.9; test_contact_fidelity.cpp covers
// the shipped Dantzig solver) and without
// sensor noise, for 6 s: after 1 s of settling the base height stays within 0.5 mm of its
// value at 1 s, the base tilts less than 0.03 rad and the CoM moves less than 12 mm (the
// Dantzig solver: 0.013 mm, 0.013 rad, 5 mm for the biped); over the last 0.5 s the feet carry
// M g within 1 % and the CoP is within 2 mm of the CoM projection.
void expectShippedScenarioStands(const char* file, int sweeps) {
  auto s = walk::sim::loadScenario(std::string(WALK_SOURCE_DIR) + "/sim/scenarios/" + file,
                                   walk::sim::ControllerRegistry::withBuiltins(), &shippedPosture,
                                   {"duration=6.0", "world.method=quickstep",
                                    "world.iterations=" + std::to_string(sweeps),
                                    "world.sor=1.0", "world.warm_start=0.9"});
  ASSERT_EQ(s.setup.world.method, walk::sim::StepMethod::QuickStep) << file;
  s.setup.imu = walk::sim::ImuConfig{};
  s.setup.imu.link = "imu";
  Simulation sim(s.setup, std::move(s.controller));
  const double weight = sim.robot().totalMass() * 9.81;
  double z1 = 0.0, drift = 0.0, fz = 0.0;
  Eigen::Vector2d cop = Eigen::Vector2d::Zero(), com = Eigen::Vector2d::Zero();
  int samples = 0;
  while (sim.step()) {
    const double t = sim.world().time(), z = sim.robot().basePose().translation().z();
    if (std::abs(t - 1.0) < 1e-9) z1 = z;
    if (t > 1.0) drift = std::max(drift, std::abs(z - z1));
    if (t > 5.5) {
      const auto& d = sim.sensors();
      for (std::size_t i = 0; i < d.feet.size(); ++i) {
        fz += (sim.robot().linkPose(sim.robot().footLink(static_cast<int>(i))).linear() *
               d.feet[i].force).z();
      }
      cop += sim.groundTruth().zmp.head<2>();
      com += sim.groundTruth().com.head<2>();
      ++samples;
    }
  }
  const auto& r = sim.result();
  ASSERT_EQ(r.status, walk::sim::RunStatus::Completed) << file << ": " << r.message;
  EXPECT_LT(drift, 0.5e-3) << file;
  EXPECT_LT(r.max_base_tilt, 0.03) << file;
  EXPECT_LT(r.max_com_displacement, 12e-3) << file;
  ASSERT_GT(samples, 0);
  EXPECT_NEAR(fz / samples, weight, 0.01 * weight) << file;
  EXPECT_LT((cop - com).norm() / samples, 2e-3) << file;
}

TEST(Standing, ShippedBipedScenarioStandsUnderItsQuickStepSolver) {
  expectShippedScenarioStands("biped_stand_hold.yaml", 8);
}

TEST(Standing, ShippedQuadrupedScenarioStandsUnderItsQuickStepSolver) {
  expectShippedScenarioStands("quadruped_stand_hold.yaml", 4);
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
