// After initialisation a simulation step (control, sensors, actuators, contacts, ODE step,
// logging) allocates no heap memory: malloc is counted by interposing it in this executable.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>

#include "walk/models/robots.hpp"
#include "walk/sim/csv_log.hpp"
#include "walk/sim/hold_controller.hpp"
#include "walk/sim/simulation.hpp"

extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
}

namespace {
std::atomic<long> g_allocations{0};
std::atomic<bool> g_counting{false};
}  // namespace

extern "C" void* malloc(std::size_t n) {
  if (g_counting.load(std::memory_order_relaxed)) ++g_allocations;
  return __libc_malloc(n);
}
extern "C" void* calloc(std::size_t n, std::size_t s) {
  if (g_counting.load(std::memory_order_relaxed)) ++g_allocations;
  return __libc_calloc(n, s);
}
extern "C" void* realloc(void* p, std::size_t n) {
  if (g_counting.load(std::memory_order_relaxed)) ++g_allocations;
  return __libc_realloc(p, n);
}

namespace {

TEST(NoAllocation, SimulationStepAllocatesNothingAfterWarmUp) {
  for (auto [biped, quickstep] : {std::pair{true, false}, std::pair{false, false},
                                   std::pair{true, true}, std::pair{false, true}}) {
    walk::sim::SimulationSetup s;
    if (quickstep) {  // the shipped standing scenarios' solver: QuickStep, warm-started joints
      s.world.method = walk::sim::StepMethod::QuickStep;
      s.world.sor = 1.0;
      s.world.warm_start = 0.9;
    }
    s.robot.urdf = biped ? walk::robots::bipedUrdfPath() : walk::robots::quadrupedUrdfPath();
    s.robot.base_pose.translation() =
        Eigen::Vector3d(0, 0, biped ? walk::robots::bipedNominalBaseHeight()
                                    : walk::robots::quadrupedNominalBaseHeight());
    s.robot.q = biped ? walk::robots::bipedNominalStance() : walk::robots::quadrupedNominalStance();
    s.robot.feet = biped ? std::vector<std::string>{"r_sole", "l_sole"}
                         : std::vector<std::string>{"FR_foot", "FL_foot", "HR_foot", "HL_foot"};
    s.imu.gyro_noise = 0.01;
    s.imu.accel_noise = 0.1;
    s.run.duration = 1.0;
    walk::sim::Push push;
    push.magnitude = 10;
    push.start = 0.5;
    s.pushes = {push};
    walk::sim::Simulation sim(s, std::make_unique<walk::sim::HoldController>());
    const auto csv = std::filesystem::path(WALK_BINARY_DIR) / "walk_sim_no_allocation.csv";
    walk::sim::CsvLog log(csv.string(), sim.robot().jointNames(), sim.robot().feet(), {});
    for (int k = 0; k < 300; ++k) ASSERT_TRUE(sim.step(&log));  // warm-up: contacts settle
    g_allocations = 0;
    g_counting = true;
    for (int k = 0; k < 500; ++k) sim.step(&log);
    g_counting = false;
    EXPECT_EQ(g_allocations.load(), 0)
        << (biped ? "biped" : "quadruped") << (quickstep ? ", quickstep" : ", dantzig");
    log.close();
  }
}

}  // namespace
