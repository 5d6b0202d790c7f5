// walk-mpc: the JSON answer equals ConvexMpc solved in-process on the same problem; bad input
// exits with status 1 and a message naming the file and the key; command-line errors exit 2;
// deep, large or overflowing inputs give short messages, never a crash or a whole echoed value.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include <walk/planners/convex_mpc.hpp>

#include "planners/test_convex_mpc_standard.hpp"
#include "support/program_run.hpp"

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

// The scratch folder of the running test: ctest runs the tests of this file in parallel
// processes, so no two tests share a file.
std::string scratch() {
  return std::string(WALK_BINARY_DIR) + "/test_convex_mpc_cli/" +
         ::testing::UnitTest::GetInstance()->current_test_info()->name();
}

int runProgram(const std::string& input_text, const std::string& tag, std::string& out,
               std::string& err) {
  const std::string dir = scratch();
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
  if (!std::filesystem::exists(kProgram)) FAIL() << kProgram << " not built";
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
  if (!std::filesystem::exists(kProgram)) FAIL() << kProgram << " not built";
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
    const std::string tag = "bad" + std::to_string(i++);
    EXPECT_EQ(runProgram(text, tag, out, err), 1) << b.key;
    EXPECT_NE(err.find(b.key), std::string::npos) << err;
    EXPECT_NE(err.find("ErrorsNameTheKey/" + tag + ".json"), std::string::npos) << err;
  }
}

walk::test::ProgramOutput runArgs(const std::string& args) {
  return walk::test::runCommand(kProgram + " " + args, scratch() + "/args");
}

std::string writeInput(const std::string& tag, const std::string& text) {
  std::filesystem::create_directories(scratch());
  const std::string path = scratch() + "/" + tag + ".json";
  std::ofstream(path) << text;
  return path;
}

TEST(WalkMpcCli, HelpVersionAndUsageErrors) {
  if (!std::filesystem::exists(kProgram)) FAIL() << kProgram << " not built";
  const auto help = runArgs("--help");
  EXPECT_EQ(help.status, 0);
  for (const char* option : {"usage: walk-mpc", "--input", "--output", "--repeat", "--version"}) {
    EXPECT_NE(help.out.find(option), std::string::npos) << option << "\n" << help.out;
  }
  const auto version = runArgs("--version");
  EXPECT_EQ(version.status, 0);
  EXPECT_EQ(version.out, "walk-mpc " + walk::test::projectVersion() + "\n");
  const std::string problem = writeInput("usage", kProblem);
  // --repeat abc: the option and what it expects.
  const auto repeat = runArgs("--repeat abc " + problem);
  EXPECT_EQ(repeat.status, 2);
  EXPECT_NE(repeat.err.find("--repeat"), std::string::npos) << repeat.err;
  EXPECT_NE(repeat.err.find("expected a whole number"), std::string::npos) << repeat.err;
  EXPECT_NE(repeat.err.find("'abc'"), std::string::npos) << repeat.err;
  EXPECT_EQ(runArgs("--bogus " + problem).status, 2);
  EXPECT_EQ(runArgs("--input " + problem + " " + problem).status, 2);
}

// --input=FILE, --input FILE and the positional FILE are the same problem, and --repeat=3 the
// same as --repeat 3 (the forces agree; times differ).
TEST(WalkMpcCli, OptionForms) {
  if (!std::filesystem::exists(kProgram)) FAIL() << kProgram << " not built";
  const std::string problem = writeInput("forms", kProblem);
  std::vector<nlohmann::json> answers;
  for (const std::string& args : {"--input " + problem, "--input=" + problem, problem,
                                  "--repeat=3 " + problem, "--repeat 3 --input=" + problem}) {
    const auto r = runArgs(args);
    ASSERT_EQ(r.status, 0) << args << "\n" << r.err;
    answers.push_back(nlohmann::json::parse(r.out));
  }
  for (const auto& a : answers) EXPECT_EQ(a["forces"], answers[0]["forces"]);
  EXPECT_EQ(answers[3]["repeat"], 3);
  EXPECT_EQ(answers[4]["repeat"], 3);
}

// A QP that is not solved to optimality exits 3 (not 0, not the usage code 2) with its status
// in the output: a speed of 1e308 m/s makes the active-set backend report invalid input.
TEST(WalkMpcCli, NotOptimalExitsThree) {
  if (!std::filesystem::exists(kProgram)) FAIL() << kProgram << " not built";
  std::string text = kProblem;
  const std::string from = "\"velocity\": [0.45, 0.6, 0]";
  text.replace(text.find(from), from.size(), "\"velocity\": [0.45, 1e308, 0]");
  text.replace(text.find("\"horizon\": 10,"), 14,
               "\"horizon\": 10, \"structured_qp\": false, \"qp_backend\": \"active_set\",");
  std::string out, err;
  EXPECT_EQ(runProgram(text, "not_optimal", out, err), 3) << err;
  const auto j = nlohmann::json::parse(out);
  EXPECT_NE(j["status"], "optimal");
  // The structured solver on the same problem: never exit 0 (its answer cannot be finite).
  std::string structured = text;
  const std::string backend = "\"structured_qp\": false, \"qp_backend\": \"active_set\",";
  structured.replace(structured.find(backend), backend.size(), "");
  EXPECT_EQ(runProgram(structured, "not_optimal_structured", out, err), 3) << err;
}

// A number beyond the double range names its key and says it overflows.
TEST(WalkMpcCli, OverflowingNumberNamesTheKey) {
  if (!std::filesystem::exists(kProgram)) FAIL() << kProgram << " not built";
  std::string text = kProblem;
  const std::string from = "\"velocity\": [0.45, 0.6, 0]";
  text.replace(text.find(from), from.size(), "\"velocity\": [0.45, 1e309, 0]");
  std::string out, err;
  EXPECT_EQ(runProgram(text, "overflow", out, err), 1);
  EXPECT_NE(err.find("state.velocity[1]"), std::string::npos) << err;
  EXPECT_NE(err.find("overflows"), std::string::npos) << err;
  EXPECT_NE(err.find("overflow.json"), std::string::npos) << err;
}

// 100,000 nested lists (the recursive parser and printer would overflow the stack) and a list
// of 100,000 numbers where 3 are expected: exit 1 with a message of bounded length.
TEST(WalkMpcCli, DeepAndLargeInputsGiveShortMessages) {
  if (!std::filesystem::exists(kProgram)) FAIL() << kProgram << " not built";
  std::string out, err;
  EXPECT_EQ(runProgram(std::string(100000, '[') + std::string(100000, ']'), "deep", out, err), 1);
  EXPECT_NE(err.find("nested deeper"), std::string::npos) << err.substr(0, 500);
  EXPECT_LT(err.size(), 300u);
  std::string text = kProblem, many;
  for (int i = 0; i < 100000; ++i) many += (i ? ", " : "") + std::to_string(i);
  const std::string from = "\"position\": [0, 0, 0.30]";
  text.replace(text.find(from), from.size(), "\"position\": [" + many + "]");
  EXPECT_EQ(runProgram(text, "large", out, err), 1);
  EXPECT_NE(err.find("state.position"), std::string::npos) << err.substr(0, 500);
  EXPECT_LT(err.size(), 400u) << err.substr(0, 500);
  // The same value nested 40 deep (within the size limit, over the depth limit).
  EXPECT_EQ(runProgram("{\"horizon\": " + std::string(40, '[') + std::string(40, ']') + "}",
                       "deep40", out, err),
            1);
  EXPECT_NE(err.find("nested deeper"), std::string::npos) << err;
}

}  // namespace
