// Scenario files: the shipped ones load and run reproducibly; bad ones give errors that name
// the key; an exploding setup is stopped by the divergence check.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sim/sim_test_support.hpp"
#include "walk/core/error.hpp"
#include "walk/models/robots.hpp"
#include "walk/sim/csv_log.hpp"
#include "walk/sim/scenario.hpp"
#include "walk/sim/simulation.hpp"

namespace {

namespace fs = std::filesystem;
using walk::sim::ControllerRegistry;

using walk::sim::test::shippedPosture;

std::string scenarioPath(const std::string& name) {
  return std::string(WALK_SOURCE_DIR) + "/sim/scenarios/" + name;
}

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path scratch(const std::string& name) {
  const fs::path p = fs::path(WALK_BINARY_DIR) / "test_sim_scenario" /
                     ::testing::UnitTest::GetInstance()->current_test_info()->name() / name;
  fs::create_directories(p);
  return p;
}

// Runs a scenario with its log; returns the log text.
std::string runLogged(const std::string& file, const std::vector<std::string>& overrides,
                      const fs::path& csv) {
  auto scenario = walk::sim::loadScenario(file, ControllerRegistry::withBuiltins(), &shippedPosture,
                                          overrides);
  walk::sim::Simulation sim(scenario.setup, std::move(scenario.controller));
  walk::sim::CsvLog log(csv.string(), sim.robot().jointNames(), sim.robot().feet(),
                        sim.controller().referenceNames(), scenario.setup.run.log_digits);
  const auto result = sim.run(&log);
  log.close();
  EXPECT_EQ(result.status, walk::sim::RunStatus::Completed) << result.message;
  return readFile(csv.string());
}

TEST(Scenario, ShippedScenariosLoad) {
  for (const char* name :
       {"biped_stand_hold.yaml", "quadruped_stand_hold.yaml", "biped_push_hold.yaml",
        "biped_platforms_hold.yaml", "biped_heavy_trunk_hold.yaml"}) {
    auto s = walk::sim::loadScenario(scenarioPath(name), ControllerRegistry::withBuiltins(),
                                     &shippedPosture);
    EXPECT_EQ(s.controller_type, "hold") << name;
    EXPECT_EQ(s.setup.robot.q.size(), 12) << name;
    EXPECT_GT(s.setup.robot.base_pose.translation().z(), 0.2) << name;
    // The dump reloads to the same setup.
    const fs::path dir = scratch("dump");
    const fs::path dumped = dir / name;
    std::ofstream(dumped) << walk::sim::dumpScenario(s);
    auto again = walk::sim::loadScenario(dumped.string(), ControllerRegistry::withBuiltins());
    EXPECT_EQ(again.setup.robot.q, s.setup.robot.q);
    EXPECT_EQ(again.setup.robot.base_pose.matrix(), s.setup.robot.base_pose.matrix());
    EXPECT_EQ(again.setup.pushes.size(), s.setup.pushes.size());
    EXPECT_EQ(again.setup.run.duration, s.setup.run.duration);
  }
  auto platforms = walk::sim::loadScenario(scenarioPath("biped_platforms_hold.yaml"),
                                           ControllerRegistry::withBuiltins(), &shippedPosture);
  ASSERT_EQ(platforms.setup.world.terrain.platforms.size(), 2u);
  EXPECT_EQ(platforms.setup.world.terrain.platforms[0].amplitude, 0.002);
  EXPECT_EQ(platforms.setup.world.terrain.platforms[1].frequency, 2.0);
  EXPECT_NEAR(platforms.setup.world.terrain.platforms[1].phase, M_PI, 1e-15);
  auto heavy = walk::sim::loadScenario(scenarioPath("biped_heavy_trunk_hold.yaml"),
                                       ControllerRegistry::withBuiltins(), &shippedPosture);
  EXPECT_EQ(heavy.setup.robot.mass_scale.at("pelvis"), 1.2);
  auto push = walk::sim::loadScenario(scenarioPath("biped_push_hold.yaml"),
                                      ControllerRegistry::withBuiltins(), &shippedPosture);
  ASSERT_EQ(push.setup.pushes.size(), 1u);
  EXPECT_EQ(push.setup.pushes[0].magnitude, 60.0);
}

TEST(Scenario, TwoRunsWithOneSeedGiveByteIdenticalLogs) {
  const fs::path dir = scratch("repro");
  const std::vector<std::string> shorter = {"duration=0.4"};
  const std::string file = scenarioPath("biped_push_hold.yaml");
  const std::vector<std::string> with_push = {"duration=0.4", "disturbances[0].start=0.1"};
  const std::string a = runLogged(file, with_push, dir / "a.csv");
  const std::string b = runLogged(file, with_push, dir / "b.csv");
  EXPECT_GT(a.size(), 10000u);
  EXPECT_TRUE(a == b) << "logs differ";
  // Another seed changes the noisy IMU columns (and nothing else would make them equal).
  std::vector<std::string> other = with_push;
  other.push_back("seed=2");
  const std::string c = runLogged(file, other, dir / "c.csv");
  EXPECT_NE(a, c);
  const std::string q = runLogged(scenarioPath("quadruped_stand_hold.yaml"), shorter, dir / "q1.csv");
  EXPECT_EQ(q, runLogged(scenarioPath("quadruped_stand_hold.yaml"), shorter, dir / "q2.csv"));
}

// Splits CSV text into fields (rows and columns flattened, empty fields kept).
std::vector<std::string> csvFields(const std::string& text) {
  std::vector<std::string> fields(1);
  for (char c : text) {
    if (c == ',' || c == '\n') {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  return fields;
}

TEST(Scenario, LogDigitsRoundTheExactLog) {
  // The same run logged exactly (digits 0: shortest round-trip text) and with 9 and 4
  // significant digits: every number of a rounded log is printf("%.Ng") of the exact one, and
  // within half a unit of its last digit.
  const fs::path dir = scratch("digits");
  const std::string file = scenarioPath("quadruped_stand_hold.yaml");
  const auto exact = csvFields(runLogged(file, {"duration=0.05", "log.digits=0"}, dir / "e.csv"));
  for (int digits : {9, 4}) {
    const auto rounded = csvFields(runLogged(
        file, {"duration=0.05", "log.digits=" + std::to_string(digits)}, dir / "r.csv"));
    ASSERT_EQ(rounded.size(), exact.size());
    int numbers = 0;
    for (std::size_t i = 0; i < exact.size(); ++i) {
      char* end = nullptr;
      const double v = std::strtod(exact[i].c_str(), &end);
      if (exact[i].empty() || *end != '\0') {  // header names and empty fields: unchanged
        EXPECT_EQ(rounded[i], exact[i]);
        continue;
      }
      ++numbers;
      char expect[64];
      std::snprintf(expect, sizeof(expect), "%.*g", digits, v);
      ASSERT_EQ(rounded[i], expect) << "field " << i << " exact " << exact[i];
      EXPECT_LE(std::abs(std::strtod(rounded[i].c_str(), nullptr) - v),
                0.5 * std::pow(10.0, 1 - digits) * std::abs(v));
    }
    EXPECT_GT(numbers, 50 * 80);
  }
}

// Error text of loading a scenario text, "" if it loads.
std::string loadError(const std::string& yaml, const std::string& dir = WALK_SOURCE_DIR) {
  try {
    walk::sim::parseScenario(yaml, "bad.yaml", dir, ControllerRegistry::withBuiltins(),
                             &shippedPosture);
  } catch (const walk::Error& e) {
    return e.what();
  }
  return "";
}

const char* kGood = R"(
duration: 1.0
robot: {urdf: models/robots/quadruped.urdf, posture: nominal, feet: [FR_foot]}
controller: {type: hold, config: {kp: 100, kd: 2}}
)";

TEST(Scenario, BadScenariosNameTheKey) {
  EXPECT_EQ(loadError(kGood), "");
  auto contains = [](const std::string& error, const std::string& part) {
    return error.find(part) != std::string::npos;
  };
  // Unknown key (typo), at the top level and inside a section.
  std::string e = loadError(std::string(kGood) + "durration: 2\n");
  EXPECT_TRUE(contains(e, "durration")) << e;
  e = loadError(std::string(kGood) + "world: {time_stepp: 0.001}\n");
  EXPECT_TRUE(contains(e, "world.time_stepp")) << e;
  e = loadError(R"(
duration: 1.0
robot: {urdf: models/robots/quadruped.urdf}
controller: {type: hold, config: {kp: 100, kdd: 2}}
)");
  EXPECT_TRUE(contains(e, "controller.config.kdd")) << e;
  // Missing robot file.
  e = loadError(R"(
duration: 1.0
robot: {urdf: models/robots/no_such_robot.urdf}
controller: {type: passive}
)");
  EXPECT_TRUE(contains(e, "robot.urdf")) << e;
  EXPECT_TRUE(contains(e, "no_such_robot.urdf")) << e;
  // Negative duration.
  e = loadError(R"(
duration: -1.0
robot: {urdf: models/robots/quadruped.urdf}
controller: {type: passive}
)");
  EXPECT_TRUE(contains(e, "duration")) << e;
  EXPECT_TRUE(contains(e, "-1")) << e;
  // Missing required key, wrong type, unknown controller, unknown joint, rate mismatch.
  e = loadError("robot: {urdf: models/robots/quadruped.urdf}\ncontroller: {type: passive}\n");
  EXPECT_TRUE(contains(e, "duration")) << e;
  e = loadError(std::string(kGood) + "seed: many\n");
  EXPECT_TRUE(contains(e, "seed")) << e;
  e = loadError(R"(
duration: 1.0
robot: {urdf: models/robots/quadruped.urdf}
controller: {type: dance}
)");
  EXPECT_TRUE(contains(e, "controller.type")) << e;
  EXPECT_TRUE(contains(e, "hold")) << e;
  e = loadError(R"(
duration: 1.0
robot: {urdf: models/robots/quadruped.urdf, joints: {FR_kneee: 0.3}}
controller: {type: passive}
)");
  EXPECT_TRUE(contains(e, "robot.joints.FR_kneee")) << e;
  // Terrain keys are those of the chosen type: a typo inside a ramp, a stair key on a ramp
  // and a ramp key on a plane are unknown keys.
  e = loadError(std::string(kGood) + "terrain: {type: ramp, ramp_anlge: 0.1}\n");
  EXPECT_TRUE(contains(e, "terrain.ramp_anlge")) << e;
  e = loadError(std::string(kGood) + "terrain: {type: ramp, stair_rise: 0.1}\n");
  EXPECT_TRUE(contains(e, "terrain.stair_rise")) << e;
  e = loadError(std::string(kGood) + "terrain: {type: plane, ramp_angle: 0.1}\n");
  EXPECT_TRUE(contains(e, "terrain.ramp_angle")) << e;
  e = loadError(std::string(kGood) + "log: {rate: 300}\n");
  EXPECT_TRUE(contains(e, "log.rate")) << e;
  e = loadError(std::string(kGood) + "log: {digits: 18}\n");
  EXPECT_TRUE(contains(e, "log.digits")) << e;
  e = loadError(std::string(kGood) + "log: {digits: 4.5}\n");
  EXPECT_TRUE(contains(e, "log.digits")) << e;
  e = loadError(std::string(kGood) +
                "disturbances: [{type: push, direction: [0, 0, 0], magnitude: 1, start: 0, "
                "duration: 1}]\n");
  EXPECT_TRUE(contains(e, "disturbances[0].direction")) << e;
}

// The error of parsing a scenario and setting up its simulation ("" if none).
std::string setupError(const std::string& yaml) {
  try {
    auto scenario = walk::sim::parseScenario(yaml, "bad.yaml", WALK_SOURCE_DIR,
                                             ControllerRegistry::withBuiltins(), &shippedPosture);
    walk::sim::Simulation sim(scenario.setup, std::move(scenario.controller));
  } catch (const walk::Error& e) {
    return e.what();
  }
  return "";
}

TEST(Scenario, OutOfRangeValuesAreRejectedWithTheirKey) {
  EXPECT_EQ(setupError(kGood), "");
  const auto expectKey = [](const std::string& extra, const std::string& key) {
    const std::string e = setupError(std::string(kGood) + extra);
    EXPECT_NE(e.find(key), std::string::npos) << extra << " -> " << e;
  };
  const auto withDuration = [](const std::string& duration) {
    std::string good = kGood;
    return good.replace(good.find("duration: 1.0"), 13, "duration: " + duration);
  };
  // Runs shorter than one step or too long to count in steps.
  for (const char* d : {"1e300", "1e-9"}) {
    const std::string e = setupError(withDuration(d));
    EXPECT_NE(e.find("duration"), std::string::npos) << d << " -> " << e;
  }
  expectKey("name: ../escape\n", "name");
  expectKey("terrain: {type: stairs, stair_count: 2147483647}\n", "terrain.stair_count");
  expectKey("sensors: {imu: {accel_noise: 1.0e+308}}\n", "sensors.imu.accel_noise");
  expectKey("sensors: {imu: {link: no_link}}\n", "sensors.imu.link");
  expectKey("world: {contact: {stiffness: 5.0e-324, damping: 0}}\n", "world.contact.stiffness");
  const std::string push = "disturbances: [{type: push, direction: [1, 0, 0], ";
  expectKey(push + "magnitude: 1.0e+308, start: 0, duration: 0.1}]\n",
            "disturbances[0].magnitude");
  expectKey(push + "magnitude: 1, start: 5, duration: 0.1}]\n", "disturbances[0].start");
  expectKey(push + "magnitude: 1, start: 0, duration: 0.0001}]\n", "disturbances[0].duration");
  expectKey(push + "link: no_link, magnitude: 1, start: 0, duration: 0.1}]\n",
            "disturbances[0].link");
  std::string feet = kGood;
  feet.replace(feet.find("feet: [FR_foot]"), 15, "feet: [no_foot]");
  const std::string e = setupError(feet);
  EXPECT_NE(e.find("robot.feet"), std::string::npos) << e;
}

TEST(Scenario, HugeFiniteValuesAreRejectedBeforeOdeSeesThem) {
  // Each of these once made ODE abort the process (dxNormalize4 assertion) while the world was
  // built or in its first step; now each is a walk::Error naming the key (issue 15).
  const auto expectKey = [](const std::string& robot, const std::string& extra,
                            const std::string& key) {
    std::string yaml = std::string(kGood) + extra;
    yaml.replace(yaml.find("feet: [FR_foot]"), 15, "feet: [FR_foot]" + robot);
    const std::string e = setupError(yaml);
    EXPECT_NE(e.find(key), std::string::npos) << robot << extra << " -> " << e;
    EXPECT_NE(e.find("bad.yaml"), std::string::npos) << e;
  };
  expectKey("", "world: {gravity: [0, 0, -1e308]}\n", "world.gravity[2]");
  expectKey("", "world: {gravity: [1001, 0, -9.81]}\n", "world.gravity[0]");
  expectKey("", "world: {time_step: 1e300}\n", "world.time_step");
  expectKey("", "world: {time_step: 1e-300}\n", "world.time_step");
  expectKey("", "world: {method: quickstep, iterations: 2000000000}\n", "world.iterations");
  expectKey("", "world: {joint_cfm: 1e300}\n", "world.joint_cfm");
  expectKey("", "world: {contact: {stiffness: 1e300}}\n", "world.contact.stiffness");
  expectKey("", "world: {contact: {damping: 1e300}}\n", "world.contact.damping");
  expectKey("", "world: {contact: {friction: 1e300}}\n", "world.contact.friction");
  expectKey(", joints: {FR_hip: 1.79e308}", "", "robot.joints.FR_hip");
  expectKey(", joints: {FR_hip: 1001}", "", "robot.joints.FR_hip");
  expectKey(", joints: [0, -1001, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]", "", "robot.joints[1]");
  expectKey(", base_position: [0, 0, 1e300]", "", "robot.base_position[2]");
  expectKey(", base_linear_velocity: [1e308, 0, 0]", "", "robot.base_linear_velocity");
  expectKey(", base_angular_velocity: [0, 0, 1e308]", "", "robot.base_angular_velocity");
  expectKey("", "terrain: {height: 1e308}\n", "terrain.height");
  expectKey("", "terrain: {type: slope, slope_direction: 1e308}\n", "terrain.slope_direction");
  expectKey("", "terrain: {type: stairs, stair_rise: 1e300}\n", "terrain.stair_rise");
  expectKey("", "terrain: {type: stairs, stair_run: 1e300}\n", "terrain.stair_run");
  expectKey("", "terrain: {type: stairs, stair_width: 1e300}\n", "terrain.stair_width");
  expectKey("", "terrain: {type: stairs, stair_landing: 1e300}\n", "terrain.stair_landing");
  expectKey("", "terrain: {type: stairs, stair_start: -1e300}\n", "terrain.stair_start");
  expectKey("", "terrain: {type: stairs, stair_rise: 50, stair_count: 1000}\n",
            "terrain.stair_rise");  // each step fine, the top at 5e4 m not
  expectKey("", "terrain: {type: ramp, ramp_angle: 0.6}\n", "terrain.ramp_angle");
  expectKey("", "terrain: {type: ramp, ramp_angle: -0.6}\n", "terrain.ramp_angle");
  expectKey("", "terrain: {type: ramp, ramp_length: 0}\n", "terrain.ramp_length");
  expectKey("", "terrain: {type: ramp, ramp_length: 1e300}\n", "terrain.ramp_length");
  expectKey("", "terrain: {type: ramp, ramp_width: -1}\n", "terrain.ramp_width");
  expectKey("", "terrain: {type: ramp, ramp_width: 1e300}\n", "terrain.ramp_width");
  expectKey("", "terrain: {type: ramp, ramp_landing: 0}\n", "terrain.ramp_landing");
  expectKey("", "terrain: {type: ramp, ramp_landing: 1e300}\n", "terrain.ramp_landing");
  expectKey("", "terrain: {type: ramp, ramp_start: -1e300}\n", "terrain.ramp_start");
  expectKey("", "terrain: {type: ramp, ramp_start: .nan}\n", "terrain.ramp_start");
  expectKey("", "terrain: {type: ramp, height: 9000, ramp_length: 5000, ramp_angle: 0.5}\n",
            "terrain.ramp_length");  // each value fine, the top at 1.17e4 m not
  expectKey("", "terrain: {type: ramp, ramp_start: -9999, ramp_landing: 3}\n",
            "terrain.ramp_landing");  // the start platform would begin at -10002 m
  expectKey("", "terrain: {type: rough, rough_amplitude: 1e300}\n", "terrain.rough_amplitude");
  expectKey("", "terrain: {type: rough, rough_cell: 1e-300}\n", "terrain.rough_cell");
  expectKey("", "terrain: {type: rough, rough_offset: [1e300, 0]}\n", "terrain.rough_offset");
  expectKey("", "terrain: {type: rough, rough_offset: [0.1]}\n", "terrain.rough_offset");
  const std::string push = "disturbances: [{type: push, link: FR_foot, direction: [1, 0, 0], ";
  expectKey("", push + "point: [1e300, 0, 0], magnitude: 1, start: 0, duration: 0.1}]\n",
            "disturbances[0].point");
  // The largest push the loader accepts, on the lightest link: the run stops cleanly (the
  // divergence check gets its turn) instead of crashing inside ODE.
  const std::string yaml = std::string(kGood) + push +
                           "magnitude: 1e9, start: 0, duration: 0.01}]\n";
  auto s = walk::sim::parseScenario(yaml, "push.yaml", WALK_SOURCE_DIR,
                                    ControllerRegistry::withBuiltins(), &shippedPosture);
  walk::sim::Simulation sim(s.setup, std::move(s.controller));
  const auto result = sim.run(nullptr);
  EXPECT_NE(result.status, walk::sim::RunStatus::Completed) << result.message;
}

TEST(Scenario, RampTerrainLoadsAndDumps) {
  // Defaults, the keys read for type ramp, and the dump reloading to the same terrain.
  auto d = walk::sim::parseScenario(std::string(kGood) + "terrain: {type: ramp}\n", "ramp.yaml",
                                    WALK_SOURCE_DIR, ControllerRegistry::withBuiltins(),
                                    &shippedPosture);
  const walk::sim::TerrainConfig& dt = d.setup.world.terrain;
  EXPECT_EQ(dt.type, walk::sim::TerrainType::Ramp);
  EXPECT_EQ(dt.ramp_start, 0.375);
  EXPECT_EQ(dt.ramp_length, 2.0);
  EXPECT_EQ(dt.ramp_angle, 0.0873);
  EXPECT_EQ(dt.ramp_width, 2.0);
  EXPECT_EQ(dt.ramp_landing, 3.0);
  auto s = walk::sim::parseScenario(
      std::string(kGood) + "terrain: {type: ramp, height: 0.01, ramp_start: 0.5, ramp_length: "
                           "1.5, ramp_angle: -0.1, ramp_width: 1.2, ramp_landing: 2.5}\n",
      "ramp.yaml", WALK_SOURCE_DIR, ControllerRegistry::withBuiltins(), &shippedPosture);
  const fs::path dumped = scratch("dump") / "ramp.yaml";
  std::ofstream(dumped) << walk::sim::dumpScenario(s);
  auto again = walk::sim::loadScenario(dumped.string(), ControllerRegistry::withBuiltins());
  for (const walk::sim::TerrainConfig* t : {&s.setup.world.terrain, &again.setup.world.terrain}) {
    EXPECT_EQ(t->type, walk::sim::TerrainType::Ramp);
    EXPECT_EQ(t->height, 0.01);
    EXPECT_EQ(t->ramp_start, 0.5);
    EXPECT_EQ(t->ramp_length, 1.5);
    EXPECT_EQ(t->ramp_angle, -0.1);
    EXPECT_EQ(t->ramp_width, 1.2);
    EXPECT_EQ(t->ramp_landing, 2.5);
  }
}

TEST(Scenario, PushLongerThanTheRunActsToTheEnd) {
  // A push lasting 1e17 s acts exactly like one lasting to the end of the run (its end in steps
  // is clamped to the run instead of overflowing).
  const auto baseX = [](const std::string& push_duration) {
    std::string yaml = std::string(kGood) +
                       "disturbances: [{type: push, direction: [1, 0, 0], magnitude: 20, "
                       "start: 0.05, duration: " + push_duration + "}]\n";
    yaml.replace(yaml.find("duration: 1.0"), 13, "duration: 0.2");
    // All four feet: a lower leg on the ground that is not a configured foot would end the run
    // as a fall (fall.non_foot_contact).
    yaml.replace(yaml.find("feet: [FR_foot]"), 15, "feet: [FR_foot, FL_foot, HR_foot, HL_foot]");
    auto scenario = walk::sim::parseScenario(yaml, "push.yaml", WALK_SOURCE_DIR,
                                             ControllerRegistry::withBuiltins(), &shippedPosture);
    walk::sim::Simulation sim(scenario.setup, std::move(scenario.controller));
    EXPECT_EQ(sim.run(nullptr).status, walk::sim::RunStatus::Completed);
    return sim.robot().basePose().translation().x();
  };
  const double still = baseX("0.001"), through = baseX("0.15"), long_push = baseX("1e17");
  EXPECT_GT(through - still, 1e-3);
  EXPECT_EQ(long_push, through);
}

TEST(Scenario, ExplodingSetupIsStoppedByTheDivergenceCheck) {
  // A light pendulum on an explicit (torque-mode) PD far too stiff for the step: h sqrt(kp/I)
  // = 1e-3 sqrt(1e7 / 0.51) >> 2, so the joint oscillation grows without bound.
  const fs::path dir = scratch("diverge");
  std::ofstream(dir / "pendulum.urdf") << walk::sim::test::pendulumUrdf(2.0, 0.5, 0.01);
  const std::string yaml = R"(
duration: 2.0
robot: {urdf: pendulum.urdf, base: fixed, base_position: [0, 0, 2], joints: [0.1],
        actuation: torque}
controller: {type: hold, config: {kp: 1.0e7, kd: 0}}
)";
  auto s = walk::sim::parseScenario(yaml, "diverge.yaml", dir.string(),
                                    ControllerRegistry::withBuiltins());
  s.setup.robot.q[0] = 0.1;
  walk::sim::Simulation sim(s.setup, std::move(s.controller));
  // Start away from the held posture: the hold target is the first sample, so nudge it.
  Eigen::VectorXd q(1);
  q << 0.2;
  sim.robot().setState(s.setup.robot.base_pose, q);
  const auto result = sim.run();
  EXPECT_EQ(result.status, walk::sim::RunStatus::Diverged);
  EXPECT_NE(result.message.find("diverged"), std::string::npos) << result.message;
  EXPECT_NE(result.message.find("bob"), std::string::npos) << result.message;
  EXPECT_LT(result.simulated_time, 2.0);
}

}  // namespace
