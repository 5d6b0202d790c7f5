// The walk-sim program end to end: a run writes the CSV log and the JSON summary and exits 0;
// a bad scenario exits 1 naming the key; command-line errors exit 2; a diverging run exits 3;
// --dump-scenario reloads; robot files are found in the documented order and named in the
// summary; the log's world-axis foot forces carry the robot's weight.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "sim/sim_test_support.hpp"
#include "support/program_run.hpp"
#include "walk/core/robot/robot_model.hpp"

namespace {

namespace fs = std::filesystem;

const fs::path kProgram = fs::path(WALK_BINARY_DIR) / "bin" / "walk-sim";

fs::path scratch() {
  // One folder per test in this build tree: ctest runs the tests in parallel processes.
  const fs::path p = fs::path(WALK_BINARY_DIR) / "test_walk_sim_cli" /
                     ::testing::UnitTest::GetInstance()->current_test_info()->name();
  fs::create_directories(p);
  return p;
}

// Runs a shell command; returns the exit status and fills `output` with stdout + stderr.
int shell(const std::string& command, std::string& output) {
  const fs::path out = scratch() / "output.txt";
  const int rc = std::system((command + " > " + out.string() + " 2>&1").c_str());
  std::ifstream in(out);
  std::ostringstream s;
  s << in.rdbuf();
  output = s.str();
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

std::string readFile(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(WalkSimCli, RunWritesLogAndSummary) {
  if (!fs::exists(kProgram)) FAIL() << "walk-sim not built at " << kProgram;
  const fs::path dir = scratch() / "run";
  fs::remove_all(dir);
  std::string out;
  const std::string scenario = std::string(WALK_SOURCE_DIR) + "/sim/scenarios/quadruped_stand_hold.yaml";
  ASSERT_EQ(shell(kProgram.string() + " run " + scenario + " --seed 3 --set duration=0.2 --out " +
                      dir.string(),
                  out),
            0)
      << out;
  const std::string json = readFile(dir / "quadruped_stand_hold.json");
  EXPECT_NE(json.find("\"status\": \"completed\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"seed\": 3"), std::string::npos) << json;
  EXPECT_NE(json.find("\"real_time_factor\""), std::string::npos) << json;
  const std::string csv = readFile(dir / "quadruped_stand_hold.csv");
  EXPECT_EQ(csv.rfind("t,base_x,", 0), 0u);
  // 0.2 s at 1 kHz: 200 rows plus the final one, plus the header.
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 202);
  // The dumped scenario runs too.
  ASSERT_EQ(shell(kProgram.string() + " run " + scenario + " --dump-scenario", out), 0) << out;
  std::ofstream(dir / "dumped.yaml") << out;
  EXPECT_EQ(shell(kProgram.string() + " run " + (dir / "dumped.yaml").string() +
                      " --set duration=0.05 --no-log --out " + dir.string(),
                  out),
            0)
      << out;
}

TEST(WalkSimCli, BadScenarioAndDivergenceExitNonZero) {
  if (!fs::exists(kProgram)) FAIL() << "walk-sim not built at " << kProgram;
  const fs::path dir = scratch() / "bad";
  fs::create_directories(dir);
  std::ofstream(dir / "typo.yaml") << "duration: 1\nrobot: {urdf: models/robots/quadruped.urdf}\n"
                                      "controller: {type: passive}\nterain: {type: plane}\n";
  std::string out;
  EXPECT_EQ(shell(kProgram.string() + " run " + (dir / "typo.yaml").string(), out), 1);
  EXPECT_NE(out.find("terain"), std::string::npos) << out;
  for (const char* seed : {"x", "-1", "+2"}) {
    EXPECT_EQ(shell(kProgram.string() + " run " + (dir / "typo.yaml").string() + " --seed " + seed,
                    out),
              2)
        << seed;
    EXPECT_NE(out.find("--seed"), std::string::npos) << out;
  }
  std::ofstream(dir / "pendulum.urdf") << walk::sim::test::pendulumUrdf(2.0, 0.5, 0.01);
  std::ofstream(dir / "explode.yaml")
      << "duration: 1\nrobot: {urdf: pendulum.urdf, base: fixed, base_position: [0, 0, 2],\n"
         "        joints: [0.3], actuation: torque}\n"
         "controller: {type: hold, config: {kp: 1.0e7, kd: 0}}\n"
         "disturbances: [{type: push, link: bob, point: [0, 0, -0.5], direction: [1, 0, 0],\n"
         "                magnitude: 50, start: 0, duration: 0.01}]\n";
  EXPECT_EQ(shell(kProgram.string() + " run " + (dir / "explode.yaml").string() + " --out " +
                      dir.string(),
                  out),
            3);
  EXPECT_NE(out.find("diverged"), std::string::npos) << out;
}

std::string shipped(const std::string& scenario) {
  return std::string(WALK_SOURCE_DIR) + "/sim/scenarios/" + scenario;
}

TEST(WalkSimCli, HelpVersionAndUsageErrors) {
  if (!fs::exists(kProgram)) FAIL() << "walk-sim not built at " << kProgram;
  std::string out;
  EXPECT_EQ(shell(kProgram.string() + " --help", out), 0);
  for (const char* word : {"usage: walk-sim", "run", "compare", "--version"}) {
    EXPECT_NE(out.find(word), std::string::npos) << word << "\n" << out;
  }
  EXPECT_EQ(shell(kProgram.string() + " run --help", out), 0);
  for (const char* word : {"usage: walk-sim run", "--seed", "--out", "--set", "--dump-scenario",
                           "--no-log"}) {
    EXPECT_NE(out.find(word), std::string::npos) << word << "\n" << out;
  }
  EXPECT_EQ(shell(kProgram.string() + " --version", out), 0);
  EXPECT_EQ(out, "walk-sim " + walk::test::projectVersion() + "\n");
  const std::string scenario = shipped("quadruped_stand_hold.yaml");
  EXPECT_EQ(shell(kProgram.string(), out), 2) << out;                 // no command
  EXPECT_EQ(shell(kProgram.string() + " walk " + scenario, out), 2) << out;  // unknown command
  EXPECT_NE(out.find("unknown command 'walk'"), std::string::npos) << out;
  EXPECT_EQ(shell(kProgram.string() + " run " + scenario + " --seed abc", out), 2) << out;
  EXPECT_NE(out.find("walk-sim run: --seed: expected a non-negative integer, got 'abc'"),
            std::string::npos)
      << out;
  EXPECT_EQ(shell(kProgram.string() + " run", out), 2) << out;        // no scenario
  EXPECT_EQ(shell(kProgram.string() + " run " + scenario + " --bogus", out), 2) << out;
  EXPECT_EQ(shell(kProgram.string() + " run " + scenario + " --out", out), 2) << out;
  EXPECT_EQ(shell(kProgram.string() + " run " + scenario + " --set duration", out), 2) << out;
  EXPECT_NE(out.find("key.path=value"), std::string::npos) << out;
  // compare takes an experiments file: a scenario is not one (tests/runner/test_compare_cli.cpp
  // runs a comparison).
  EXPECT_EQ(shell(kProgram.string() + " compare " + scenario, out), 1) << out;
  EXPECT_NE(out.find("missing required key 'seeds'"), std::string::npos) << out;
  EXPECT_EQ(shell(kProgram.string() + " compare", out), 2) << out;
}

// --opt=value is --opt value: the same summary (but the wall time) and the same log.
TEST(WalkSimCli, EqualsFormIsTheSpacedForm) {
  if (!fs::exists(kProgram)) FAIL() << "walk-sim not built at " << kProgram;
  const fs::path a = scratch() / "a", b = scratch() / "b";
  std::string out;
  const std::string scenario = shipped("quadruped_stand_hold.yaml");
  ASSERT_EQ(shell(kProgram.string() + " run " + scenario + " --seed 5 --set duration=0.05 --out " +
                      a.string(),
                  out),
            0)
      << out;
  ASSERT_EQ(shell(kProgram.string() + " run " + scenario + " --seed=5 --set=duration=0.05 --out=" +
                      b.string(),
                  out),
            0)
      << out;
  EXPECT_EQ(readFile(a / "quadruped_stand_hold.csv"), readFile(b / "quadruped_stand_hold.csv"));
  const auto ja = nlohmann::json::parse(readFile(a / "quadruped_stand_hold.json"));
  const auto jb = nlohmann::json::parse(readFile(b / "quadruped_stand_hold.json"));
  EXPECT_EQ(ja["seed"], 5);
  EXPECT_EQ(jb["seed"], 5);
  EXPECT_EQ(ja["final_com"], jb["final_com"]);
  EXPECT_EQ(ja["duration"], jb["duration"]);
}

// Relative robot files: beside the scenario first, then $WALK_DATA_DIR, then the walk data
// (the source tree for the build tree's program); the summary names the file used and where
// it was found; a file found nowhere is an error listing the places looked at.
TEST(WalkSimCli, RobotFileResolutionOrder) {
  if (!fs::exists(kProgram)) FAIL() << "walk-sim not built at " << kProgram;
  const fs::path dir = scratch() / "scenarios", data = scratch() / "data";
  fs::remove_all(dir);
  fs::remove_all(data);
  fs::create_directories(dir / "robots");
  fs::create_directories(data / "robots");
  const std::string pendulum = walk::sim::test::pendulumUrdf(2.0, 0.5, 0.01);
  std::ofstream(data / "robots" / "pendulum.urdf") << pendulum;
  const std::string body =
      "duration: 0.01\nrobot: {urdf: robots/pendulum.urdf, base: fixed, "
      "base_position: [0, 0, 2], joints: [0.3]}\ncontroller: {type: passive}\n";
  std::ofstream(dir / "pendulum.yaml") << body;
  auto summary = [&](const std::string& env) {
    std::string out;
    const int rc = shell(env + " " + kProgram.string() + " run " + (dir / "pendulum.yaml").string() +
                             " --no-log --out " + dir.string(),
                         out);
    EXPECT_EQ(rc, 0) << out;
    return nlohmann::json::parse(readFile(dir / "pendulum.json"));
  };
  // Not beside the scenario: $WALK_DATA_DIR.
  auto j = summary("WALK_DATA_DIR=" + data.string());
  EXPECT_EQ(j["robot"], (data / "robots" / "pendulum.urdf").string());
  EXPECT_EQ(j["robot_found_in"], "WALK_DATA_DIR");
  // Beside the scenario wins over $WALK_DATA_DIR.
  std::ofstream(dir / "robots" / "pendulum.urdf") << pendulum;
  j = summary("WALK_DATA_DIR=" + data.string());
  EXPECT_EQ(j["robot"], (dir / "robots" / "pendulum.urdf").string());
  EXPECT_EQ(j["robot_found_in"], "scenario folder");
  // Found nowhere (not beside, not in $WALK_DATA_DIR, not in the source tree): an error.
  fs::remove(dir / "robots" / "pendulum.urdf");
  std::string out;
  EXPECT_EQ(shell("WALK_DATA_DIR=" + (scratch() / "empty").string() + " " + kProgram.string() +
                      " run " + (dir / "pendulum.yaml").string() + " --no-log --out " + dir.string(),
                  out),
            1);
  EXPECT_NE(out.find("robot.urdf"), std::string::npos) << out;
  EXPECT_NE(out.find((dir / "robots" / "pendulum.urdf").string() + " (scenario folder)"),
            std::string::npos)
      << out;
  EXPECT_NE(out.find("(WALK_DATA_DIR)"), std::string::npos) << out;
  EXPECT_NE(out.find("(source tree)"), std::string::npos) << out;
  // The shipped scenarios name the shipped robots of the source tree.
  ASSERT_EQ(shell("env -u WALK_DATA_DIR " + kProgram.string() + " run " +
                      shipped("quadruped_stand_hold.yaml") + " --set duration=0.01 --no-log --out " +
                      dir.string(),
                  out),
            0)
      << out;
  j = nlohmann::json::parse(readFile(dir / "quadruped_stand_hold.json"));
  EXPECT_EQ(j["robot"], std::string(WALK_SOURCE_DIR) + "/models/robots/quadruped.urdf");
  EXPECT_EQ(j["robot_found_in"], "source tree");
}

// Column index by name in a CSV header.
std::map<std::string, std::size_t> columns(const std::string& header) {
  std::map<std::string, std::size_t> c;
  std::stringstream s(header);
  std::string name;
  for (std::size_t i = 0; std::getline(s, name, ','); ++i) c[name] = i;
  return c;
}

std::vector<std::vector<std::string>> rows(const std::string& csv) {
  std::vector<std::vector<std::string>> r;
  std::stringstream s(csv);
  std::string line;
  std::getline(s, line);
  while (std::getline(s, line)) {
    std::vector<std::string> cells;
    std::stringstream l(line);
    std::string cell;
    while (std::getline(l, cell, ',')) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    r.push_back(cells);
  }
  return r;
}

// The standing quadruped: the world-axis normal forces summed over the feet equal its weight
// M g (M from the URDF's masses) within 1 % (the sole-frame f_z tilt with the shanks and sum to
// much less); the foot positions are the sole origins near the ground.
TEST(WalkSimCli, WorldFootForcesCarryTheWeight) {
  if (!fs::exists(kProgram)) FAIL() << "walk-sim not built at " << kProgram;
  const fs::path dir = scratch() / "quadruped";
  std::string out;
  ASSERT_EQ(shell(kProgram.string() + " run " + shipped("quadruped_stand_hold.yaml") +
                      " --set duration=1 --out " + dir.string(),
                  out),
            0)
      << out;
  const std::string csv = readFile(dir / "quadruped_stand_hold.csv");
  const auto c = columns(csv.substr(0, csv.find('\n')));
  const auto r = rows(csv);
  const double weight =
      walk::RobotModel::fromUrdfFile(std::string(WALK_SOURCE_DIR) + "/models/robots/quadruped.urdf")
          .totalMass() *
      9.81;
  const std::vector<std::string> feet = {"FR_foot", "FL_foot", "HR_foot", "HL_foot"};
  for (const auto& f : feet) {
    for (const char* suffix : {"_world_fx", "_world_fy", "_world_fz", "_px", "_py", "_pz"}) {
      ASSERT_TRUE(c.count(f + suffix)) << f + suffix;
    }
  }
  ASSERT_GT(r.size(), 900u);
  double world_sum = 0.0, local_sum = 0.0;
  int n = 0;
  for (std::size_t k = r.size() - 500; k < r.size(); ++k) {  // the last 0.5 s
    double world = 0.0;
    for (const auto& f : feet) {
      world += std::stod(r[k][c.at(f + "_world_fz")]);
      local_sum += std::stod(r[k][c.at(f + "_fz")]);
      EXPECT_NEAR(std::stod(r[k][c.at(f + "_pz")]), 0.02, 0.002);  // sphere foot radius 2 cm
      EXPECT_NEAR(std::abs(std::stod(r[k][c.at(f + "_px")])), 0.19, 0.01);
    }
    EXPECT_NEAR(world, weight, 0.01 * weight) << "t = " << r[k][0];
    world_sum += world;
    ++n;
  }
  EXPECT_NEAR(world_sum / n, weight, 0.01 * weight);
  EXPECT_LT(local_sum / n, 0.9 * weight);  // why the world axes are needed
}

// The biped under a push: the logged CoM velocity is the one whose steps give the logged CoM
// (ODE integrates positions with the new velocity: c_{k+1} = c_k + h v_{k+1}, for every body
// and so for their mass-weighted mean); the first row has forces and a ZMP.
TEST(WalkSimCli, ComVelocityAndFirstRowZmp) {
  if (!fs::exists(kProgram)) FAIL() << "walk-sim not built at " << kProgram;
  const fs::path dir = scratch() / "biped";
  std::string out;
  ASSERT_EQ(shell(kProgram.string() + " run " + shipped("biped_push_hold.yaml") +
                      " --set duration=1.2 --set log.digits=0 --out " + dir.string(),
                  out),
            0)
      << out;
  const std::string csv = readFile(dir / "biped_push_hold.csv");
  const auto c = columns(csv.substr(0, csv.find('\n')));
  const auto r = rows(csv);
  ASSERT_GT(r.size(), 1000u);
  const double h = 0.001;
  double largest_speed = 0.0;
  for (std::size_t k = 1; k < r.size(); ++k) {
    for (const char* a : {"x", "y", "z"}) {
      const double v = std::stod(r[k][c.at(std::string("com_v") + a)]);
      const double step = std::stod(r[k][c.at(std::string("com_") + a)]) -
                          std::stod(r[k - 1][c.at(std::string("com_") + a)]);
      EXPECT_NEAR(step / h, v, 1e-8) << "t = " << r[k][0] << " axis " << a;
      largest_speed = std::max(largest_speed, std::abs(v));
    }
  }
  EXPECT_GT(largest_speed, 0.02);  // the push did move the CoM
  // First row: loaded soles and a ZMP between them.
  const auto& first = r.front();
  ASSERT_FALSE(first[c.at("zmp_x")].empty()) << "no ZMP in the first row";
  const double fz = std::stod(first[c.at("r_sole_world_fz")]) + std::stod(first[c.at("l_sole_world_fz")]);
  EXPECT_GT(fz, 1.0);
  const double zy = std::stod(first[c.at("zmp_y")]);
  EXPECT_GT(zy, std::stod(first[c.at("r_sole_py")]));
  EXPECT_LT(zy, std::stod(first[c.at("l_sole_py")]));
}

}  // namespace
