// Swing trajectory: end conditions, apex, continuity and derivative consistency.
#include <gtest/gtest.h>

#include <cmath>

#include <walk/core/error.hpp>
#include <walk/planners/swing_trajectory.hpp>

namespace {

using walk::SwingTrajectory;

TEST(SwingTrajectory, EndConditions) {
  const Eigen::Vector3d a(0.1, -0.2, 0.0), b(0.35, -0.1, 0.05);
  const SwingTrajectory traj(a, b, 0.08, 0.3);
  const auto s0 = traj.evaluate(0.0);
  const auto s1 = traj.evaluate(0.3);
  EXPECT_LT((s0.position - a).norm(), 1e-12);
  EXPECT_LT((s1.position - b).norm(), 1e-12);
  EXPECT_LT(s0.velocity.norm(), 1e-12);
  EXPECT_LT(s1.velocity.norm(), 1e-12);
  // Horizontal acceleration zero at both ends.
  EXPECT_LT(s0.acceleration.head<2>().norm(), 1e-12);
  EXPECT_LT(s1.acceleration.head<2>().norm(), 1e-12);
}

TEST(SwingTrajectory, ApexAtMidSwingAboveHigherEnd) {
  const Eigen::Vector3d a(0.0, 0.0, 0.02), b(0.2, 0.0, 0.07);
  const double apex = 0.1, T = 0.25;
  const SwingTrajectory traj(a, b, apex, T);
  const auto mid = traj.evaluate(0.5 * T);
  EXPECT_NEAR(mid.position.z(), 0.07 + apex, 1e-12);
  EXPECT_NEAR(mid.velocity.z(), 0.0, 1e-12);
  // Apex is the maximum of z over the swing.
  for (int i = 0; i <= 1000; ++i) {
    EXPECT_LE(traj.evaluate(T * i / 1000.0).position.z(), 0.07 + apex + 1e-12);
  }
  // Horizontal midpoint by symmetry of the quintic.
  EXPECT_NEAR(mid.position.x(), 0.1, 1e-12);
}

TEST(SwingTrajectory, ClampsTime) {
  const Eigen::Vector3d a(0.0, 0.0, 0.0), b(0.2, 0.1, 0.0);
  const SwingTrajectory traj(a, b, 0.05, 0.2);
  EXPECT_LT((traj.evaluate(-1.0).position - a).norm(), 1e-12);
  EXPECT_LT((traj.evaluate(5.0).position - b).norm(), 1e-12);
  EXPECT_LT(traj.evaluate(5.0).velocity.norm(), 1e-12);
}

TEST(SwingTrajectory, ContinuityAndDerivativesMatchFiniteDifferences) {
  const Eigen::Vector3d a(-0.05, 0.1, 0.01), b(0.25, 0.15, -0.03);
  const double T = 0.33;
  const SwingTrajectory traj(a, b, 0.09, T);
  const double h = 1e-6;
  double max_jump_p = 0.0, max_jump_v = 0.0;
  for (int i = 1; i < 400; ++i) {
    const double t = T * i / 400.0;
    const auto sm = traj.evaluate(t - h), s = traj.evaluate(t), sp = traj.evaluate(t + h);
    const Eigen::Vector3d v_fd = (sp.position - sm.position) / (2 * h);
    const Eigen::Vector3d a_fd = (sp.velocity - sm.velocity) / (2 * h);
    EXPECT_LT((v_fd - s.velocity).norm(), 1e-6) << "t = " << t;
    // At the apex junction the jerk jumps, so the central difference is only O(h) accurate.
    const double tol_a = std::abs(t - 0.5 * T) < 2 * h ? 1e-2 : 1e-4;
    EXPECT_LT((a_fd - s.acceleration).norm(), tol_a) << "t = " << t;
    max_jump_p = std::max(max_jump_p, (sp.position - sm.position).norm());
    max_jump_v = std::max(max_jump_v, (sp.velocity - sm.velocity).norm());
  }
  // Across the apex junction explicitly: left and right limits agree.
  const auto l = traj.evaluate(0.5 * T - 1e-9), r = traj.evaluate(0.5 * T + 1e-9);
  EXPECT_LT((l.position - r.position).norm(), 1e-7);
  EXPECT_LT((l.velocity - r.velocity).norm(), 1e-6);
  EXPECT_LT(max_jump_p, 1e-4);
  EXPECT_LT(max_jump_v, 1e-3);
}

TEST(SwingTrajectory, RejectsBadDuration) {
  const Eigen::Vector3d a = Eigen::Vector3d::Zero();
  EXPECT_THROW(SwingTrajectory(a, a, 0.1, 0.0), walk::Error);
  EXPECT_THROW(SwingTrajectory(a, a, 0.1, -1.0), walk::Error);
  try {
    SwingTrajectory(a, a, 0.1, -1.0);
  } catch (const walk::Error& e) {
    EXPECT_NE(std::string(e.what()).find("duration"), std::string::npos);
  }
}

}  // namespace
