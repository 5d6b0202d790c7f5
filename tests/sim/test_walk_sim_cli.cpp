// The walk-sim program end to end: a run writes the CSV log and the JSON summary and exits 0;
// a bad scenario exits 1 naming the key; a diverging run exits 2; --dump-scenario reloads.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sim/sim_test_support.hpp"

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
  if (!fs::exists(kProgram)) GTEST_SKIP() << "walk-sim not built at " << kProgram;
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
  if (!fs::exists(kProgram)) GTEST_SKIP() << "walk-sim not built at " << kProgram;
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
              1)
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
            2);
  EXPECT_NE(out.find("diverged"), std::string::npos) << out;
}

}  // namespace
