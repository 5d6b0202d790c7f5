// The reduced LCP solve of dWorldStep (walk/sim/ode_lcp.hpp): the shipped biped walk and
// quadruped trot take it on every step and end where ODE's solver on the whole problem ends
// (to round-off), with the biped's servo motors eliminated too while they are within their
// effort limits and without them at the limits; free bodies on the terrain (no unbounded rows) fall back to ODE's solver;
// QuickStep never reaches the LCP solver. Without the reduction compiled in (not ODE 0.16.x
// double precision) both counts stay 0 and the runs are the same.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "sim/sim_test_support.hpp"
#include "walk/runner/controllers.hpp"
#include "walk/sim/ode_lcp.hpp"
#include "walk/sim/scenario.hpp"
#include "walk/sim/simulation.hpp"
#include "walk/sim/world.hpp"

namespace walk::sim {
namespace {

// Restores the switch on scope exit (the tests of this program run in one thread).
class ReductionSwitch {
 public:
  explicit ReductionSwitch(bool enabled) : previous_(odeLcpReductionEnabled()) {
    setOdeLcpReductionEnabled(enabled);
  }
  ~ReductionSwitch() { setOdeLcpReductionEnabled(previous_); }
  ReductionSwitch(const ReductionSwitch&) = delete;
  ReductionSwitch& operator=(const ReductionSwitch&) = delete;

 private:
  bool previous_;
};

OdeLcpCounts countsSince(const OdeLcpCounts& before) {
  const OdeLcpCounts now = odeLcpCounts();
  return {now.reduced - before.reduced, now.full - before.full,
          now.box_rows_free - before.box_rows_free};
}

struct RunEnd {
  RunStatus status = RunStatus::Completed;
  GroundTruth truth;        // after the last step
  OdeLcpCounts solves;      // during the run
  std::int64_t steps = 0;
  double max_com_displacement = 0.0;  // horizontal, from the initial CoM [m]
};

// Runs a shipped scenario for `duration` seconds with the reduction on or off.
RunEnd runScenario(const std::string& file, double duration, bool reduction,
                   std::vector<std::string> overrides = {}) {
  const ReductionSwitch with(reduction);
  overrides.push_back("duration=" + std::to_string(duration));
  Scenario sc = loadScenario(std::string(WALK_SOURCE_DIR) + "/sim/scenarios/" + file,
                             runner::controllerRegistry(), &test::shippedPosture, overrides);
  EXPECT_EQ(sc.setup.world.method, StepMethod::Dantzig) << file;
  Simulation sim(sc.setup, std::move(sc.controller));
  const OdeLcpCounts before = odeLcpCounts();
  RunEnd end;
  const RunResult result = sim.run();
  end.status = result.status;
  end.max_com_displacement = result.max_com_displacement;
  end.solves = countsSince(before);
  end.truth = sim.groundTruth();
  end.steps = sim.totalSteps();
  return end;
}

// The same run with the reduction and with ODE's solver on the whole problem.
//
// Tolerance: both solve the same positive definite LCP, so each step's constraint forces agree
// to the round-off of the two factorisations (relative ~1e-8 at most, usually ~1e-12); the
// simulated states then differ by that round-off integrated over the run, a few orders below
// 1e-9 m for these runs (the measured differences are printed). 1e-9 m (1e-9 rad, 1e-8 m/s) is
// six orders of magnitude below what any test of the walk scores (0.1 mm and up), and far
// above round-off, yet a single wrong constraint force (a wrong row, a sign, a missed
// friction index) would move the robot by millimetres within a few steps.
// Returns the run with the reduction.
RunEnd expectSameRun(const std::string& file, double duration, std::int64_t min_reduced,
                     const std::vector<std::string>& overrides = {}) {
  const RunEnd reduced = runScenario(file, duration, true, overrides);
  const RunEnd full = runScenario(file, duration, false, overrides);
  EXPECT_EQ(reduced.status, RunStatus::Completed) << file;
  EXPECT_EQ(full.status, RunStatus::Completed) << file;
  if (odeLcpReductionCompiled()) {
    // Not vacuous: (nearly) every step of the run was solved reduced.
    EXPECT_GE(reduced.solves.reduced, min_reduced) << file;
    EXPECT_LE(reduced.solves.full, reduced.steps / 100) << file;
    // Switched off: ODE's solver on every step.
    EXPECT_EQ(full.solves.reduced, 0) << file;
    EXPECT_GE(full.solves.full, min_reduced) << file;
  } else {
    EXPECT_EQ(reduced.solves.reduced + reduced.solves.full, 0) << file;
    EXPECT_EQ(full.solves.reduced + full.solves.full, 0) << file;
  }
  const double d_base = (reduced.truth.base_pose.translation() -
                         full.truth.base_pose.translation()).norm();
  const double d_rot = Eigen::AngleAxisd(reduced.truth.base_pose.linear().transpose() *
                                         full.truth.base_pose.linear()).angle();
  const double d_com = (reduced.truth.com - full.truth.com).norm();
  const double d_vcom = (reduced.truth.com_velocity - full.truth.com_velocity).norm();
  std::printf("%s, %.1f s: %lld reduced (%lld with the motors free) and %lld full solves; "
              "|d base| %.3g m, d rot %.3g rad, |d CoM| %.3g m, |d CoM velocity| %.3g m/s\n",
              file.c_str(), duration, static_cast<long long>(reduced.solves.reduced),
              static_cast<long long>(reduced.solves.box_rows_free),
              static_cast<long long>(reduced.solves.full), d_base, d_rot, d_com, d_vcom);
  EXPECT_LT(d_base, 1e-9) << file;
  EXPECT_LT(d_rot, 1e-9) << file;
  EXPECT_LT(d_com, 1e-9) << file;
  EXPECT_LT(d_vcom, 1e-8) << file;
  // It moved: the comparison is not between two robots standing still.
  std::printf("%s: largest horizontal CoM displacement %.1f mm\n", file.c_str(),
              1e3 * full.max_com_displacement);
  EXPECT_GT(full.max_com_displacement, 0.01) << file;
  return reduced;
}

TEST(OdeLcpReduction, BipedWalkEndsWhereOdesSolverEnds) {
  // 3 s: the 1.6 s initial double support, the first step's lift-off and most of its swing.
  const RunEnd run = expectSameRun("biped_walk.yaml", 3.0, 2900);
  if (odeLcpReductionCompiled()) {
    // The servos stay within their effort limits: (nearly) every solve eliminated the motor
    // rows with the joints' (the Dantzig pivoting ran on the contact rows only).
    EXPECT_GE(run.solves.box_rows_free, 2900);
  }
}

TEST(OdeLcpReduction, SaturatedMotorsFallBackToTheReductionWithoutThem) {
  // The biped holding a pelvis 40 times as heavy: after 25 ms the servos are at their effort
  // limits, and the CoM moves 11 cm in 0.5 s. A motor row at its bound is not free, so those
  // solves take the reduction of the joints' rows only, and still end where ODE's solver ends.
  const RunEnd run = expectSameRun("biped_heavy_trunk_hold.yaml", 0.5, 490,
                                   {"robot.mass_scale={pelvis: 40}"});
  if (odeLcpReductionCompiled()) {
    EXPECT_GE(run.solves.box_rows_free, 1);                       // before the limits
    EXPECT_LE(run.solves.box_rows_free, run.solves.reduced / 2);  // then at them
  }
}

TEST(OdeLcpReduction, QuadrupedTrotEndsWhereOdesSolverEnds) {
  // 1.5 s: 0.5 s standing, then 1 s of trot (diagonal pairs of point feet in contact).
  expectSameRun("quadruped_trot.yaml", 1.5, 1450);
}

Eigen::Isometry3d at(double x, double y, double z) {
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.translation() = Eigen::Vector3d(x, y, z);
  return p;
}

TEST(OdeLcpReduction, FreeBodiesFallBackToOdesSolver) {
  // A box resting on the plane: contact rows only, no unbounded row to eliminate.
  const ReductionSwitch with(true);
  WorldConfig config;
  config.method = StepMethod::Dantzig;
  World world(config);
  world.addBox(2.0, Eigen::Vector3d(0.2, 0.1, 0.05), at(0.0, 0.0, 0.025));
  const OdeLcpCounts before = odeLcpCounts();
  for (int k = 0; k < 200; ++k) world.step();
  const OdeLcpCounts solves = countsSince(before);
  EXPECT_EQ(solves.reduced, 0);
  if (odeLcpReductionCompiled()) {
    EXPECT_GE(solves.full, 190);  // (nearly) every step: the box starts on the plane
  } else {
    EXPECT_EQ(solves.full, 0);
  }
}

TEST(OdeLcpReduction, QuickStepNeverReachesTheLcpSolver) {
  const ReductionSwitch with(true);
  Scenario sc = loadScenario(std::string(WALK_SOURCE_DIR) + "/sim/scenarios/biped_walk.yaml",
                             runner::controllerRegistry(), &test::shippedPosture,
                             {"duration=0.2", "world.method=quickstep"});
  Simulation sim(sc.setup, std::move(sc.controller));
  const OdeLcpCounts before = odeLcpCounts();
  EXPECT_EQ(sim.run().status, RunStatus::Completed);
  const OdeLcpCounts solves = countsSince(before);
  EXPECT_EQ(solves.reduced, 0);
  EXPECT_EQ(solves.full, 0);
}

TEST(OdeLcpReduction, SwitchTurnsItOnAndOff) {
  const bool initial = odeLcpReductionEnabled();
  setOdeLcpReductionEnabled(false);
  EXPECT_FALSE(odeLcpReductionEnabled());
  setOdeLcpReductionEnabled(true);
  EXPECT_EQ(odeLcpReductionEnabled(), odeLcpReductionCompiled());
  setOdeLcpReductionEnabled(initial);
}

}  // namespace
}  // namespace walk::sim
