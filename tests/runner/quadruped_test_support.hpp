#pragma once
// Shared checks of the quadruped controllers' tests.
#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "walk/sim/controller.hpp"

namespace walk::test {

// One NaN in the sample `good` (what: "encoder", "gyro" or "force") stops `controller` with
// Failed, a state-estimation message and a damping command (zero torque and stiffness, some
// damping), and it stays failed on the good sample.
inline void expectNaNStopsWithDamping(sim::Controller& controller, const sim::SensorData& good,
                                      const std::string& what) {
  sim::SensorData bad = good;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (what == "encoder") bad.q(4) = nan;
  if (what == "gyro") bad.imu.gyro.y() = nan;
  if (what == "force") bad.feet[2].force.z() = nan;
  sim::JointCommand command = sim::JointCommand::zero(good.q);
  EXPECT_EQ(controller.update(bad, command), sim::ControlStatus::Failed) << what;
  EXPECT_NE(controller.failureMessage().find("state estimation failed"), std::string::npos);
  EXPECT_TRUE(command.tau.allFinite()) << what;
  EXPECT_EQ(command.tau.norm(), 0.0) << what;
  EXPECT_GT(command.kd.minCoeff(), 0.0) << what;  // damping, no stiffness
  EXPECT_EQ(command.kp.norm(), 0.0) << what;
  EXPECT_EQ(controller.update(good, command), sim::ControlStatus::Failed) << what;
}

}  // namespace walk::test
