// Scores of a run from the ground truth: torque and tilt rms, CoM displacement, per-push CoM
// offsets and settle times, initial CoM, mass and support polygon, and the JSON summary fields.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "sim/sim_scoring_support.hpp"
#include "sim/sim_test_support.hpp"
#include "walk/core/contact/support_polygon.hpp"
#include "walk/core/robot/kinematics.hpp"
#include "walk/core/robot/robot_data.hpp"
#include "walk/core/robot/robot_model.hpp"
#include "walk/models/robots.hpp"
#include "walk/sim/hold_controller.hpp"
#include "walk/sim/run_summary.hpp"
#include "walk/sim/scenario.hpp"
#include "walk/sim/simulation.hpp"

namespace {

using walk::sim::RunResult;
using walk::sim::RunStatus;

constexpr double kG = 9.81;

// A fixed-base pendulum (2 kg at 0.5 m) held still at q0 = 0.6 rad by a stiff, well-damped
// servo carries the static gravity torque m g L sin(q0) at every step (the servo sags by
// tau / kp = 2 mrad, cos of which changes the torque by 0.1 %), so the rms of its torque is
// that value.
TEST(Scoring, TorqueRmsOfAHeldPendulumIsItsGravityTorque) {
  const double m = 2.0, L = 0.5, q0 = 0.6;
  walk::sim::SimulationSetup s;
  s.robot.urdf = "pendulum";
  s.robot.urdf_xml = walk::sim::test::pendulumUrdf(m, L, 1e-3);
  s.robot.base = walk::BaseType::Fixed;
  s.robot.base_pose.translation() = Eigen::Vector3d(0, 0, 2);
  s.robot.q = Eigen::VectorXd::Constant(1, q0);
  s.run.duration = 2.0;
  walk::sim::HoldConfig gains;
  gains.kp = 3000;
  gains.kd = 100;  // damping ratio kd / (2 sqrt(kp m L^2)) = 1.3
  walk::sim::Simulation sim(s, std::make_unique<walk::sim::HoldController>(gains));
  const RunResult r = sim.run();
  ASSERT_EQ(r.status, RunStatus::Completed) << r.message;
  EXPECT_NEAR(r.torque_rms, m * kG * L * std::sin(q0), 0.005 * m * kG * L * std::sin(q0));
}

// A fixed base tilted by roll 0.3 rad stays tilted by exactly that: rms and maximum are 0.3.
TEST(Scoring, BaseTiltRmsOfATiltedFixedBase) {
  walk::sim::SimulationSetup s;
  s.robot.urdf = "pendulum";
  s.robot.urdf_xml = walk::sim::test::pendulumUrdf(1.0, 0.5, 1e-3);
  s.robot.base = walk::BaseType::Fixed;
  s.robot.base_pose.translation() = Eigen::Vector3d(0, 0, 2);
  s.robot.base_pose.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()).toRotationMatrix();
  s.run.duration = 0.2;
  walk::sim::Simulation sim(s, std::make_unique<walk::sim::HoldController>());
  const RunResult r = sim.run();
  EXPECT_NEAR(r.base_tilt_rms, 0.3, 1e-9);
  EXPECT_NEAR(r.max_base_tilt, 0.3, 1e-9);
}

// The lander (6 kg) floating in zero gravity, pushed along x by F: its CoM moves by Newton's
// law whatever its joints do. With ODE's semi-implicit Euler step (v += h a, x += h v) a force
// over N steps moves the CoM by a h^2 N (N + 1) / 2 and leaves it at v = a h N.
struct FreeFlight {
  static constexpr double kMass = 6.0, kForce = 10.0, kH = 1e-3;
  static walk::sim::SimulationSetup setup(double duration) {
    walk::sim::SimulationSetup s;
    s.world.gravity.setZero();
    s.robot.urdf = "lander";
    s.robot.urdf_xml = walk::sim::test::landerUrdf();
    s.robot.base_pose.translation() = Eigen::Vector3d(0, 0, 1.0);
    s.robot.q = Eigen::VectorXd::Constant(1, 0.3);
    s.robot.feet = {"sole"};
    s.run.duration = duration;
    s.run.fall_height_ratio = 0.0;
    return s;
  }
  static walk::sim::Push push(double start, double duration, double sign = 1.0,
                              double magnitude = kForce) {
    walk::sim::Push p;
    p.link = "base";
    p.direction = Eigen::Vector3d(sign, 0, 0);
    p.magnitude = magnitude;
    p.start = start;
    p.duration = duration;
    return p;
  }
  static RunResult run(const walk::sim::SimulationSetup& s) {
    walk::sim::Simulation sim(s, std::make_unique<walk::sim::HoldController>());
    return sim.run();
  }
};

TEST(Scoring, PushOffsetsAndSettleTimeOfAFreeFlight) {
  auto s = FreeFlight::setup(1.0);
  s.pushes = {FreeFlight::push(0.2, 0.1)};
  const RunResult r = FreeFlight::run(s);
  ASSERT_EQ(r.status, RunStatus::Completed) << r.message;
  EXPECT_DOUBLE_EQ(r.total_mass, FreeFlight::kMass);  // 5 + 0.5 + 0.5 kg in the URDF
  const double a = FreeFlight::kForce / FreeFlight::kMass, h = FreeFlight::kH;
  const double n = 100;
  const double x_end = a * h * h * n * (n + 1) / 2, v = a * h * n;
  ASSERT_EQ(r.disturbances.size(), 1u);
  const auto& d = r.disturbances[0];
  EXPECT_DOUBLE_EQ(d.start, 0.2);
  EXPECT_NEAR(d.end, 0.3, 1e-12);
  EXPECT_NEAR(d.com_offset_at_end, x_end, 1e-9);
  EXPECT_NEAR(d.max_com_offset, x_end, 1e-9);  // growing during the push
  // Coasting at v to the end: the final CoM is x_end + v 0.7; the CoM is within tol of it for
  // the last tol / v of the run.
  const double x_final = x_end + v * 0.7;
  EXPECT_NEAR(r.final_com_displacement, x_final, 1e-8);
  EXPECT_NEAR(r.max_com_displacement, x_final, 1e-8);
  EXPECT_NEAR(d.settle_time, 0.7 - s.run.settle_tolerance / v, 2 * h);
  // A wider tolerance settles earlier by the same law.
  s.run.settle_tolerance = 0.02;
  EXPECT_NEAR(FreeFlight::run(s).disturbances[0].settle_time, 0.7 - 0.02 / v, 2 * h);
}

// A second, opposite push stops the flight: the first push settles when the braking CoM comes
// within tol of where it stops, sqrt(2 tol / a) before the stop; the second settles at once.
TEST(Scoring, OppositePushStopsTheFlight) {
  auto s = FreeFlight::setup(1.0);
  s.pushes = {FreeFlight::push(0.2, 0.1), FreeFlight::push(0.5, 0.1, -1.0)};
  const RunResult r = FreeFlight::run(s);
  ASSERT_EQ(r.disturbances.size(), 2u);
  const double a = FreeFlight::kForce / FreeFlight::kMass, h = FreeFlight::kH;
  const double tol = s.run.settle_tolerance;
  EXPECT_NEAR(r.disturbances[0].settle_time, 0.6 - std::sqrt(2 * tol / a) - 0.3, 2 * h);
  EXPECT_NEAR(r.disturbances[1].settle_time, 0.0, 1e-12);
  // During the second push the CoM is farthest at its end (still moving forward).
  EXPECT_NEAR(r.disturbances[1].max_com_offset, r.disturbances[1].com_offset_at_end, 1e-12);
  EXPECT_NEAR(r.final_com_displacement, r.disturbances[1].com_offset_at_end, 1e-9);
}

// No settle time when the run stops early (a push that makes the robot exceed the divergence
// speed) or when a push lasts to the end of the run; a push the run never reaches has no
// offset at its end.
TEST(Scoring, SettleTimeUndefinedWithoutARestOfTheRun) {
  auto s = FreeFlight::setup(1.0);
  s.pushes = {FreeFlight::push(0.1, 0.1), FreeFlight::push(0.5, 0.01, 1.0, 1e6),
              FreeFlight::push(0.8, 0.1)};
  RunResult r = FreeFlight::run(s);
  EXPECT_EQ(r.status, RunStatus::Diverged);
  ASSERT_EQ(r.disturbances.size(), 3u);
  for (const auto& d : r.disturbances) EXPECT_EQ(d.settle_time, -1.0);
  EXPECT_GT(r.disturbances[0].com_offset_at_end, 0.0);
  EXPECT_EQ(r.disturbances[2].com_offset_at_end, -1.0);
  EXPECT_FALSE(r.survived);

  s.pushes = {FreeFlight::push(0.9, 0.5)};
  r = FreeFlight::run(s);
  ASSERT_EQ(r.status, RunStatus::Completed);
  EXPECT_NEAR(r.disturbances[0].end, 1.0, 1e-12);  // clamped to the run
  EXPECT_EQ(r.disturbances[0].settle_time, -1.0);
  EXPECT_NEAR(r.disturbances[0].com_offset_at_end, r.final_com_displacement, 1e-12);
}

// The standing biped: total mass and initial CoM are walk::RobotModel's for the same URDF and
// stance, and the initial support polygon is the hull of the two sole rectangles (0.19 x
// 0.095 m centred below the hips at y = -+0.1): x in [-0.095, 0.095], y in [-0.1475, 0.1475].
TEST(Scoring, InitialMassComAndSupportPolygonOfTheStandingBiped) {
  walk::sim::SimulationSetup s;
  s.robot = walk::sim::test::standingRobot(true);
  s.run.duration = 0.1;
  walk::sim::HoldConfig gains;
  gains.kp = 3000;
  gains.kd = 300;
  walk::sim::Simulation sim(s, std::make_unique<walk::sim::HoldController>(gains));
  const RunResult r = sim.run();
  ASSERT_EQ(r.status, RunStatus::Completed) << r.message;

  const walk::RobotModel model = walk::RobotModel::fromUrdfFile(s.robot.urdf);
  walk::RobotData data(model);
  walk::forwardKinematics(model, data, s.robot.base_pose, s.robot.q);
  const Eigen::Vector3d com = walk::centerOfMass(model, data);
  EXPECT_NEAR(r.total_mass, model.totalMass(), 1e-9);
  EXPECT_LT((r.initial_com - com).norm(), 1e-9) << r.initial_com.transpose();

  const double hx = walk::robots::kBipedSoleLength / 2;
  const double hy = 0.1 + walk::robots::kBipedSoleWidth / 2;
  ASSERT_EQ(r.initial_support_polygon.size(), 4u);
  Eigen::Matrix2Xd points(2, 4);
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector2d v = r.initial_support_polygon[static_cast<std::size_t>(i)];
    EXPECT_NEAR(std::abs(v.x()), hx, 1e-3) << v.transpose();
    EXPECT_NEAR(std::abs(v.y()), hy, 1e-3) << v.transpose();
    points.col(i) = v;
  }
  walk::SupportPolygon polygon(8);
  ASSERT_TRUE(polygon.compute(points));
  EXPECT_NEAR(polygon.area(), 4 * hx * hy, 0.01 * 4 * hx * hy);
  // Counter-clockwise order: the polygon given is already its own hull, in order.
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector2d p0 = r.initial_support_polygon[static_cast<std::size_t>(i)];
    const Eigen::Vector2d p1 = r.initial_support_polygon[static_cast<std::size_t>((i + 1) % 4)];
    const Eigen::Vector2d p2 = r.initial_support_polygon[static_cast<std::size_t>((i + 2) % 4)];
    const Eigen::Vector2d e1 = p1 - p0, e2 = p2 - p1;
    EXPECT_GT(e1.x() * e2.y() - e1.y() * e2.x(), 0.0);
  }
}

// The JSON summary carries every score at the top level, under the names the runner reads,
// with the values of the RunResult; the existing fields keep their names.
TEST(Scoring, SummaryJsonHasTheScores) {
  auto scenario = walk::sim::loadScenario(
      std::string(WALK_SOURCE_DIR) + "/sim/scenarios/biped_push_hold.yaml",
      walk::sim::ControllerRegistry::withBuiltins(), &walk::sim::test::shippedPosture,
      {"duration=1.5", "scoring.settle_tolerance=0.004"});
  walk::sim::Simulation sim(scenario.setup, std::move(scenario.controller));
  const RunResult r = sim.run();
  const auto j = nlohmann::json::parse(walk::sim::summaryJson(scenario, r, "log.csv"));
  for (const char* key : {"status", "fell", "fall_time", "final_com", "max_com_displacement",
                          "max_base_tilt", "log"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["survived"], r.survived);
  EXPECT_TRUE(j["survived"].get<bool>());
  EXPECT_EQ(j["non_foot_contact"], false);
  EXPECT_EQ(j["non_foot_contact_time"], -1.0);
  EXPECT_EQ(j["non_foot_contact_body"], "");
  EXPECT_EQ(j["torque_rms"], r.torque_rms);
  EXPECT_GT(r.torque_rms, 1.0);  // a standing biped's knees and hips carry its weight
  EXPECT_EQ(j["final_com_displacement"], r.final_com_displacement);
  EXPECT_EQ(j["base_tilt_rms"], r.base_tilt_rms);
  EXPECT_LE(r.base_tilt_rms, r.max_base_tilt);
  EXPECT_EQ(j["total_mass"], r.total_mass);
  EXPECT_EQ(j["settle_tolerance"], 0.004);
  ASSERT_EQ(j["initial_com"].size(), 3u);
  EXPECT_EQ(j["initial_com"][2], r.initial_com.z());
  ASSERT_EQ(j["initial_support_polygon"].size(), r.initial_support_polygon.size());
  EXPECT_EQ(j["initial_support_polygon"][0][1], r.initial_support_polygon[0].y());
  ASSERT_EQ(j["disturbances"].size(), 1u);
  const auto& d = j["disturbances"][0];
  EXPECT_EQ(d["start"], 1.0);
  EXPECT_NEAR(d["end"].get<double>(), 1.1, 1e-12);
  EXPECT_EQ(d["com_offset_at_end"], r.disturbances[0].com_offset_at_end);
  EXPECT_EQ(d["max_com_offset"], r.disturbances[0].max_com_offset);
  EXPECT_EQ(d["settle_time"], r.disturbances[0].settle_time);
  // Offsets are from the initial CoM (they include the stance's settling drift): the largest
  // during the push is at least the one at its end and at most the run's largest.
  EXPECT_GE(r.disturbances[0].max_com_offset, r.disturbances[0].com_offset_at_end);
  EXPECT_GE(r.disturbances[0].com_offset_at_end, 0.0);
  EXPECT_LE(r.disturbances[0].max_com_offset, r.max_com_displacement);
  EXPECT_GE(r.disturbances[0].settle_time, 0.0);  // completed: a settle time exists
  EXPECT_LT(r.disturbances[0].settle_time, 1.5 - 1.1);
}

}  // namespace
