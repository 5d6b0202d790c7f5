// Robot from URDF: pendulum physics, merging of fixed links, joint order, actuation, and the
// ODE robot's mass and CoM against walk::RobotModel.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <fstream>
#include <random>
#include <sstream>

#include "sim/sim_test_support.hpp"
#include "support/error_of.hpp"
#include "support/random_urdf.hpp"
#include "walk/core/data_path.hpp"
#include "walk/core/error.hpp"
#include "walk/core/robot/kinematics.hpp"
#include "walk/core/robot/robot_data.hpp"
#include "walk/core/robot/robot_model.hpp"
#include "walk/sim/robot.hpp"
#include "walk/sim/world.hpp"

namespace {

using walk::sim::Robot;
using walk::sim::RobotConfig;
using walk::sim::World;
using walk::sim::WorldConfig;

constexpr double kG = 9.81;

RobotConfig pendulumConfig(const std::string& xml, double q0) {
  RobotConfig rc;
  rc.urdf_xml = xml;
  rc.base = walk::BaseType::Fixed;
  rc.base_pose.translation() = Eigen::Vector3d(0, 0, 2.0);  // far above the ground
  rc.q = Eigen::VectorXd::Constant(1, q0);
  return rc;
}

// Upward zero crossings of q, linearly interpolated [s].
std::vector<double> upwardCrossings(World& world, Robot& robot, double duration) {
  std::vector<double> t;
  double prev = robot.jointPositions()[0];
  const int steps = static_cast<int>(std::lround(duration / world.timeStep()));
  for (int k = 0; k < steps; ++k) {
    world.step();
    const double q = robot.jointPositions()[0];
    if (prev < 0.0 && q >= 0.0) {
      t.push_back(world.time() - world.timeStep() * q / (q - prev));
    }
    prev = q;
  }
  return t;
}

TEST(Robot, PendulumPeriodMatchesSmallAngleTheory) {
  const double m = 2.0, l = 0.5, ic = 0.01;
  const double period = 2.0 * M_PI * std::sqrt((ic + m * l * l) / (m * kG * l));
  for (double h : {1e-3, 5e-4}) {
    WorldConfig wc;
    wc.time_step = h;
    World world(wc);
    Robot robot(world, pendulumConfig(walk::sim::test::pendulumUrdf(m, l, ic), 0.02));
    const auto t = upwardCrossings(world, robot, 3.5 * period);
    ASSERT_GE(t.size(), 3u);
    const double measured = (t.back() - t.front()) / static_cast<double>(t.size() - 1);
    EXPECT_NEAR(measured, period, 0.005 * period) << "h = " << h;
  }
}

// Largest relative energy error of a frictionless pendulum swinging from 1 rad over 3 s.
double energyDrift(double h) {
  const double m = 2.0, l = 0.5, ic = 0.01;
  WorldConfig wc;
  wc.time_step = h;
  World world(wc);
  Robot robot(world, pendulumConfig(walk::sim::test::pendulumUrdf(m, l, ic), 1.0));
  const auto energy = [&] {
    const double q = robot.jointPositions()[0], qd = robot.jointVelocities()[0];
    return 0.5 * (ic + m * l * l) * qd * qd + m * kG * l * (1.0 - std::cos(q));
  };
  const double e0 = energy();
  double worst = 0.0;
  const int steps = static_cast<int>(std::lround(3.0 / h));
  for (int k = 0; k < steps; ++k) {
    world.step();
    worst = std::max(worst, std::abs(energy() - e0) / e0);
  }
  return worst;
}

TEST(Robot, FrictionlessPendulumEnergyDriftShrinksWithStepSize) {
  // Stated bound: relative energy error below 0.5 % at h = 1 ms over 3 s, and about halved by
  // every halving of h (ODE's semi-implicit Euler has an O(h) energy error; measured 2.1e-3,
  // 1.0e-3, 5.2e-4).
  const double d1 = energyDrift(1e-3), d2 = energyDrift(5e-4), d4 = energyDrift(2.5e-4);
  EXPECT_LT(d1, 5e-3);
  EXPECT_LT(d2, 0.6 * d1);
  EXPECT_LT(d4, 0.6 * d2);
}

TEST(Robot, ServoHoldsAgainstGravityWithTheStaticTorque) {
  const double m = 2.0, l = 0.5;
  World world;
  Robot robot(world, pendulumConfig(walk::sim::test::pendulumUrdf(m, l, 0.01, "revolute", 50.0),
                                    0.4));
  auto cmd = walk::sim::JointCommand::zero(Eigen::VectorXd::Constant(1, 0.4));
  cmd.kp[0] = 2000.0;
  cmd.kd[0] = 20.0;
  ASSERT_TRUE(robot.setCommand(cmd));
  for (int k = 0; k < 2000; ++k) world.step();
  const double q = robot.jointPositions()[0];
  // Gravity torque about +y on the bob at angle q is -m g l sin q; the servo balances it.
  const double tau_g = m * kG * l * std::sin(q);
  EXPECT_NEAR(robot.jointTorques()[0], tau_g, 0.01 * tau_g);
  // Static deflection of the implicit PD: kp (q_ref - q) = m g l sin q.
  EXPECT_NEAR(cmd.kp[0] * (0.4 - q), tau_g, 0.01 * tau_g);
  EXPECT_NEAR(robot.jointVelocities()[0], 0.0, 1e-6);
}

TEST(Robot, ServoWithSubnormalGainsStaysFinite) {
  // h kp + kd underflows: no motor (its CFM would be infinite), no NaN.
  World world;
  Robot robot(world, pendulumConfig(walk::sim::test::pendulumUrdf(2.0, 0.5, 0.01), 0.5));
  auto cmd = walk::sim::JointCommand::zero(Eigen::VectorXd::Constant(1, 0.0));
  cmd.kp[0] = 5e-324;
  cmd.kd[0] = 0.0;
  ASSERT_TRUE(robot.setCommand(cmd));
  for (int k = 0; k < 200; ++k) world.step();
  EXPECT_TRUE(std::isfinite(robot.jointPositions()[0]));
  EXPECT_TRUE(std::isfinite(robot.jointTorques()[0]));
}

TEST(Robot, TorqueSaturatesAtTheEffortLimit) {
  const double m = 2.0, l = 0.5;
  for (auto mode : {walk::sim::ActuatorMode::Servo, walk::sim::ActuatorMode::Torque}) {
    World world;
    RobotConfig rc = pendulumConfig(walk::sim::test::pendulumUrdf(m, l, 0.01, "continuous", 3.0),
                                    0.0);
    rc.actuation = mode;
    Robot robot(world, rc);
    auto cmd = walk::sim::JointCommand::zero(Eigen::VectorXd::Constant(1, 1.5));
    cmd.kp[0] = 500.0;
    cmd.kd[0] = 5.0;
    robot.setCommand(cmd);
    double max_tau = 0.0;
    for (int k = 0; k < 1000; ++k) {
      world.step();
      max_tau = std::max(max_tau, std::abs(robot.jointTorques()[0]));
    }
    EXPECT_LE(max_tau, 3.0 + 1e-6);
    EXPECT_GT(max_tau, 2.9);
    // 3 N m cannot hold the 9.81 N m needed near 1.5 rad: the pendulum stays well short of it.
    EXPECT_LT(robot.jointPositions()[0], 0.6);
  }
}

// The pendulum of pendulumUrdf with the revolute limits [lower, upper] instead of [-3, 3]
// (effort 0: unlimited).
std::string pendulumWithLimits(double lower, double upper, double effort = 0.0) {
  std::string xml = walk::sim::test::pendulumUrdf(2.0, 0.5, 0.01, "revolute", effort);
  const std::string limits = "lower='-3' upper='3'";
  const std::size_t at = xml.find(limits);
  EXPECT_NE(at, std::string::npos);
  std::ostringstream s;
  s.precision(17);
  s << "lower='" << lower << "' upper='" << upper << "'";
  return xml.replace(at, limits.size(), s.str());
}

// Largest and final q of the passive pendulum over 2 s.
std::pair<double, double> passiveSwing(double lower, double upper, double q0, bool largest) {
  World world;
  Robot robot(world, pendulumConfig(pendulumWithLimits(lower, upper), q0));
  double extreme = q0;
  for (int k = 0; k < 2000; ++k) {
    world.step();
    const double q = robot.jointPositions()[0];
    extreme = largest ? std::max(extreme, q) : std::min(extreme, q);
  }
  return {extreme, robot.jointPositions()[0]};
}

TEST(Robot, HingeStopsBeyondPiHold) {
  // ODE's hinge angle is wrapped into (-pi, pi]; stops outside that range are re-expressed in
  // the wrapped angle every step. Started just past the top (q = +-3.3), gravity drives the bob
  // on into the stop at +-4 rad and holds it there (without the stop it swings down to 2 pi).
  const auto [high, high_end] = passiveSwing(-1.0, 4.0, 3.3, true);
  EXPECT_LT(high, 4.0 + 0.03);
  EXPECT_NEAR(high_end, 4.0, 0.02);
  const auto [low, low_end] = passiveSwing(-4.0, 1.0, -3.3, false);
  EXPECT_GT(low, -4.0 - 0.03);
  EXPECT_NEAR(low_end, -4.0, 0.02);
  // A range wider than a turn: the stop at 5 rad is met on the way down to 2 pi.
  const auto [wide, wide_end] = passiveSwing(-5.0, 5.0, 3.3, true);
  EXPECT_LT(wide, 5.0 + 0.03);
  EXPECT_NEAR(wide_end, 5.0, 0.02);
}

TEST(Robot, WideHingeLimitsLetTheJointPassThroughPi) {
  // A servo from 2.8 rad to 3.6 rad inside the limits [-1, 4]: no stop in the way at pi.
  World world;
  Robot robot(world, pendulumConfig(pendulumWithLimits(-1.0, 4.0), 2.8));
  auto cmd = walk::sim::JointCommand::zero(Eigen::VectorXd::Constant(1, 3.6));
  cmd.kp[0] = 2000.0;
  cmd.kd[0] = 50.0;
  ASSERT_TRUE(robot.setCommand(cmd));
  for (int k = 0; k < 2000; ++k) world.step();
  // Static deflection of the implicit PD against gravity: kp (3.6 - q) = m g l sin q.
  const double q = robot.jointPositions()[0];
  EXPECT_NEAR(cmd.kp[0] * (3.6 - q), 2.0 * kG * 0.5 * std::sin(q), 0.05);
  EXPECT_NEAR(q, 3.6, 0.01);
}

// Servo of the limited pendulum: to target_1 for 1 s, then to target_2 for 1 s; returns the
// largest q and the final q; fails the test on a non-finite torque.
std::pair<double, double> servoThereAndBack(double lower, double upper, double effort,
                                            double q0, double target_1, double target_2,
                                            walk::sim::StepMethod method) {
  WorldConfig wc;
  wc.method = method;
  wc.iterations = 8;
  World world(wc);
  Robot robot(world, pendulumConfig(pendulumWithLimits(lower, upper, effort), q0));
  auto cmd = walk::sim::JointCommand::zero(Eigen::VectorXd::Constant(1, target_1));
  cmd.kp[0] = 2000.0;
  cmd.kd[0] = 50.0;
  double largest = q0;
  for (double target : {target_1, target_2}) {
    cmd.q[0] = target;
    EXPECT_TRUE(robot.setCommand(cmd));
    for (int k = 0; k < 1000; ++k) {
      world.step();
      largest = std::max(largest, robot.jointPositions()[0]);
      EXPECT_TRUE(std::isfinite(robot.jointTorques()[0])) << "step " << k;
      if (!std::isfinite(robot.jointTorques()[0])) return {largest, robot.jointPositions()[0]};
    }
  }
  return {largest, robot.jointPositions()[0]};
}

TEST(Robot, HingeStopsAtPiReleaseTheJoint) {
  // Limits exactly +-pi (what xacro's ${pi} gives): pushed into the stop and commanded back,
  // the joint holds at pi and then returns (ODE must not keep a stale stop state).
  for (auto method : {walk::sim::StepMethod::Dantzig, walk::sim::StepMethod::QuickStep}) {
    const auto [largest, end] = servoThereAndBack(-M_PI, M_PI, 100.0, 2.8, 4.1, 0.0, method);
    EXPECT_LT(largest, M_PI + 0.05);
    EXPECT_GT(largest, M_PI - 0.05);
    EXPECT_NEAR(end, 0.0, 0.02);
  }
}

TEST(Robot, HingeStopsNearPiHoldAnOvershoot) {
  // Stops at +-3.13 and a servo (100 N m) pushing to 4 rad: an overshoot past pi puts ODE's
  // wrapped angle on the far side of the opposite stop; the stops follow the turn.
  for (auto method : {walk::sim::StepMethod::Dantzig, walk::sim::StepMethod::QuickStep}) {
    const auto [largest, end] = servoThereAndBack(-3.13, 3.13, 100.0, 2.5, 4.0, 4.0, method);
    EXPECT_LT(largest, 3.13 + 0.05);
    EXPECT_NEAR(end, 3.13, 0.03);
  }
}

TEST(Robot, UnlimitedServoAtAStopStaysFinite) {
  // No effort limit: ODE applies the motor's bound as a torque at a stop, which must not be
  // infinite. Narrow and wide stops, the target beyond them. The stop is met at speed; the
  // 8 QuickStep sweeps let it give by up to ~0.11 rad for a moment (Dantzig: exact).
  for (auto method : {walk::sim::StepMethod::Dantzig, walk::sim::StepMethod::QuickStep}) {
    const double give = method == walk::sim::StepMethod::Dantzig ? 0.05 : 0.15;
    const auto [wide_max, wide_end] = servoThereAndBack(-1.0, 4.0, 0.0, 2.8, 5.0, 5.0, method);
    EXPECT_LT(wide_max, 4.0 + give);
    EXPECT_NEAR(wide_end, 4.0, 0.03);
    const auto [narrow_max, narrow_end] =
        servoThereAndBack(-3.0, 3.0, 0.0, 2.5, 3.6, 0.5, method);
    EXPECT_LT(narrow_max, 3.0 + give);
    EXPECT_NEAR(narrow_end, 0.5, 0.02);
  }
}

TEST(Robot, JointOrderIsDocumentOrderAndFixedLinksMerge) {
  const std::string xml = R"(<robot name='tree'>
    <link name='a'><inertial><mass value='2'/><inertia ixx='1' iyy='1' izz='1' ixy='0' ixz='0' iyz='0'/></inertial></link>
    <!-- <joint name='commented' type='revolute'/> -->
    <joint name='z_first' type='revolute'><parent link='a'/><child link='b'/><axis xyz='1 0 0'/>
      <limit lower='-1' upper='1' effort='5' velocity='1'/></joint>
    <link name='b'><inertial><mass value='1'/><inertia ixx='0.1' iyy='0.1' izz='0.1' ixy='0' ixz='0' iyz='0'/></inertial>
      <collision><geometry><capsule radius='0.05' length='0.2'/></geometry></collision></link>
    <joint name='weld' type='fixed'><parent link='b'/><child link='c'/><origin xyz='0 0 -0.3'/></joint>
    <link name='c'><inertial><mass value='0.5'/><inertia ixx='0.1' iyy='0.1' izz='0.1' ixy='0' ixz='0' iyz='0'/></inertial></link>
    <joint name='a_second' type='prismatic'><parent link='a'/><child link='d'/><axis xyz='0 0 1'/>
      <limit lower='-0.1' upper='0.1' effort='50' velocity='1'/></joint>
    <link name='d'><inertial><mass value='0.25'/><inertia ixx='0.1' iyy='0.1' izz='0.1' ixy='0' ixz='0' iyz='0'/></inertial></link>
    <transmission name='t'><joint name='z_first'/></transmission>
  </robot>)";
  World world;
  RobotConfig rc;
  rc.urdf_xml = xml;
  rc.base_pose.translation() = Eigen::Vector3d(0, 0, 1);
  Robot robot(world, rc);
  ASSERT_EQ(robot.nq(), 2);
  EXPECT_EQ(robot.jointNames()[0], "z_first");
  EXPECT_EQ(robot.jointNames()[1], "a_second");
  EXPECT_EQ(robot.bodyCount(), 3);  // a, b+c, d
  EXPECT_DOUBLE_EQ(robot.totalMass(), 3.75);
  EXPECT_EQ(robot.effortLimits()[0], 5.0);
  // Link c sits 0.3 m below b (same body).
  const Eigen::Vector3d pb = robot.linkPose(robot.linkIndex("b")).translation();
  const Eigen::Vector3d pc = robot.linkPose(robot.linkIndex("c")).translation();
  EXPECT_NEAR((pc - pb - Eigen::Vector3d(0, 0, -0.3)).norm(), 0.0, 1e-12);
  EXPECT_THROW(robot.linkIndex("nope"), walk::Error);
  // Prismatic joint reads back what setState put.
  Eigen::VectorXd q(2);
  q << 0.3, 0.05;
  robot.setState(Eigen::Isometry3d(Eigen::Translation3d(0, 0, 1)), q);
  EXPECT_NEAR(robot.jointPositions()[0], 0.3, 1e-12);
  EXPECT_NEAR(robot.jointPositions()[1], 0.05, 1e-12);
  EXPECT_NEAR(robot.linkPose(robot.linkIndex("d")).translation().z(), 1.05, 1e-12);
}

TEST(Robot, BadUrdfGivesErrorsNamingTheProblem) {
  World world;
  RobotConfig rc;
  rc.urdf = "/nonexistent/robot.urdf";
  try {
    Robot r(world, rc);
    FAIL();
  } catch (const walk::Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/robot.urdf"), std::string::npos);
  }
  rc.urdf_xml = "<robot name='x'><link name='a'/></rob";
  EXPECT_THROW(Robot(world, rc), walk::Error);
  // Collision sizes (every dimension), inertia and limits are checked before ODE sees them.
  const std::string good = walk::sim::test::pendulumUrdf(1, 1, 0.1, "revolute");
  const auto withReplaced = [&good](const std::string& from, const std::string& to) {
    std::string xml = good;
    const std::size_t at = xml.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return at == std::string::npos ? xml : xml.replace(at, from.size(), to);
  };
  for (const auto& [from, to, message] : std::vector<std::array<std::string, 3>>{
           {"<sphere radius='0.02'/>", "<box size='0.2 -0.2 0.2'/>", "collision shape"},
           {"<sphere radius='0.02'/>", "<cylinder radius='0.02' length='-0.2'/>",
            "collision shape"},
           {"ixx='0.01'", "ixx='-1'", "not positive definite"},
           {"ixy='0'", "ixy='1'", "not positive definite"},
           {"lower='-3' upper='3'", "lower='1' upper='-1'", "limit lower"}}) {
    rc.urdf_xml = withReplaced(from, to);
    const std::string e = walk::test::errorOf([&] { Robot r(world, rc); });
    EXPECT_NE(e.find(message), std::string::npos) << to << " -> " << e;
  }
  rc.urdf_xml = good;
  rc.feet = {"no_such_foot"};
  EXPECT_NE(walk::test::errorOf([&] { Robot r(world, rc); }).find("robot.feet"),
            std::string::npos);
  rc.feet.clear();
  rc.q = Eigen::VectorXd::Zero(3);
  EXPECT_THROW(Robot(world, rc), walk::Error);
}

// Mass, CoM and link poses equal walk::RobotModel's at random configurations.
void compareWithModel(const std::string& xml, const std::string& source, std::mt19937& rng,
                      int trials) {
  const walk::RobotModel model = walk::RobotModel::fromUrdfString(xml, source);
  walk::RobotData data(model);
  World world;
  RobotConfig rc;
  rc.urdf_xml = xml;
  Robot robot(world, rc);
  ASSERT_EQ(robot.nq(), model.nq()) << source;
  for (int j = 0; j < model.nq(); ++j) EXPECT_EQ(robot.jointNames()[j], model.jointNames()[j]);
  EXPECT_NEAR(robot.totalMass(), model.totalMass(), 1e-12 * model.totalMass()) << source;
  for (int t = 0; t < trials; ++t) {
    const Eigen::Isometry3d base = walk::test::randomPose(rng);
    Eigen::VectorXd q = walk::test::randomConfiguration(rng, model.nq());
    for (int j = 0; j < model.nq(); ++j) {
      if (model.jointTypes()[j] == walk::JointType::Prismatic) q[j] *= 0.1;
    }
    robot.setState(base, q);
    walk::forwardKinematics(model, data, base, q);
    const Eigen::Vector3d c_model = walk::centerOfMass(model, data);
    EXPECT_NEAR((robot.centerOfMass() - c_model).norm(), 0.0, 1e-9) << source;
    for (const std::string& link : robot.linkNames()) {
      const Eigen::Isometry3d a = robot.linkPose(robot.linkIndex(link));
      const Eigen::Isometry3d b = walk::framePose(model, data, model.frameIndex(link));
      EXPECT_NEAR((a.matrix() - b.matrix()).norm(), 0.0, 1e-9) << source << " " << link;
    }
  }
}

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(Robot, MassAndComEqualTheRobotModelAtRandomConfigurations) {
  std::mt19937 rng(7);
  for (int r = 0; r < 4; ++r) {
    compareWithModel(walk::test::randomUrdf(rng, 8, r % 2 == 0), "random" + std::to_string(r),
                     rng, 5);
  }
  for (const char* robot : {"models/robots/biped.urdf", "models/robots/quadruped.urdf"}) {
    compareWithModel(readFile(walk::dataPath(robot)), robot, rng, 5);
  }
}

}  // namespace
