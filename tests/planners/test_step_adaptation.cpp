// Step adaptation: states inside the N-step region are captured in at most N steps in LIPM
// simulation (RK4, re-planning at every touch-down); states outside are reported not capturable.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <random>

#include "walk/planners/step_adaptation.hpp"

// Heap allocations of the whole process (malloc interposed), so that Eigen's are seen too.
#include "support/allocation_counter.hpp"
#include "support/lipm_rk4.hpp"

namespace {

using walk::CapturePoint;
using walk::LipmState;
using walk::StanceFoot;
using walk::StepAdaptation;
using walk::StepAdaptationStatus;

// RK4 on xdd = w^2 (x - p) with constant p (1 ms steps), independent of the closed forms.
LipmState simulate(const walk::Lipm& lipm, LipmState s, const Eigen::Vector2d& p, double t) {
  return walk::test::integrateLipm(lipm, s, p, t, static_cast<int>(std::ceil(t / 1e-3)));
}

bool inSole(const CapturePoint& cp, const StanceFoot& foot, const Eigen::Vector2d& p) {
  const Eigen::Vector2d local = Eigen::Rotation2Dd(-foot.yaw) * (p - foot.position);
  return std::abs(local.x()) <= cp.config().sole_length / 2 + 1e-9 &&
         std::abs(local.y()) <= cp.config().sole_width / 2 + 1e-9;
}

// Runs the adaptation in closed loop; returns the number of steps taken, or -1 on failure.
int captureInSimulation(const StepAdaptation& adaptation, LipmState s, StanceFoot stance,
                        int max_steps) {
  const CapturePoint& cp = adaptation.capturePoint();
  int taken = 0;
  for (;;) {
    const auto plan = adaptation.solve(s, stance, max_steps - taken);
    EXPECT_EQ(plan.status, StepAdaptationStatus::Captured);
    if (plan.status != StepAdaptationStatus::Captured) return -1;
    EXPECT_LE(plan.steps, max_steps - taken);
    if (plan.steps == 0) {
      // Ankle strategy: ZMP at the capture point, inside the sole; the CoM comes to rest.
      EXPECT_TRUE(inSole(cp, stance, plan.final_zmp));
      s = simulate(cp.lipm(), s, plan.final_zmp, 4.0);
      EXPECT_LT(s.velocity.norm(), 1e-3);
      EXPECT_LT((s.position - plan.final_zmp).norm(), 1e-3);
      return taken;
    }
    const auto& step = plan.step[0];
    EXPECT_TRUE(inSole(cp, stance, step.zmp));
    EXPECT_LE((step.position - stance.position).norm(), cp.config().max_step_length + 1e-12);
    EXPECT_NEAR(step.touchdown_time, cp.config().step_time, 1e-15);
    s = simulate(cp.lipm(), s, step.zmp, step.touchdown_time);
    EXPECT_LT((cp.instantaneous(s) - step.capture_point).norm(), 1e-6);
    if (stance.leg != walk::StanceLeg::Any) {
      // The swing foot lands on its own side of the stance foot (stance-foot frame).
      const Eigen::Vector2d local =
          Eigen::Rotation2Dd(-stance.yaw) * (step.position - stance.position);
      const double side = stance.leg == walk::StanceLeg::Right ? 1.0 : -1.0;
      EXPECT_GE(side * local.y(), cp.config().min_step_width - 1e-9);
    }
    stance = {step.position, step.yaw, walk::nextStanceLeg(stance.leg)};
    ++taken;
    if (taken > max_steps) return -1;
  }
}

class StepAdaptationLegs : public ::testing::TestWithParam<walk::StanceLeg> {};

TEST_P(StepAdaptationLegs, InsideTheNStepRegionIsCapturedInAtMostNSteps) {
  const StepAdaptation adaptation;
  const CapturePoint& cp = adaptation.capturePoint();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const StanceFoot stance{{0.4, -0.1}, 0.2, GetParam()};
  const Eigen::Matrix2d rot = Eigen::Rotation2Dd(stance.yaw).toRotationMatrix();
  int tested[3] = {0, 0, 0};
  for (int n = 0; n <= 2; ++n) {
    // Random ICP offsets in D_n but outside D_{n-1} (2 mm margins), a CoM near the foot, and
    // the velocity that gives that ICP.
    const walk::CaptureRegion& region = cp.capturable(n, stance.leg);
    const double ex = region.support({1, 0}), ey = region.support({0, 1});
    for (int trial = 0; trial < 2000 && tested[n] < 25; ++trial) {
      const Eigen::Vector2d offset(ex * unit(rng), ey * unit(rng));
      if (region.signedDistance(offset) > -2e-3) continue;
      bool fewer = false;  // capturable with fewer steps: not what this sample is for
      for (int m = 0; m < n; ++m) {
        fewer = fewer || cp.capturable(m, stance.leg).signedDistance(offset) < 2e-3;
      }
      if (fewer) continue;
      LipmState s;
      s.position = stance.position + Eigen::Vector2d(0.05 * unit(rng), 0.05 * unit(rng));
      s.velocity = cp.omega() * (stance.position + rot * offset - s.position);
      ASSERT_EQ(cp.stepsToCapture(s, stance), n);
      const int taken = captureInSimulation(adaptation, s, stance, n);
      EXPECT_GE(taken, 0);
      EXPECT_LE(taken, n);
      ++tested[n];
    }
  }
  for (int n = 0; n <= 2; ++n) EXPECT_GE(tested[n], 10) << n;
}

INSTANTIATE_TEST_SUITE_P(Legs, StepAdaptationLegs,
                         ::testing::Values(walk::StanceLeg::Any, walk::StanceLeg::Right,
                                           walk::StanceLeg::Left));

TEST(StepAdaptation, OutsideTheNStepRegionIsNotCapturable) {
  const StepAdaptation adaptation;
  const CapturePoint& cp = adaptation.capturePoint();
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const StanceFoot stance{{-0.2, 0.1}, -0.4};
  const Eigen::Matrix2d rot = Eigen::Rotation2Dd(stance.yaw).toRotationMatrix();
  int tested = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Eigen::Vector2d offset(unit(rng), unit(rng));
    for (int n = 0; n <= cp.config().max_steps; ++n) {
      if (cp.capturable(n).signedDistance(offset) < 2e-3) continue;
      LipmState s;
      s.position = stance.position;
      s.velocity = cp.omega() * rot * offset;
      const auto plan = adaptation.solve(s, stance, n);
      EXPECT_EQ(plan.status, StepAdaptationStatus::NotCapturable) << n;
      EXPECT_EQ(plan.steps, 0);
      ++tested;
    }
  }
  EXPECT_GT(tested, 100);
  // Beyond Koolen's infinite-step bound along x nothing captures the robot.
  LipmState s;
  s.position = stance.position;
  s.velocity = cp.omega() * rot * Eigen::Vector2d(2.0, 0.0);
  EXPECT_EQ(adaptation.solve(s, stance).status, StepAdaptationStatus::NotCapturable);
}

TEST(StepAdaptation, PlanRotatesAndTranslatesWithTheStance) {
  const StepAdaptation adaptation;
  LipmState s;
  s.position = {0.0, 0.0};
  s.velocity = {0.6, 0.2};
  const auto a = adaptation.solve(s, {{0.0, 0.0}, 0.0});
  ASSERT_EQ(a.status, StepAdaptationStatus::Captured);
  ASSERT_GE(a.steps, 1);
  const double angle = 0.7;
  const Eigen::Vector2d shift(3.0, -2.0);
  const Eigen::Rotation2Dd rot(angle);
  LipmState m;
  m.position = rot * s.position + shift;
  m.velocity = rot * s.velocity;
  const auto b = adaptation.solve(m, {shift, angle});
  ASSERT_EQ(b.steps, a.steps);
  for (int i = 0; i < a.steps; ++i) {
    EXPECT_LT((rot * a.step[i].position + shift - b.step[i].position).norm(), 1e-9);
    EXPECT_LT((rot * a.step[i].zmp + shift - b.step[i].zmp).norm(), 1e-9);
    EXPECT_NEAR(b.step[i].yaw, angle, 1e-15);
  }
  EXPECT_LT((rot * a.final_zmp + shift - b.final_zmp).norm(), 1e-9);
}

// A query allocates nothing.
TEST(StepAdaptation, SolveAllocatesNothing) {
  const StepAdaptation adaptation;
  LipmState s;
  s.velocity = {0.75, 0.1};
  const StanceFoot stance{{0.1, 0.2}, 0.3};
  walk::test::AllocationCounter counter;
  const auto result = adaptation.solve(s, stance);
  const long allocations = counter.count();
  EXPECT_EQ(result.status, StepAdaptationStatus::Captured);
  EXPECT_GE(result.steps, 1);
  EXPECT_EQ(allocations, 0);
}

TEST(StepAdaptation, NonFiniteInputIsReported) {
  const StepAdaptation adaptation;
  LipmState s;
  s.velocity.x() = std::nan("");
  EXPECT_EQ(adaptation.solve(s, {}).status, StepAdaptationStatus::InvalidInput);
  EXPECT_STREQ(walk::stepAdaptationStatusName(StepAdaptationStatus::NotCapturable),
               "not capturable");
}

}  // namespace
