// Moving ground: oscillating platforms and the tilting plane are kinematic bodies whose
// contacts carry what rests on them along; the biped stands on oscillating platforms; the
// scenario keys load strictly.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "sim/sim_test_support.hpp"
#include "walk/core/error.hpp"
#include "walk/sim/hold_controller.hpp"
#include "walk/sim/scenario.hpp"
#include "walk/sim/simulation.hpp"
#include "walk/sim/world.hpp"

namespace {

using walk::sim::PlatformConfig;
using walk::sim::TerrainType;
using walk::sim::World;
using walk::sim::WorldConfig;

constexpr double kG = 9.81;

// A box resting on a platform that oscillates at 2 Hz by +-20 mm (peak acceleration
// a = A w^2 = 3.2 m/s^2 < g, so the box never lifts off) follows it. The box (1 kg, four
// contact corners of stiffness k = 5e5 N/m) sits on springs with the quasi-static sag
// m (g + zdd) / (4 k) in [3.3, 6.5] um, and their natural frequency sqrt(4 k / m) = 1414
// rad/s is far above the 12.6 rad/s forcing, so the box bottom stays within 0.1 mm (15x the
// sag) of the platform top. Without the platform velocity in the contacts the box would lag
// by about v h / ERP = 0.25 mm / 0.2 = 1.3 mm.
TEST(MovingGround, BoxOnOscillatingPlatformFollowsIt) {
  WorldConfig wc;
  wc.terrain.type = TerrainType::Platforms;
  PlatformConfig p;
  p.position = Eigen::Vector2d(0.3, -0.2);
  p.size = Eigen::Vector3d(0.5, 0.5, 0.1);
  p.amplitude = 0.02;
  p.frequency = 2.0;
  p.phase = 0.0;
  wc.terrain.platforms = {p};
  World world(wc);
  const double half = 0.05;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(0.3, -0.2, half);
  const int box = world.addBox(1.0, Eigen::Vector3d(0.2, 0.2, 2 * half), pose);
  const double w = 2 * M_PI * p.frequency;
  double worst = 0.0, worst_v = 0.0;
  int lifted = 0;
  for (int k = 0; k < 2000; ++k) {
    world.step();
    const double t = world.time();
    const double top = p.amplitude * std::sin(w * t);  // height 0 + z(t)
    // terrainHeight reports the current platform top (and the floor off the platform).
    ASSERT_NEAR(world.terrainHeight(0.3, -0.2), top, 1e-12);
    ASSERT_NEAR(world.terrainHeight(2.0, 2.0), -0.1, 1e-12);
    const walk::sim::BodyState s = world.bodyState(box);
    if (k >= 100) {  // after the first contact transient
      worst = std::max(worst, std::abs(s.position.z() - half - top));
      worst_v = std::max(worst_v, std::abs(s.linear_velocity.z() - p.amplitude * w * std::cos(w * t)));
    }
    if (world.bodyContactWrench(box).terrain_contacts == 0) ++lifted;
  }
  EXPECT_LT(worst, 1e-4);
  EXPECT_LT(worst_v, 0.01 * p.amplitude * w);  // 1 % of the platform's peak speed
  EXPECT_EQ(lifted, 0);
}

// Two platforms out of phase: each top follows its own law.
TEST(MovingGround, PlatformsOutOfPhaseMoveOppositely) {
  WorldConfig wc;
  wc.terrain.type = TerrainType::Platforms;
  wc.terrain.platforms = walk::sim::defaultPlatforms();
  for (auto& p : wc.terrain.platforms) {
    p.amplitude = 0.002;
    p.frequency = 1.0;
  }
  wc.terrain.platforms[1].phase = M_PI;
  World world(wc);
  for (int k = 0; k < 250; ++k) world.step();  // t = 0.25 s: sin = 1
  EXPECT_NEAR(world.terrainHeight(0.0, -0.1), 0.002, 1e-9);
  EXPECT_NEAR(world.terrainHeight(0.0, 0.1), -0.002, 1e-9);
}

// The plane tilts to its angle about the x axis with the quintic ramp; a box resting on it with
// friction mu = 2 > tan(0.3) does not slide and turns with it: at the end its up axis is
// tilted by the plane's angle and its centre is where the rotation takes it.
TEST(MovingGround, TiltingPlaneReachesItsAngleAndCarriesABox) {
  WorldConfig wc;
  wc.terrain.type = TerrainType::Tilting;
  wc.terrain.tilt_axis = 0.0;  // about +x: points at +y rise
  wc.terrain.tilt_angle = 0.3;
  wc.terrain.tilt_start = 0.2;
  wc.terrain.tilt_duration = 1.0;
  wc.contact.friction = 2.0;
  World world(wc);
  const double half = 0.05;
  const Eigen::Vector3d start(0.0, 0.5, half);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = start;
  const int box = world.addBox(1.0, Eigen::Vector3d(0.2, 0.2, 2 * half), pose);
  for (int k = 0; k < 2000; ++k) {
    world.step();
    const double t = world.time();
    if (t <= 0.2) {
      ASSERT_NEAR(world.terrainHeight(0.3, 1.0), 0.0, 1e-12);
    }
    if (std::abs(t - 0.7) < 1e-9) {
      // Half-way through the ramp the quintic gives exactly half the angle.
      EXPECT_NEAR(world.terrainHeight(0.3, 1.0), std::tan(0.15), 1e-9);
    }
  }
  // The plane: z = y tan(theta) on the tilted plane through the origin.
  EXPECT_NEAR(world.terrainHeight(0.7, 1.0), std::tan(0.3), 1e-9);
  EXPECT_NEAR(world.terrainHeight(0.0, -2.0), -2.0 * std::tan(0.3), 1e-9);
  const walk::sim::BodyState s = world.bodyState(box);
  const Eigen::Vector3d up = s.orientation.toRotationMatrix().col(2);
  EXPECT_NEAR(std::acos(up.z()), 0.3, 0.01);
  EXPECT_LT(up.y(), 0.0);  // turned about +x: the up axis leans to -y
  const Eigen::Vector3d expected = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()) * start;
  EXPECT_LT((s.position - expected).norm(), 0.002) << s.position.transpose();
  EXPECT_GT(world.bodyContactWrench(box).terrain_contacts, 0);
}

// The shipped biped under `hold` (kp 3000, kd 300, servo, Dantzig) stands on platforms moving
// in phase by +-2 mm at 1 Hz for 2 s: it survives, only the soles touch, and its base rides
// the platforms: against the same run on still platforms the base height differs by the
// platform offset z(t) within 0.5 mm (the legs' PD compliance under the extra inertial load
// M A w^2 = 3.3 N is far below that).
TEST(MovingGround, BipedStandsOnOscillatingPlatforms) {
  auto setup = [](double amplitude) {
    walk::sim::SimulationSetup s;
    s.robot = walk::sim::test::standingRobot(true);
    s.world.method = walk::sim::StepMethod::Dantzig;
    s.world.terrain.type = TerrainType::Platforms;
    s.world.terrain.platforms = walk::sim::defaultPlatforms();
    for (auto& p : s.world.terrain.platforms) {
      p.amplitude = amplitude;
      p.frequency = 1.0;
    }
    s.run.duration = 2.0;
    return s;
  };
  walk::sim::HoldConfig gains;
  gains.kp = 3000;
  gains.kd = 300;
  walk::sim::Simulation moving(setup(0.002), std::make_unique<walk::sim::HoldController>(gains));
  walk::sim::Simulation still(setup(0.0), std::make_unique<walk::sim::HoldController>(gains));
  const double w = 2 * M_PI;
  double worst = 0.0;
  while (moving.step()) {
    ASSERT_TRUE(still.step());
    const double t = moving.world().time();
    const double dz = moving.robot().basePose().translation().z() -
                      still.robot().basePose().translation().z();
    worst = std::max(worst, std::abs(dz - 0.002 * std::sin(w * t)));
  }
  EXPECT_LT(worst, 5e-4);
  const walk::sim::RunResult r = moving.run();
  EXPECT_EQ(r.status, walk::sim::RunStatus::Completed) << r.message;
  EXPECT_TRUE(r.survived);
  EXPECT_FALSE(r.non_foot_contact) << r.non_foot_contact_body;
  EXPECT_LT(r.max_base_tilt, 0.02);
  EXPECT_NEAR(r.simulated_time, 2.0, 1e-9);
}

// Scenario keys: platforms and tilting load strictly; unknown keys name their path.
TEST(MovingGround, ScenarioKeysLoadStrictly) {
  const auto registry = walk::sim::ControllerRegistry::withBuiltins();
  const std::string head =
      "duration: 0.1\nrobot: {urdf: models/robots/biped.urdf, posture: nominal, feet: [r_sole, "
      "l_sole]}\ncontroller: {type: hold}\n";
  const std::string dir = WALK_SOURCE_DIR;
  auto s = walk::sim::parseScenario(
      head + "terrain: {type: platforms, platforms: [{position: [0, -0.1], size: [0.3, 0.15, "
             "0.1], amplitude: 0.002, frequency: 2, phase: 0}, {position: [0, 0.1], "
             "amplitude: 0.002, frequency: 2, phase: 3.141592653589793}]}\n",
      "platforms.yaml", dir, registry, &walk::sim::test::shippedPosture);
  ASSERT_EQ(s.setup.world.terrain.platforms.size(), 2u);
  EXPECT_EQ(s.setup.world.terrain.platforms[1].phase, M_PI);
  EXPECT_EQ(s.setup.world.terrain.platforms[1].size, Eigen::Vector3d(0.3, 0.15, 0.1));
  // The dump reloads to the same platforms.
  auto again = walk::sim::parseScenario(walk::sim::dumpScenario(s), "dump.yaml", dir, registry);
  ASSERT_EQ(again.setup.world.terrain.platforms.size(), 2u);
  EXPECT_EQ(again.setup.world.terrain.platforms[1].phase, M_PI);
  EXPECT_EQ(again.setup.world.terrain.platforms[0].amplitude, 0.002);

  auto t = walk::sim::parseScenario(
      head + "terrain: {type: tilting, tilt_axis: 1.5707963267948966, tilt_angle: 0.1, "
             "tilt_start: 0.5, tilt_duration: 2}\n",
      "tilting.yaml", dir, registry, &walk::sim::test::shippedPosture);
  EXPECT_EQ(t.setup.world.terrain.type, TerrainType::Tilting);
  EXPECT_EQ(t.setup.world.terrain.tilt_duration, 2.0);

  auto fails = [&](const std::string& yaml, const std::string& key) {
    try {
      walk::sim::parseScenario(head + yaml, "bad.yaml", dir, registry,
                               &walk::sim::test::shippedPosture);
      ADD_FAILURE() << "accepted: " << yaml;
    } catch (const walk::Error& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("bad.yaml"), std::string::npos) << e.what();
    }
  };
  fails("terrain: {type: platforms, platforms: [{position: [0, 0], amplitud: 1}]}\n",
        "terrain.platforms[0].amplitud");
  fails("terrain: {type: platforms, platforms: [{position: [0, 0], amplitude: 2}]}\n",
        "terrain.platforms[0].amplitude");
  fails("terrain: {type: platforms, platforms: [{size: [1, 1, 1]}]}\n", "position");
  fails("terrain: {type: platforms, platforms: [{position: [0, 0], size: [1, 0, 1]}]}\n",
        "terrain.platforms[0].size");
  fails("terrain: {type: platforms, platforms: []}\n", "terrain.platforms");
  fails("terrain: {type: tilting, tilt_angle: 2}\n", "terrain.tilt_angle");
  fails("terrain: {type: tilting, tilt_duration: 0}\n", "terrain.tilt_duration");
  fails("terrain: {type: plane, tilt_angle: 0.1}\n", "terrain.tilt_angle");
}

}  // namespace
