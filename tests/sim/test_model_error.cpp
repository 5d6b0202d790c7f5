// Model error (robot.mass_scale): the simulated links get their mass and rotational inertia
// scaled, the controller keeps the URDF's mass; bad keys are errors naming the key.
#include <gtest/gtest.h>

#include <urdf_model/model.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "sim/sim_test_support.hpp"
#include "walk/core/error.hpp"
#include "walk/core/robot/urdf_parse.hpp"
#include "walk/sim/hold_controller.hpp"
#include "walk/sim/scenario.hpp"
#include "walk/sim/simulation.hpp"

namespace {

constexpr double kG = 9.81;

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Mass of a link as the URDF gives it (read by urdfdom through walk's checked parse).
double urdfLinkMass(const std::string& path, const std::string& link) {
  const auto model = walk::parseUrdf(readFile(path), path);
  return model->getLink(link)->inertial->mass;
}

TEST(ModelError, TotalMassChangesByTheScaledLinks) {
  walk::sim::World world;
  walk::sim::RobotConfig nominal = walk::sim::test::standingRobot(true);
  walk::sim::RobotConfig heavy = nominal;
  heavy.mass_scale = {{"pelvis", 1.2}, {"r_sole", 0.5}};
  heavy.base_pose.translation().x() += 3.0;  // apart from the other robot
  const walk::sim::Robot a(world, nominal);
  const walk::sim::Robot b(world, heavy);
  const double pelvis = urdfLinkMass(nominal.urdf, "pelvis");
  const double sole = urdfLinkMass(nominal.urdf, "r_sole");
  EXPECT_GT(pelvis, 1.0);
  EXPECT_NEAR(b.totalMass() - a.totalMass(), 0.2 * pelvis - 0.5 * sole, 1e-12);
  // The URDF's mass is what the robot reports as its model's.
  EXPECT_DOUBLE_EQ(b.urdfMass(), a.totalMass());
  EXPECT_DOUBLE_EQ(a.urdfMass(), a.totalMass());
}

// A single free brick (mass m, inertia izz about its CoM) in zero gravity, given a force F
// along x at (0, r, 0) for N steps: it gains v = F N h / (s m) and omega_z = -r F N h / (s izz)
// (a rotation about a principal axis: no gyroscopic coupling). Scaling by s divides both.
TEST(ModelError, InertiaScalesWithTheMass) {
  const std::string brick =
      "<robot name='brick'><link name='brick'><inertial><origin xyz='0 0 0'/>"
      "<mass value='2'/><inertia ixx='0.02' iyy='0.03' izz='0.04' ixy='0' ixz='0' iyz='0'/>"
      "</inertial></link></robot>";
  for (double s : {1.0, 3.0}) {
    walk::sim::WorldConfig wc;
    wc.gravity.setZero();
    walk::sim::World world(wc);
    walk::sim::RobotConfig rc;
    rc.urdf = "brick";
    rc.urdf_xml = brick;
    rc.base_pose.translation() = Eigen::Vector3d(0, 0, 5);
    rc.mass_scale = {{"brick", s}};
    walk::sim::Robot robot(world, rc);
    const double F = 4.0, r = 0.1, h = world.timeStep();
    const int n = 10;
    for (int k = 0; k < n; ++k) {
      robot.addForce(0, Eigen::Vector3d(F, 0, 0), Eigen::Vector3d(0, r, 0));
      world.step();
    }
    const walk::sim::Twist t = robot.baseTwist();
    EXPECT_NEAR(robot.centerOfMassVelocity().x(), F * n * h / (s * 2.0), 1e-12) << s;
    EXPECT_NEAR(t.angular.z(), -r * F * n * h / (s * 0.04), 1e-4 * std::abs(r * F * n * h / 0.04))
        << s;
  }
}

// The standing biped with its pelvis 1.2 times as heavy: the ground carries the extra
// 0.2 m_pelvis g (13.7 N), and the total is M' g (time mean over 0.5-1 s).
TEST(ModelError, GroundReactionOfAStandingRobotRises) {
  auto mean_force = [](double scale, double* mass) {
    walk::sim::SimulationSetup s;
    s.robot = walk::sim::test::standingRobot(true);
    if (scale != 1.0) s.robot.mass_scale = {{"pelvis", scale}};
    s.run.duration = 1.0;
    walk::sim::HoldConfig gains;
    gains.kp = 3000;
    gains.kd = 300;
    walk::sim::Simulation sim(s, std::make_unique<walk::sim::HoldController>(gains));
    double sum = 0.0;
    int count = 0;
    while (sim.step()) {
      if (sim.world().time() > 0.5) {
        sum += sim.robot().totalFootForce().z();
        ++count;
      }
    }
    EXPECT_EQ(sim.result().status, walk::sim::RunStatus::Completed);
    *mass = sim.robot().totalMass();
    return sum / count;
  };
  double m1 = 0, m2 = 0;
  const double f1 = mean_force(1.0, &m1), f2 = mean_force(1.2, &m2);
  const double pelvis = urdfLinkMass(walk::sim::test::standingRobot(true).urdf, "pelvis");
  EXPECT_NEAR(m2 - m1, 0.2 * pelvis, 1e-12);
  EXPECT_NEAR(f1, m1 * kG, 0.002 * m1 * kG);
  EXPECT_NEAR(f2, m2 * kG, 0.002 * m2 * kG);
  EXPECT_NEAR(f2 - f1, 0.2 * pelvis * kG, 0.3);
}

// Records the mass the controller was told.
class MassRecorder : public walk::sim::Controller {
 public:
  explicit MassRecorder(double* out) : out_(out) {}
  std::string name() const override { return "mass_recorder"; }
  void reset(const walk::sim::ControllerContext& c, const walk::sim::SensorData& s) override {
    *out_ = c.robot.total_mass;
    hold_.reset(c, s);
  }
  walk::sim::ControlStatus update(const walk::sim::SensorData& s,
                                  walk::sim::JointCommand& command) override {
    return hold_.update(s, command);
  }

 private:
  double* out_;
  walk::sim::HoldController hold_;
};

TEST(ModelError, ControllerKnowsTheUrdfMassOnly) {
  walk::sim::SimulationSetup s;
  s.robot = walk::sim::test::standingRobot(true);
  s.robot.mass_scale = {{"pelvis", 1.5}};
  s.run.duration = 0.01;
  double told = 0.0;
  walk::sim::Simulation sim(s, std::make_unique<MassRecorder>(&told));
  EXPECT_DOUBLE_EQ(told, sim.robot().urdfMass());
  EXPECT_GT(sim.robot().totalMass() - told, 1.0);
  EXPECT_EQ(sim.run().total_mass, sim.robot().totalMass());  // scores: the simulated robot
}

TEST(ModelError, ScenarioKeyAndErrors) {
  const auto registry = walk::sim::ControllerRegistry::withBuiltins();
  auto parse = [&](const std::string& scale) {
    return walk::sim::parseScenario(
        "duration: 0.1\nrobot: {urdf: models/robots/biped.urdf, posture: nominal, mass_scale: " +
            scale + "}\ncontroller: {type: hold}\n",
        "scale.yaml", WALK_SOURCE_DIR, registry, &walk::sim::test::shippedPosture);
  };
  auto s = parse("{pelvis: 1.2, l_thigh: 0.9}");
  EXPECT_EQ(s.setup.robot.mass_scale.at("pelvis"), 1.2);
  EXPECT_EQ(s.setup.robot.mass_scale.at("l_thigh"), 0.9);
  auto again = walk::sim::parseScenario(walk::sim::dumpScenario(s), "dump.yaml", WALK_SOURCE_DIR,
                                        registry);
  EXPECT_EQ(again.setup.robot.mass_scale, s.setup.robot.mass_scale);
  for (const auto& [yaml, key] :
       {std::pair{"{tail: 1.2}", "robot.mass_scale.tail"},
        std::pair{"{pelvis: 0}", "robot.mass_scale.pelvis"},
        std::pair{"{pelvis: -1}", "robot.mass_scale.pelvis"},
        std::pair{"{pelvis: 101}", "robot.mass_scale.pelvis"},
        std::pair{"[1.2]", "robot.mass_scale"}}) {
    try {
      parse(yaml);
      ADD_FAILURE() << "accepted " << yaml;
    } catch (const walk::Error& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("scale.yaml"), std::string::npos) << e.what();
    }
  }
  // Built directly, the robot checks the names and factors too.
  walk::sim::World world;
  walk::sim::RobotConfig rc = walk::sim::test::standingRobot(true);
  rc.mass_scale = {{"tail", 1.2}};
  EXPECT_THROW(
      {
        try {
          walk::sim::Robot robot(world, rc);
        } catch (const walk::Error& e) {
          EXPECT_NE(std::string(e.what()).find("robot.mass_scale.tail"), std::string::npos);
          throw;
        }
      },
      walk::Error);
  rc.mass_scale = {{"pelvis", 0.0}};
  EXPECT_THROW(walk::sim::Robot(world, rc), walk::Error);
}

}  // namespace
