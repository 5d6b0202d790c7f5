// Walking patterns by preview control: rest at the end, invariance to where the plan is,
// consistency with the cart-table model, ZMP inside the stance sole, no allocation.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "walk/planners/footstep_plan.hpp"
#include "walk/planners/walking_pattern.hpp"

// Heap allocations of the whole process (malloc interposed), so that Eigen's are seen too.
#include "support/allocation_counter.hpp"

namespace {

TEST(WalkingPattern, ComEndsAtRestOverTheFinalZmp) {
  for (const walk::FootstepPlan& plan :
       {walk::defaultFootstepPlan(), walk::straightFootstepPlan(7, 0.25, 0.18)}) {
    walk::WalkingPatternGenerator generator(plan);
    generator.generate();
    const walk::WalkingPattern& p = generator.pattern();
    const Eigen::Index last = p.size() - 1;
    const Eigen::Vector2d final_zmp = p.zmp_reference.col(last);
    const walk::StepSchedule& schedule = generator.schedule();
    EXPECT_LT((final_zmp - 0.5 * (schedule.finalFoot(0).position + schedule.finalFoot(1).position))
                  .norm(),
              1e-12);
    EXPECT_LT((p.com_position.col(last).head<2>() - final_zmp).norm(), 1e-3);
    EXPECT_LT(p.com_velocity.col(last).norm(), 1e-3);      // m/s
    EXPECT_LT(p.com_acceleration.col(last).norm(), 1e-2);  // m/s^2
    EXPECT_DOUBLE_EQ(p.com_position(2, last), plan.com_height);
  }
}

// The pattern is the cart-table's: p = x - (z_c/g) xdd, x integrates xd, xd integrates xdd.
TEST(WalkingPattern, ConsistentWithTheCartTable) {
  const walk::FootstepPlan plan = walk::defaultFootstepPlan();
  walk::WalkingPatternGenerator generator(plan);
  generator.generate();
  const walk::WalkingPattern& p = generator.pattern();
  const double h = plan.com_height / plan.gravity, t = plan.sample_period;
  for (Eigen::Index k = 1; k + 1 < p.size(); ++k) {
    const Eigen::Vector2d zmp =
        p.com_position.col(k).head<2>() - h * p.com_acceleration.col(k).head<2>();
    ASSERT_LT((zmp - p.zmp.col(k)).norm(), 1e-12) << k;
    // Triple integrator with piecewise-constant jerk u:
    //   (x(k+1) - x(k-1)) / 2T = xd(k) + (u(k) + u(k-1)) T^2 / 12,
    //   (xd(k+1) - xd(k-1)) / 2T = xdd(k) + (u(k) - u(k-1)) T / 4.
    const Eigen::Vector2d u(p.jerk_x(k), p.jerk_y(k)), u0(p.jerk_x(k - 1), p.jerk_y(k - 1));
    const Eigen::Vector2d dx =
        (p.com_position.col(k + 1) - p.com_position.col(k - 1)).head<2>() / (2 * t);
    ASSERT_LT((dx - p.com_velocity.col(k).head<2>() - (u + u0) * t * t / 12).norm(), 1e-9) << k;
    const Eigen::Vector2d dv =
        (p.com_velocity.col(k + 1) - p.com_velocity.col(k - 1)).head<2>() / (2 * t);
    ASSERT_LT((dv - p.com_acceleration.col(k).head<2>() - (u - u0) * t / 4).norm(), 1e-9) << k;
    ASSERT_NEAR(p.time(k), static_cast<double>(k) * t, 1e-12);
  }
}

// With a 1.6 s preview the cart-table ZMP stays within a few mm of the reference and so
// inside the stance sole (half width 60 mm) during single support.
TEST(WalkingPattern, ZmpTracksTheReferenceInsideTheSole) {
  const walk::FootstepPlan plan = walk::defaultFootstepPlan();
  walk::WalkingPatternGenerator generator(plan);
  generator.generate();
  const walk::WalkingPattern& p = generator.pattern();
  const walk::ZmpErrorStats stats = walk::zmpErrorStats(p);
  EXPECT_LT(stats.max, 5e-3);
  EXPECT_LT(stats.rms, 1e-3);
  for (Eigen::Index k = 0; k < p.size(); ++k) {
    const walk::SupportPhase s = p.support[static_cast<std::size_t>(k)];
    if (s == walk::SupportPhase::Double) continue;
    const int stance = s == walk::SupportPhase::Right ? 0 : 1;
    const Eigen::Vector2d foot = p.foot_pose[stance].col(k).head<2>();
    const Eigen::Vector2d local =
        Eigen::Rotation2Dd(-p.foot_pose[stance](3, k)) * (p.zmp.col(k) - foot);
    ASSERT_LT(std::abs(local.x()), plan.sole.length / 2) << k;
    ASSERT_LT(std::abs(local.y()), plan.sole.width / 2) << k;
    // The stance foot is on the ground; the swing foot is off it except at its ends.
    ASSERT_EQ(p.foot_pose[stance](2, k), 0.0);
  }
}

// The same plan moved 1 km away and rotated gives the same pattern relative to it.
TEST(WalkingPattern, InvariantToShiftAndRotation) {
  walk::FootstepPlan plan = walk::defaultFootstepPlan();
  plan.steps[3].yaw = 0.2;  // some yaw so that the feet rotate too
  plan.steps[4].yaw = 0.2;
  const Eigen::Vector2d offset(1000.0 * std::cos(0.3), 1000.0 * std::sin(0.3));
  const double angle = 2.5;
  walk::WalkingPatternGenerator a(plan);
  walk::WalkingPatternGenerator b(walk::transformed(plan, offset, angle));
  a.generate();
  b.generate();
  const walk::WalkingPattern& pa = a.pattern();
  const walk::WalkingPattern& pb = b.pattern();
  ASSERT_EQ(pa.size(), pb.size());
  const Eigen::Matrix2d r = Eigen::Rotation2Dd(angle).toRotationMatrix();
  // Scale of the trajectory: the extent of the walk (about 2 m), so 1e-9 relative is ~2 nm.
  const double scale = (pa.com_position.row(0).maxCoeff() - pa.com_position.row(0).minCoeff()) +
                       (pa.com_position.row(1).maxCoeff() - pa.com_position.row(1).minCoeff());
  double worst = 0.0, worst_rate = 0.0, worst_yaw = 0.0;
  for (Eigen::Index k = 0; k < pa.size(); ++k) {
    const Eigen::Vector2d com = r * pa.com_position.col(k).head<2>() + offset;
    worst = std::max(worst, (com - pb.com_position.col(k).head<2>()).norm());
    const Eigen::Vector2d zmp = r * pa.zmp.col(k) + offset;
    worst = std::max(worst, (zmp - pb.zmp.col(k)).norm());
    const Eigen::Vector2d ref = r * pa.zmp_reference.col(k) + offset;
    worst = std::max(worst, (ref - pb.zmp_reference.col(k)).norm());
    for (int f = 0; f < 2; ++f) {
      const Eigen::Vector2d foot = r * pa.foot_pose[f].col(k).head<2>() + offset;
      worst = std::max(worst, (foot - pb.foot_pose[f].col(k).head<2>()).norm());
      worst = std::max(worst, std::abs(pa.foot_pose[f](2, k) - pb.foot_pose[f](2, k)));
      worst_yaw = std::max(
          worst_yaw, std::abs(std::remainder(pa.foot_pose[f](3, k) + angle - pb.foot_pose[f](3, k),
                                             2 * M_PI)));
    }
    const Eigen::Vector2d vel = r * pa.com_velocity.col(k).head<2>();
    worst_rate = std::max(worst_rate, (vel - pb.com_velocity.col(k).head<2>()).norm());
    const Eigen::Vector2d acc = r * pa.com_acceleration.col(k).head<2>();
    worst_rate = std::max(worst_rate, (acc - pb.com_acceleration.col(k).head<2>()).norm());
    ASSERT_EQ(pa.support[static_cast<std::size_t>(k)], pb.support[static_cast<std::size_t>(k)]);
  }
  std::printf("shift 1 km + rotation: max position error %.3g m (scale %.3g m), rate error %.3g\n",
              worst, scale, worst_rate);
  EXPECT_LE(worst, 1e-9 * scale) << "positions [m]";
  EXPECT_LE(worst_rate, 1e-9 * scale) << "velocities and accelerations";
  EXPECT_LE(worst_yaw, 1e-12);
}

TEST(WalkingPattern, GenerateAllocatesNothing) {
  walk::WalkingPatternGenerator generator(walk::straightFootstepPlan(20, 0.2, 0.2));
  generator.generate();  // warm
  walk::test::AllocationCounter counter;
  generator.generate();
  generator.generateCom();
  const long allocations = counter.count();
  EXPECT_EQ(allocations, 0);
  EXPECT_GT(generator.samples(), 4000);
}

}  // namespace
