// Foot placement: the formula term by term, and clamping to the reachable box.
#include <gtest/gtest.h>

#include <cmath>

#include <walk/core/error.hpp>
#include <walk/planners/foot_placement.hpp>

namespace {

using walk::FootPlacement;
using walk::FootPlacementState;

TEST(FootPlacement, StandingStillStepsUnderTheHip) {
  const FootPlacement fp;
  FootPlacementState s;
  s.com_position << 1.0, 2.0, 0.3;
  for (int leg = 0; leg < 4; ++leg) {
    const Eigen::Vector3d p = fp.footstep(leg, s, 0.1, 0.15);
    EXPECT_NEAR(p.x(), 1.0 + fp.config().hip_offsets(0, leg), 1e-12);
    EXPECT_NEAR(p.y(), 2.0 + fp.config().hip_offsets(1, leg), 1e-12);
    EXPECT_NEAR(p.z(), 0.0, 1e-12);
  }
}

TEST(FootPlacement, RaibertAndCapturePointTerms) {
  walk::FootPlacementConfig cfg;
  cfg.max_offset << 1.0, 1.0;  // no clamping here
  const FootPlacement fp(cfg);
  FootPlacementState s;
  s.com_velocity << 0.45, 0.1, 0.0;
  s.desired_velocity << 0.5, 0.0, 0.0;
  const double t_sw = 0.12, T_st = 0.15;
  const Eigen::Vector3d p = fp.footstep(1, s, t_sw, T_st);
  // Hand-written: hip moves with v_d during the remaining swing.
  const double k = std::sqrt(0.30 / 9.81);
  const double x = 0.19 + 0.5 * t_sw + 0.5 * T_st * 0.5 + k * (0.45 - 0.5);
  const double y = 0.114 + k * 0.1;
  EXPECT_NEAR(p.x(), x, 1e-12);
  EXPECT_NEAR(p.y(), y, 1e-12);
}

TEST(FootPlacement, YawRateTermAndRotatedHip) {
  walk::FootPlacementConfig cfg;
  cfg.max_offset << 1.0, 1.0;
  const FootPlacement fp(cfg);
  FootPlacementState s;
  s.com_velocity << 0.5, 0.0, 0.0;
  s.desired_velocity << 0.5, 0.0, 0.0;
  s.desired_yaw_rate = 1.0;
  const double t_sw = 0.1, T_st = 0.15;
  const Eigen::Vector3d p = fp.footstep(0, s, t_sw, T_st);
  const double k = std::sqrt(0.30 / 9.81);
  const double yaw = 0.1;  // psi + psidot t_sw
  const double hx = std::cos(yaw) * 0.19 + std::sin(yaw) * 0.114;
  const double hy = std::sin(yaw) * 0.19 - std::cos(yaw) * 0.114;
  // v x w = (v_y w, -v_x w) = (0, -0.5): the foot moves towards the outside of the turn.
  EXPECT_NEAR(p.x(), 0.05 + hx + 0.5 * T_st * 0.5, 1e-12);
  EXPECT_NEAR(p.y(), hy - 0.5 * k * 0.5, 1e-12);
}

TEST(FootPlacement, ClampsToReachableBoxInTheYawFrame) {
  const FootPlacement fp;  // max offset (0.15, 0.10)
  FootPlacementState s;
  s.yaw = 0.7;
  s.com_velocity << 3.0, -2.0, 0.0;  // huge velocity error
  const Eigen::Vector3d hip = fp.hipAtTouchdown(2, s, 0.0);
  const Eigen::Vector3d p = fp.footstep(2, s, 0.0, 0.15);
  const Eigen::Vector2d d = (p - hip).head<2>();
  const Eigen::Vector2d local(std::cos(0.7) * d.x() + std::sin(0.7) * d.y(),
                              -std::sin(0.7) * d.x() + std::cos(0.7) * d.y());
  EXPECT_LE(std::abs(local.x()), 0.15 + 1e-12);
  EXPECT_LE(std::abs(local.y()), 0.10 + 1e-12);
  // The unclamped step would be far outside, so at least one side sits on the boundary.
  EXPECT_TRUE(std::abs(std::abs(local.x()) - 0.15) < 1e-12 ||
              std::abs(std::abs(local.y()) - 0.10) < 1e-12);
}

TEST(FootPlacement, RejectsBadConfig) {
  walk::FootPlacementConfig cfg;
  cfg.com_height = 0.0;
  EXPECT_THROW(FootPlacement{cfg}, walk::Error);
}

}  // namespace
