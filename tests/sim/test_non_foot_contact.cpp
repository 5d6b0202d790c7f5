// Non-foot contact: any robot body but the feet' bodies touching the terrain is detected, named
// and timed, counts as a fall when fall.non_foot_contact is on, and decides `survived`.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/sim_scoring_support.hpp"
#include "sim/sim_test_support.hpp"
#include "walk/core/error.hpp"
#include "walk/sim/hold_controller.hpp"
#include "walk/sim/scenario.hpp"
#include "walk/sim/simulation.hpp"

namespace {

using walk::sim::RunResult;
using walk::sim::RunStatus;

constexpr double kDrop = 0.02;  // [m] initial height of the lowest points above the ground
constexpr double kG = 9.81;

// The lander dropped from kDrop with its arm down (q = 0) or up (q = pi), held by `hold`.
walk::sim::SimulationSetup lander(double arm) {
  walk::sim::SimulationSetup s;
  s.robot.urdf = "lander";
  s.robot.urdf_xml = walk::sim::test::landerUrdf();
  s.robot.base_pose.translation() = Eigen::Vector3d(0, 0, 0.05 + kDrop);
  s.robot.q = Eigen::VectorXd::Constant(1, arm);
  s.robot.feet = {"sole"};
  s.run.duration = 0.5;
  return s;
}

RunResult run(const walk::sim::SimulationSetup& s) {
  walk::sim::Simulation sim(s, std::make_unique<walk::sim::HoldController>());
  return sim.run();
}

// Arm down: its sphere reaches the ground together with the sole, after the free fall of kDrop,
// t = sqrt(2 kDrop / g) (the explicit step adds at most a step or two). It is named, and by
// default the run stops there as a fall.
TEST(NonFootContact, ArmTouchingTheGroundIsAFall) {
  const RunResult r = run(lander(0.0));
  EXPECT_TRUE(r.non_foot_contact);
  EXPECT_EQ(r.non_foot_contact_body, "arm");
  EXPECT_NEAR(r.non_foot_contact_time, std::sqrt(2 * kDrop / kG), 0.0025);
  EXPECT_EQ(r.status, RunStatus::Fell) << r.message;
  EXPECT_TRUE(r.fell);
  EXPECT_EQ(r.fall_time, r.non_foot_contact_time);
  EXPECT_NE(r.message.find("'arm'"), std::string::npos) << r.message;
  EXPECT_FALSE(r.survived);
  EXPECT_LT(r.simulated_time, 0.1);  // stopped at the contact
}

// With fall.non_foot_contact off the contact is still reported but is no fall; the run
// completes and has not survived.
TEST(NonFootContact, CanBeReportedWithoutCountingAsAFall) {
  auto s = lander(0.0);
  s.run.fall_on_non_foot_contact = false;
  const RunResult r = run(s);
  EXPECT_EQ(r.status, RunStatus::Completed) << r.message;
  EXPECT_FALSE(r.fell);
  EXPECT_TRUE(r.non_foot_contact);
  EXPECT_EQ(r.non_foot_contact_body, "arm");
  EXPECT_FALSE(r.survived);
}

// Arm up: only the foot body touches. The base's own box touches the ground too (both bottoms
// are level: more contact points than the sole's box alone gives), but the base is the body the
// sole is merged into, so it counts as the foot.
TEST(NonFootContact, BodyMergedWithTheSoleCountsAsFoot) {
  auto s = lander(M_PI);
  walk::sim::Simulation sim(s, std::make_unique<walk::sim::HoldController>());
  int most_contacts = 0;
  while (sim.step()) most_contacts = std::max(most_contacts, sim.robot().footWrench(0).contacts);
  const RunResult r = sim.run();
  EXPECT_EQ(r.status, RunStatus::Completed) << r.message;
  EXPECT_FALSE(r.non_foot_contact) << r.non_foot_contact_body;
  EXPECT_EQ(r.non_foot_contact_time, -1.0);
  EXPECT_TRUE(r.non_foot_contact_body.empty());
  EXPECT_TRUE(r.survived);
  EXPECT_GT(most_contacts, s.world.contact.max_contacts);  // two boxes on the ground
}

// The shipped biped with no joint torque collapses: something other than its soles hits the
// ground (not before 0.1 s: its lowest non-foot geometry starts above the ground and falls no
// faster than freely), and the run ends as a fall even with the height and tilt checks off.
TEST(NonFootContact, CollapsingBipedTouchesWithALegOrThePelvis) {
  walk::sim::SimulationSetup s;
  s.robot = walk::sim::test::standingRobot(true);
  s.run.duration = 3.0;
  s.run.fall_height_ratio = 0.0;
  s.run.fall_tilt = 100.0;
  walk::sim::Simulation sim(s, std::make_unique<walk::sim::PassiveController>());
  const RunResult r = sim.run();
  EXPECT_TRUE(r.non_foot_contact);
  EXPECT_EQ(r.status, RunStatus::Fell) << r.message;
  EXPECT_GT(r.non_foot_contact_time, 0.1);
  for (const char* foot : {"r_sole", "l_sole", "r_foot", "l_foot"}) {
    EXPECT_NE(r.non_foot_contact_body, foot);
  }
  const auto& links = sim.robot().linkNames();
  EXPECT_NE(std::find(links.begin(), links.end(), r.non_foot_contact_body), links.end());
  EXPECT_FALSE(r.survived);
}

// Standing under `hold`: nothing but the soles touches; survived.
TEST(NonFootContact, StandingBipedSurvives) {
  walk::sim::SimulationSetup s;
  s.robot = walk::sim::test::standingRobot(true);
  s.run.duration = 1.0;
  walk::sim::HoldConfig gains;
  gains.kp = 3000;
  gains.kd = 300;
  walk::sim::Simulation sim(s, std::make_unique<walk::sim::HoldController>(gains));
  const RunResult r = sim.run();
  EXPECT_EQ(r.status, RunStatus::Completed) << r.message;
  EXPECT_FALSE(r.non_foot_contact) << r.non_foot_contact_body;
  EXPECT_TRUE(r.survived);
}

// fall.non_foot_contact is a boolean key of the fall section.
TEST(NonFootContact, ScenarioKey) {
  const auto registry = walk::sim::ControllerRegistry::withBuiltins();
  const std::string head =
      "duration: 0.1\nrobot: {urdf: models/robots/biped.urdf, posture: nominal}\n"
      "controller: {type: hold}\n";
  auto s = walk::sim::parseScenario(head, "a.yaml", WALK_SOURCE_DIR, registry,
                                    &walk::sim::test::shippedPosture);
  EXPECT_TRUE(s.setup.run.fall_on_non_foot_contact);
  s = walk::sim::parseScenario(head + "fall: {non_foot_contact: false}\n", "b.yaml",
                               WALK_SOURCE_DIR, registry, &walk::sim::test::shippedPosture);
  EXPECT_FALSE(s.setup.run.fall_on_non_foot_contact);
  try {
    walk::sim::parseScenario(head + "fall: {non_foot_contact: 3}\n", "c.yaml", WALK_SOURCE_DIR,
                             registry, &walk::sim::test::shippedPosture);
    ADD_FAILURE() << "accepted a number";
  } catch (const walk::Error& e) {
    EXPECT_NE(std::string(e.what()).find("fall.non_foot_contact"), std::string::npos) << e.what();
  }
}

}  // namespace
