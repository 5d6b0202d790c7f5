// walk-mpc: the JSON answer equals ConvexMpc solved in-process on the same problem; bad input
// exits with status 1 and a message naming the key.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include <walk/planners/convex_mpc.hpp>

#include "planners/test_convex_mpc_standard.hpp"

namespace {

const std::string kProgram = std::string(WALK_BINARY_DIR) + "/bin/walk-mpc";

const char* kProblem = R"({
  "horizon": 10, "dt": 0.03,
  "body": {"mass": 9.0, "inertia": [0.07, 0.26, 0.242]},
  "weights": {"state": [0.25, 0.25, 10, 2, 2, 50, 0, 0, 0.3, 0.2, 0.2, 0.1], "force": 4e-5},
  "limits": {"mu": 0.4, "f_min": 0, "f_max": 120},
  "state": {"rpy": [0.15, 0, 0], "position": [0, 0, 0.30], "angular_velocity": [0, 0, 1.0],
            "velocity": [0.45, 0.6, 0]},
  "command": {"velocity": [0.5, 0], "height": 0.30, "yaw_rate": 0},
  "feet": [[0.19, -0.114, 0], [0.19, 0.114, 0], [-0.19, -0.114, 0], [-0.19, 0.114, 0]],
  "gait": {"name": "trot", "phase": 7}
})";

int runProgram(const std::string& input_text, const std::string& tag, std::string& out,
               std::string& err) {
  const std::string dir = std::string(WALK_BINARY_DIR) + "/test_convex_mpc_cli";
  std::filesystem::create_directories(dir);
  const std::string in = dir + "/" + tag + ".json", o = dir + "/" + tag + ".out.json",
                    e = dir + "/" + tag + ".err";
  std::ofstream(in) << input_text;
  const std::string cmd = kProgram + " --input " + in + " --output " + o + " 2> " + e;
  const int status = std::system(cmd.c_str());
  std::stringstream so, se;
  so << std::ifstream(o).rdbuf();
  se << std::ifstream(e).rdbuf();
  out = so.str();
  err = se.str();
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(WalkMpcCli, AnswerEqualsInProcessSolve) {
  if (!std::filesystem::exists(kProgram)) GTEST_SKIP() << kProgram << " not built";
  std::string out, err;
  ASSERT_EQ(runProgram(kProblem, "push", out, err), 0) << err;
  const auto j = nlohmann::json::parse(out);
  EXPECT_EQ(j["status"], "optimal");
  // Same problem in-process: the standard push case at trot phase 7.
  walk::ConvexMpc mpc(walk_test::standardConfig(10));
  auto pb = mpc.makeProblem();
  walk_test::standardProblem(mpc, walk_test::MpcCase::TrotPush, 7, pb);
  auto sol = mpc.makeSolution();
  ASSERT_EQ(mpc.solve(pb, sol), walk::QpStatus::Optimal);
  ASSERT_EQ(j["forces"].size(), 10u);
  for (int k = 0; k < 10; ++k)
    for (int leg = 0; leg < 4; ++leg)
      for (int a = 0; a < 3; ++a)
        EXPECT_NEAR(j["forces"][k][leg][a].get<double>(), sol.forces(3 * leg + a, k), 1e-9);
  EXPECT_NEAR(j["cost"].get<double>(), sol.cost, 1e-9 * sol.cost);
  EXPECT_EQ(j["variables"].get<int>(), sol.variables);
}

TEST(WalkMpcCli, ErrorsNameTheKey) {
  if (!std::filesystem::exists(kProgram)) GTEST_SKIP() << kProgram << " not built";
  struct Bad {
    std::string from, to, key;
  };
  const Bad cases[] = {{"\"mu\"", "\"muu\"", "limits.muu"},
                       {"\"position\": [0, 0, 0.30]", "\"position\": [0, 0]", "state.position"},
                       {"\"phase\": 7", "\"phase\": 7, \"speed\": 1", "gait.speed"},
                       {"\"name\": \"trot\"", "\"name\": \"moonwalk\"", "gait.name"}};
  int i = 0;
  for (const Bad& b : cases) {
    std::string text = kProblem;
    text.replace(text.find(b.from), b.from.size(), b.to);
    std::string out, err;
    EXPECT_EQ(runProgram(text, "bad" + std::to_string(i++), out, err), 1) << b.key;
    EXPECT_NE(err.find(b.key), std::string::npos) << err;
  }
}

}  // namespace
