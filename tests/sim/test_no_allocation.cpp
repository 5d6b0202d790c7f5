// After initialisation a simulation step (control, sensors, actuators, contacts, ODE step,
// logging) allocates no heap memory: malloc is counted by interposing it in this executable
// (tests/support/allocation_counter.hpp).
#include <gtest/gtest.h>

#include <filesystem>

#include "sim/sim_test_support.hpp"
#include "support/allocation_counter.hpp"
#include "walk/sim/csv_log.hpp"
#include "walk/sim/hold_controller.hpp"
#include "walk/sim/simulation.hpp"

namespace {

TEST(NoAllocation, SimulationStepAllocatesNothingAfterWarmUp) {
  for (auto [biped, quickstep] : {std::pair{true, false}, std::pair{false, false},
                                   std::pair{true, true}, std::pair{false, true}}) {
    walk::sim::SimulationSetup s;
    if (quickstep) {  // the former standing scenarios' solver: QuickStep, warm-started joints
      s.world.method = walk::sim::StepMethod::QuickStep;
      s.world.sor = 1.0;
      s.world.warm_start = 0.9;
    }
    s.robot = walk::sim::test::standingRobot(biped);
    s.imu.gyro_noise = 0.01;
    s.imu.accel_noise = 0.1;
    s.run.duration = 1.0;
    walk::sim::Push push;
    push.magnitude = 10;
    push.start = 0.5;
    s.pushes = {push};
    walk::sim::Simulation sim(s, std::make_unique<walk::sim::HoldController>());
    const auto csv = std::filesystem::path(WALK_BINARY_DIR) / "walk_sim_no_allocation.csv";
    // Log numbers with 9 digits (the default) for the biped, exact shortest text otherwise.
    walk::sim::CsvLog log(csv.string(), sim.robot().jointNames(), sim.robot().feet(), {},
                          biped ? 9 : 0);
    for (int k = 0; k < 300; ++k) ASSERT_TRUE(sim.step(&log));  // warm-up: contacts settle
    {
      walk::test::AllocationCounter counter;
      for (int k = 0; k < 500; ++k) sim.step(&log);
      EXPECT_EQ(counter.count(), 0)
          << (biped ? "biped" : "quadruped") << (quickstep ? ", quickstep" : ", dantzig");
    }
    log.close();
  }
}

// The scoring (torque and tilt sums, CoM trace, push offsets, the support polygon of step 50),
// the moving ground and the non-foot contact check allocate nothing either: a biped on
// oscillating platforms, pushed, counted over steps 20..600 (step 50 inside), and a collapsing
// biped (passive, the fall not stopping the run) counted while its knees and pelvis hit the
// ground (ODE's step arena would grow for the extra contact rows without the World's reserve).
TEST(NoAllocation, ScoringMovingGroundAndNonFootContactAllocateNothing) {
  {
    walk::sim::SimulationSetup s;
    s.robot = walk::sim::test::standingRobot(true);
    s.world.terrain.type = walk::sim::TerrainType::Platforms;
    for (auto& p : s.world.terrain.platforms) {
      p.amplitude = 0.002;
      p.frequency = 2.0;
    }
    s.world.terrain.platforms[1].phase = M_PI;
    s.run.duration = 1.0;
    walk::sim::Push push;
    push.magnitude = 20;
    push.start = 0.2;
    push.duration = 0.1;
    s.pushes = {push};
    walk::sim::Simulation sim(s, std::make_unique<walk::sim::HoldController>());
    for (int k = 0; k < 20; ++k) ASSERT_TRUE(sim.step());
    {
      walk::test::AllocationCounter counter;
      for (int k = 20; k < 600; ++k) sim.step();
      EXPECT_EQ(counter.count(), 0) << "platforms";
    }
    EXPECT_FALSE(sim.result().initial_support_polygon.empty());
  }
  {
    walk::sim::SimulationSetup s;
    s.robot = walk::sim::test::standingRobot(true);
    s.run.duration = 2.0;
    s.run.stop_on_fall = false;
    walk::sim::Simulation sim(s, std::make_unique<walk::sim::PassiveController>());
    for (int k = 0; k < 20; ++k) ASSERT_TRUE(sim.step());
    {
      walk::test::AllocationCounter counter;
      while (sim.step()) {
      }
      EXPECT_EQ(counter.count(), 0) << "collapse";
    }
    EXPECT_TRUE(sim.result().non_foot_contact);
  }
}

}  // namespace
