// The quadruped command schedule (runner/quadruped_command.hpp): entries inherit the previous
// entry's values, at() picks the entry holding at a time (binary search against a linear scan),
// and bad schedules are errors naming the entry and key.
#include "support/error_of.hpp"

#include <gtest/gtest.h>

#include "walk/core/config/config.hpp"
#include "walk/core/config/config_file.hpp"
#include "walk/runner/quadruped_command.hpp"

namespace walk::runner {
namespace {

QuadrupedCommandSchedule parse(const std::string& text) {
  const auto file = ConfigFile::parse(text, "commands.yaml");
  QuadrupedCommandSchedule schedule;
  load(file.root(), schedule);
  file.root().finish();
  return schedule;
}

TEST(QuadrupedCommand, EntriesInheritThePreviousValues) {
  const auto s = parse(
      "- {time: 0, gait: stand}\n"
      "- {time: 0.5, gait: trot, velocity: [0.5, 0.1], height: 0.27}\n"
      "- {time: 2, yaw_rate: 0.4}\n"
      "- {time: 3, gait: walk, velocity: [0, 0], rpy: [0.1, 0, 0]}\n");
  const auto& c = s.commands();
  ASSERT_EQ(c.size(), 4u);
  EXPECT_EQ(c[0].gait, "stand");
  EXPECT_EQ(c[0].velocity, Eigen::Vector2d::Zero());
  EXPECT_LT(c[0].height, 0.0);  // unset: the starting height
  EXPECT_EQ(c[2].gait, "trot");
  EXPECT_EQ(c[2].velocity, Eigen::Vector2d(0.5, 0.1));
  EXPECT_EQ(c[2].height, 0.27);
  EXPECT_EQ(c[2].yaw_rate, 0.4);
  EXPECT_EQ(c[3].yaw_rate, 0.4);
  EXPECT_EQ(c[3].velocity, Eigen::Vector2d::Zero());
  EXPECT_EQ(c[3].rpy, Eigen::Vector3d(0.1, 0, 0));
  // at(t): the last entry whose time is <= t, the same as a linear scan, everywhere.
  for (double t = -1.0; t < 5.0; t += 0.01) {
    std::size_t expected = 0;
    for (std::size_t i = 0; i < c.size(); ++i) {
      if (c[i].time <= t) expected = i;
    }
    EXPECT_EQ(s.indexAt(t), expected) << t;
    EXPECT_EQ(&s.at(t), &c[expected]) << t;
  }
  EXPECT_EQ(s.indexAt(0.5), 1u);  // a command holds from its own time on
}

TEST(QuadrupedCommand, BadSchedulesNameTheEntryAndKey) {
  const auto error = [](const std::string& text) {
    return walk::test::errorOf([&] { parse(text); });
  };
  EXPECT_CONTAINS(error("[]\n"), "at least one command");
  EXPECT_CONTAINS(error("- {gait: trot}\n"), "time");
  EXPECT_CONTAINS(error("- {time: 0.1}\n"), "first command must be at time 0");
  EXPECT_CONTAINS(error("- {time: 0}\n- {time: 1}\n- {time: 1}\n"), "[2].time");
  EXPECT_CONTAINS(error("- {time: 0, gait: canter}\n"), "canter");
  EXPECT_CONTAINS(error("- {time: 0, velocity: [1]}\n"), "velocity");
  EXPECT_CONTAINS(error("- {time: 0, speed: 1}\n"), "speed");
  EXPECT_CONTAINS(error("- {time: 0, height: -0.2}\n"), "height");
  EXPECT_CONTAINS(error("time: 0\n"), "list");
  // The constructor checks as much as the loader.
  QuadrupedCommand bad;
  bad.gait = "canter";
  EXPECT_CONTAINS(walk::test::errorOf([&] { QuadrupedCommandSchedule({bad}); }), "canter");
}

}  // namespace
}  // namespace walk::runner
