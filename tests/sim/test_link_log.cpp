// Link poses in the CSV log (scenario key log.links): the logged pose of every link is the
// forward kinematics (walk::RobotModel, KDL) of the logged base pose and joint positions of the
// same row, the listed links come in their order at the sole columns' tick, bad keys are errors
// naming log.links, the dump keeps the list, and logging them allocates nothing per step.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "sim/sim_test_support.hpp"
#include "support/allocation_counter.hpp"
#include "support/csv_reader.hpp"
#include "support/error_of.hpp"
#include "walk/core/robot/kinematics.hpp"
#include "walk/core/robot/robot_model.hpp"
#include "walk/sim/csv_log.hpp"
#include "walk/sim/hold_controller.hpp"
#include "walk/sim/scenario.hpp"
#include "walk/sim/simulation.hpp"

namespace {

namespace fs = std::filesystem;
using walk::sim::ControllerRegistry;
using walk::sim::test::shippedPosture;

std::string scenarioPath(const std::string& name) {
  return std::string(WALK_SOURCE_DIR) + "/sim/scenarios/" + name;
}

fs::path scratchCsv() {
  const fs::path dir = fs::path(WALK_BINARY_DIR) / "test_sim_link_log";
  fs::create_directories(dir);
  return dir / (std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) +
                ".csv");
}

// A logged CSV: its header's column indices and its rows as numbers (empty fields NaN).
struct Log {
  std::map<std::string, std::size_t> column;
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  double at(std::size_t row, const std::string& name) const {
    const auto it = column.find(name);
    if (it == column.end()) throw std::runtime_error("no column " + name);
    return rows[row][it->second];
  }
};

Log readLog(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  const auto cells = walk::test::readCsv(text.str());
  Log log;
  log.header = cells.at(0);
  for (std::size_t i = 0; i < log.header.size(); ++i) log.column[log.header[i]] = i;
  for (std::size_t r = 1; r < cells.size(); ++r) {
    std::vector<double> row;
    for (const std::string& c : cells[r]) row.push_back(c.empty() ? NAN : std::stod(c));
    log.rows.push_back(row);
  }
  return log;
}

// Runs scenario `file` with `overrides`, logged to a scratch file; returns the log and the
// scenario's setup.
Log runLogged(const std::string& file, const std::vector<std::string>& overrides,
              walk::sim::SimulationSetup* setup = nullptr) {
  auto scenario = walk::sim::loadScenario(file, ControllerRegistry::withBuiltins(),
                                          &shippedPosture, overrides);
  if (setup) *setup = scenario.setup;
  walk::sim::Simulation sim(scenario.setup, std::move(scenario.controller));
  const fs::path csv = scratchCsv();
  walk::sim::CsvLog log(csv.string(), sim.robot().jointNames(), sim.robot().feet(),
                        sim.controller().referenceNames(), scenario.setup.run.log_digits,
                        scenario.setup.run.log_links);
  const auto result = sim.run(&log);
  log.close();
  EXPECT_EQ(result.status, walk::sim::RunStatus::Completed) << result.message;
  return readLog(csv);
}

// Every row: the logged pose of every link against walk::forwardKinematics of the row's base
// pose and joints. The bound covers ODE's joint constraint error (maximal coordinates: the
// bodies drift apart by ~1e-8 m under load) and the 9 logged digits; a pose at the body's CoM
// or of another link is off by centimetres, one of the neighbouring tick by ~1e-4 m (links
// moving at 0.1 m/s).
void expectForwardKinematics(const Log& log, const walk::RobotModel& model,
                             const std::vector<std::string>& links, double position_tolerance,
                             double angle_tolerance, const std::string& what) {
  walk::RobotData data(model);
  Eigen::VectorXd q(model.nq());
  double worst_position = 0.0, worst_angle = 0.0;
  for (std::size_t r = 0; r < log.rows.size(); ++r) {
    Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
    base.translation() << log.at(r, "base_x"), log.at(r, "base_y"), log.at(r, "base_z");
    base.linear() = Eigen::Quaterniond(log.at(r, "base_qw"), log.at(r, "base_qx"),
                                       log.at(r, "base_qy"), log.at(r, "base_qz"))
                        .normalized()
                        .toRotationMatrix();
    for (int j = 0; j < model.nq(); ++j) {
      q[j] = log.at(r, "q_" + model.jointNames()[static_cast<std::size_t>(j)]);
    }
    walk::forwardKinematics(model, data, base, q);
    for (const std::string& link : links) {
      const Eigen::Isometry3d fk = walk::framePose(model, data, model.frameIndex(link));
      const std::string c = "link_" + link;
      const Eigen::Vector3d p(log.at(r, c + "_x"), log.at(r, c + "_y"), log.at(r, c + "_z"));
      const Eigen::Quaterniond o(log.at(r, c + "_qw"), log.at(r, c + "_qx"),
                                 log.at(r, c + "_qy"), log.at(r, c + "_qz"));
      EXPECT_NEAR(o.norm(), 1.0, 1e-7) << what << " " << link << " row " << r;
      worst_position = std::max(worst_position, (p - fk.translation()).norm());
      worst_angle =
          std::max(worst_angle, Eigen::AngleAxisd(o.normalized().toRotationMatrix() *
                                                  fk.linear().transpose())
                                    .angle());
    }
  }
  EXPECT_LT(worst_position, position_tolerance) << what;
  EXPECT_LT(worst_angle, angle_tolerance) << what;
}

TEST(LinkLog, EveryLoggedLinkIsTheForwardKinematicsOfItsRow) {
  // The pushed biped (it sways, so every link moves) and the standing quadruped, every link.
  for (const auto& [file, urdf] :
       {std::pair{std::string("biped_push_hold.yaml"), walk::robots::bipedUrdfPath()},
        std::pair{std::string("quadruped_stand_hold.yaml"), walk::robots::quadrupedUrdfPath()}}) {
    walk::sim::SimulationSetup setup;
    const Log log = runLogged(scenarioPath(file), {"duration=1.5", "log.links=true"}, &setup);
    const auto model = walk::RobotModel::fromUrdfFile(urdf);
    // links: true is every link of the robot, in name order, 7 columns each at the row's end.
    std::vector<std::string> all;
    for (const auto& frame : model.frames()) all.push_back(frame.name);
    std::sort(all.begin(), all.end());
    EXPECT_EQ(setup.run.log_links, all) << file;
    ASSERT_GT(log.header.size(), 7 * all.size());
    const std::size_t first = log.header.size() - 7 * all.size();
    for (std::size_t i = 0; i < all.size(); ++i) {
      EXPECT_EQ(log.header[first + 7 * i], "link_" + all[i] + "_x") << file;
      EXPECT_EQ(log.header[first + 7 * i + 6], "link_" + all[i] + "_qz") << file;
    }
    ASSERT_EQ(log.rows.size(), 1501u) << file;  // 1 kHz over 1.5 s, both ends
    for (const auto& row : log.rows) ASSERT_EQ(row.size(), log.header.size()) << file;
    expectForwardKinematics(log, model, all, 1e-6, 1e-6, file);
    // The push moved the pelvis: a pose held from the first row would not pass the check.
    double travel = 0.0;
    for (std::size_t r = 0; r < log.rows.size(); ++r) {
      travel = std::max(travel, std::abs(log.at(r, "link_" + model.baseLink() + "_x") -
                                         log.at(0, "link_" + model.baseLink() + "_x")));
    }
    if (file == "biped_push_hold.yaml") EXPECT_GT(travel, 5e-3);
  }
}

TEST(LinkLog, ListedLinksInTheirOrderAtTheTickOfTheSoleColumns) {
  const Log log = runLogged(scenarioPath("biped_push_hold.yaml"),
                            {"duration=1.2", "log={rate: 200, links: [l_sole, pelvis, r_shank]}"});
  const std::vector<std::string> expected_tail = {
      "link_l_sole_x",    "link_l_sole_y",    "link_l_sole_z",    "link_l_sole_qw",
      "link_l_sole_qx",   "link_l_sole_qy",   "link_l_sole_qz",   "link_pelvis_x",
      "link_pelvis_y",    "link_pelvis_z",    "link_pelvis_qw",   "link_pelvis_qx",
      "link_pelvis_qy",   "link_pelvis_qz",   "link_r_shank_x",   "link_r_shank_y",
      "link_r_shank_z",   "link_r_shank_qw",  "link_r_shank_qx",  "link_r_shank_qy",
      "link_r_shank_qz"};
  ASSERT_GT(log.header.size(), expected_tail.size());
  EXPECT_TRUE(std::equal(expected_tail.begin(), expected_tail.end(),
                         log.header.end() - static_cast<std::ptrdiff_t>(expected_tail.size())));
  EXPECT_EQ(std::count_if(log.header.begin(), log.header.end(),
                          [](const std::string& h) { return h.rfind("link_", 0) == 0; }),
            21);
  ASSERT_EQ(log.rows.size(), 241u);  // 200 Hz over 1.2 s
  for (std::size_t r = 0; r < log.rows.size(); ++r) {
    // The sole columns are the same pose at the same tick, written the same way.
    EXPECT_EQ(log.at(r, "link_l_sole_x"), log.at(r, "l_sole_px")) << r;
    EXPECT_EQ(log.at(r, "link_l_sole_y"), log.at(r, "l_sole_py")) << r;
    EXPECT_EQ(log.at(r, "link_l_sole_z"), log.at(r, "l_sole_pz")) << r;
    EXPECT_EQ(log.at(r, "link_pelvis_x"), log.at(r, "base_x")) << r;
    EXPECT_EQ(log.at(r, "link_pelvis_z"), log.at(r, "base_z")) << r;
  }
  expectForwardKinematics(log, walk::RobotModel::fromUrdfFile(walk::robots::bipedUrdfPath()),
                          {"l_sole", "pelvis", "r_shank"}, 1e-6, 1e-6, "listed");
}

TEST(LinkLog, WithoutLinksTheLogHasNoLinkColumns) {
  for (const char* links : {"", "log.links=false", "log.links=[]"}) {
    std::vector<std::string> overrides = {"duration=0.05"};
    if (*links) overrides.push_back(links);
    walk::sim::SimulationSetup setup;
    const Log log = runLogged(scenarioPath("biped_stand_hold.yaml"), overrides, &setup);
    EXPECT_TRUE(setup.run.log_links.empty()) << links;
    EXPECT_EQ(std::count_if(log.header.begin(), log.header.end(),
                            [](const std::string& h) { return h.rfind("link_", 0) == 0; }),
              0)
        << links;
    EXPECT_EQ(log.header.back(), "imu_az") << links;  // hold publishes no references
  }
}

TEST(LinkLog, BadLinksAreErrorsNamingTheKey) {
  const auto load = [](const std::string& value) {
    return walk::test::errorOf([&] {
      walk::sim::loadScenario(scenarioPath("biped_stand_hold.yaml"),
                              ControllerRegistry::withBuiltins(), &shippedPosture,
                              {"log.links=" + value});
    });
  };
  const std::string unknown = load("[pelvis, r_sholder]");
  EXPECT_CONTAINS(unknown, "log.links[1]");
  EXPECT_CONTAINS(unknown, "no link 'r_sholder'");
  const std::string twice = load("[pelvis, r_sole, pelvis]");
  EXPECT_CONTAINS(twice, "log.links[2]");
  EXPECT_CONTAINS(twice, "'pelvis' is listed twice");
  EXPECT_CONTAINS(load("{pelvis: 1}"), "log.links");
  EXPECT_CONTAINS(load("maybe"), "log.links");
  EXPECT_CONTAINS(load("[[pelvis]]"), "log.links[0]");
  EXPECT_CONTAINS(walk::test::errorOf([&] {
                    walk::sim::loadScenario(scenarioPath("biped_stand_hold.yaml"),
                                            ControllerRegistry::withBuiltins(), &shippedPosture,
                                            {"log.link=true"});
                  }),
                  "log.link");

  // A setup built in code is checked by the simulation, naming the key too.
  walk::sim::SimulationSetup s;
  s.robot = walk::sim::test::standingRobot(true);
  s.run.log_links = {"pelvis", "nose"};
  const std::string message = walk::test::errorOf([&] {
    walk::sim::Simulation sim(s, std::make_unique<walk::sim::HoldController>());
  });
  EXPECT_CONTAINS(message, "log.links[1]");
  EXPECT_CONTAINS(message, "nose");
}

TEST(LinkLog, TheDumpKeepsTheLinks) {
  for (const char* links : {"log.links=[r_foot, torso]", "log.links=true", "log.links=false"}) {
    auto s = walk::sim::loadScenario(scenarioPath("biped_stand_hold.yaml"),
                                     ControllerRegistry::withBuiltins(), &shippedPosture,
                                     {links});
    const fs::path dumped = scratchCsv().replace_extension(".yaml");
    std::ofstream(dumped) << walk::sim::dumpScenario(s);
    const auto again =
        walk::sim::loadScenario(dumped.string(), ControllerRegistry::withBuiltins());
    EXPECT_EQ(again.setup.run.log_links, s.setup.run.log_links) << links;
  }
}

TEST(LinkLog, LoggingLinksAllocatesNothingPerStep) {
  walk::sim::SimulationSetup s;
  s.robot = walk::sim::test::standingRobot(true);
  s.run.duration = 1.0;
  s.run.log_links = {"pelvis", "r_sole", "l_sole", "r_shank", "l_thigh", "imu"};
  walk::sim::Simulation sim(s, std::make_unique<walk::sim::HoldController>());
  const fs::path csv = scratchCsv();
  walk::sim::CsvLog log(csv.string(), sim.robot().jointNames(), sim.robot().feet(), {}, 9,
                        s.run.log_links);
  for (int k = 0; k < 100; ++k) ASSERT_TRUE(sim.step(&log));
  {
    walk::test::AllocationCounter counter;
    for (int k = 0; k < 500; ++k) sim.step(&log);
    EXPECT_EQ(counter.count(), 0);
  }
  log.close();
  EXPECT_EQ(log.rows(), 600);
}

}  // namespace
