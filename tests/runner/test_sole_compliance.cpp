// Sole compliance (runner/sole_compliance.hpp): a level sole with its CoP in the dead band
// stays put; on a rim the target turns at rate K e towards the hanging side, about the CoP
// (the point it rests on stays where it is to second order); on its face the target follows
// the measured tilt as a first-order lag of time constant follow_time, a tilt within
// follow_dead_band counting as level; the angles are clamped; nothing changes without a
// usable contact; swing() fades the lift-off offsets; soleCop is the point of zero tangential
// moment; strict config loading; settle() allocates nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "support/allocation_counter.hpp"
#include "support/config_text.hpp"
#include "support/error_of.hpp"
#include "walk/core/config/config_file.hpp"
#include "walk/core/config/config_node.hpp"
#include "walk/core/error.hpp"
#include "walk/runner/sole_compliance.hpp"

namespace walk::runner {
namespace {

constexpr double kLength = 0.19, kWidth = 0.095, kWeight = 400.0, kDt = 1e-3;
const Eigen::Vector2d kSize(kLength, kWidth);

Eigen::Isometry3d pose(const Eigen::Matrix3d& R, const Eigen::Vector3d& p) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R;
  T.translation() = p;
  return T;
}

Eigen::Matrix3d rotY(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).toRotationMatrix(); }
Eigen::Matrix3d rotX(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()).toRotationMatrix(); }
Eigen::Matrix3d rotZ(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix(); }

/// A foot in contact on `sole` carrying `force` (world) whose centre of pressure is the sole
/// point (cx, cy, 0): the wrench is given about that very point with zero moment, so the CoP
/// is its point by definition (independent of soleCop's formula).
StabilizerFoot footWithCop(const Eigen::Isometry3d& sole, const Eigen::Vector2d& cop,
                           double force = kWeight) {
  StabilizerFoot f;
  f.in_contact = true;
  f.sole = sole;
  f.wrench.point = sole * Eigen::Vector3d(cop.x(), cop.y(), 0.0);
  f.wrench.force = Eigen::Vector3d(0.0, 0.0, force);
  f.wrench.torque.setZero();
  return f;
}

// ---- 1. level sole, CoP in the dead band ----------------------------------------------------

TEST(SoleCompliance, LevelSoleWithCopInTheDeadBandStaysExactlyLevel) {
  SoleCompliance c;
  const Eigen::Isometry3d target = pose(rotZ(0.4), Eigen::Vector3d(0.3, -0.1, 0.02));
  // Inside the band (0.0475, 0.02375): a few CoPs, including near its corner.
  for (const Eigen::Vector2d cop : {Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(0.02, -0.01),
                                    Eigen::Vector2d(-0.047, 0.0237)}) {
    const StabilizerFoot foot = footWithCop(target, cop);
    for (int k = 0; k < 2000; ++k) c.settle(0, foot, target, kSize, target, kDt);
    EXPECT_EQ(c.offset(0), Eigen::Vector3d::Zero()) << cop.transpose();
    EXPECT_TRUE(c.apply(0, target).isApprox(target, 0.0));
  }
}

// ---- 2. the rim rule: sign and rate ---------------------------------------------------------

TEST(SoleCompliance, RimRuleTurnsTowardsTheHangingSideAtRateKTimesTheExcess) {
  const SoleComplianceConfig config;  // K 30, dead band 0.5
  const double band_x = 0.5 * config.dead_band * kLength;  // 0.0475
  const double band_y = 0.5 * config.dead_band * kWidth;   // 0.02375
  const Eigen::Isometry3d I = Eigen::Isometry3d::Identity();
  {  // Toe rim: the heel hangs and goes down.
    SoleCompliance c(config);
    c.settle(0, footWithCop(I, Eigen::Vector2d(0.09, 0.0)), I, kSize, I, kDt);
    EXPECT_NEAR(c.offset(0).y(), -kDt * config.gain * (0.09 - band_x), 1e-15);
    EXPECT_EQ(c.offset(0).x(), 0.0);
    const Eigen::Isometry3d t = c.apply(0, I);
    const Eigen::Vector3d heel(-0.5 * kLength, 0.0, 0.0), toe(0.5 * kLength, 0.0, 0.0);
    EXPECT_LT((t * heel).z(), (I * heel).z());  // the heel lowered ...
    EXPECT_LT((t * heel).z(), (t * toe).z());   // ... below the toe
  }
  {  // Heel rim: the toe hangs, theta_y grows (rate -K e_x with e_x < 0).
    SoleCompliance c(config);
    c.settle(0, footWithCop(I, Eigen::Vector2d(-0.09, 0.0)), I, kSize, I, kDt);
    EXPECT_NEAR(c.offset(0).y(), kDt * config.gain * (0.09 - band_x), 1e-15);
    EXPECT_EQ(c.offset(0).x(), 0.0);
    const Eigen::Isometry3d t = c.apply(0, I);
    EXPECT_LT((t * Eigen::Vector3d(0.5 * kLength, 0, 0)).z(), 0.0);  // the toe lowered
  }
  {  // Left side rim (+y): theta_x rate +K e_y, the right side (-y) goes down.
    SoleCompliance c(config);
    c.settle(1, footWithCop(I, Eigen::Vector2d(0.0, 0.045)), I, kSize, I, kDt);
    EXPECT_NEAR(c.offset(1).x(), kDt * config.gain * (0.045 - band_y), 1e-15);
    EXPECT_EQ(c.offset(1).y(), 0.0);
    EXPECT_EQ(c.offset(0), Eigen::Vector3d::Zero());  // the other foot untouched
    const Eigen::Isometry3d t = c.apply(1, I);
    EXPECT_LT((t * Eigen::Vector3d(0, -0.5 * kWidth, 0)).z(), 0.0);
    EXPECT_GT((t * Eigen::Vector3d(0, 0.5 * kWidth, 0)).z(), (t * Eigen::Vector3d(0, -0.5 * kWidth, 0)).z());
  }
  {  // Right side rim (-y): theta_x negative.
    SoleCompliance c(config);
    c.settle(0, footWithCop(I, Eigen::Vector2d(0.0, -0.045)), I, kSize, I, kDt);
    EXPECT_NEAR(c.offset(0).x(), -kDt * config.gain * (0.045 - band_y), 1e-15);
    EXPECT_EQ(c.offset(0).y(), 0.0);
  }
  {  // The rate scales with K and dt: twice the gain, twice the step, four times the change.
    SoleComplianceConfig fast = config;
    fast.gain = 2.0 * config.gain;
    SoleCompliance c(fast);
    c.settle(0, footWithCop(I, Eigen::Vector2d(0.09, 0.0)), I, kSize, I, 2.0 * kDt);
    EXPECT_NEAR(c.offset(0).y(), -4.0 * kDt * config.gain * (0.09 - band_x), 1e-15);
  }
}

// ---- 3. rotation about the CoP --------------------------------------------------------------

TEST(SoleCompliance, RimTurnKeepsTheCopPointInPlaceToSecondOrder) {
  SoleCompliance c;
  // A yawed, displaced target (its z axis vertical, so dz is along the sole normal).
  const Eigen::Isometry3d target = pose(rotZ(0.7), Eigen::Vector3d(0.25, 0.1, -0.01));
  const Eigen::Vector2d cop(0.09, 0.04);  // the toe-left corner region: both rims
  const StabilizerFoot foot = footWithCop(target, cop);
  for (int k = 0; k < 2; ++k) c.settle(1, foot, target, kSize, target, kDt);
  const Eigen::Vector3d o = c.offset(1);
  ASSERT_LT(o.y(), -1e-3);  // angles of order 1e-3 (both rules taken)
  ASSERT_GT(o.x(), 5e-4);
  const Eigen::Isometry3d t = c.apply(1, target);
  const Eigen::Vector3d p(cop.x(), cop.y(), 0.0);
  // The point the sole rests on: displaced by O(|c| theta^2) only.
  const double theta2 = o.x() * o.x() + o.y() * o.y();
  const double moved = ((t * p) - (target * p)).norm();
  EXPECT_LT(moved, p.norm() * theta2);
  EXPECT_LT(moved, 1e-6);
  // The sole origin: lifted (or lowered) by the first-order dz = c_x theta_y - c_y theta_x.
  const double dz = cop.x() * o.y() - cop.y() * o.x();
  EXPECT_NEAR(o.z(), dz, 1e-15);
  EXPECT_NEAR(t.translation().z() - target.translation().z(), dz, 1e-15);
  EXPECT_LT(std::abs(dz), 1e-3);
  EXPECT_GT(std::abs(dz), 1e-4);  // a first-order move, much larger than the CoP's
  EXPECT_EQ(t.translation().head<2>(), target.translation().head<2>());
  // Without the dz term, the CoP point would have moved by |dz|: the compensation is real.
  Eigen::Isometry3d no_dz = t;
  no_dz.translation().z() -= o.z();
  EXPECT_GT(((no_dz * p) - (target * p)).norm(), 0.5 * std::abs(dz));
}

// ---- 4. the follow rule ---------------------------------------------------------------------

TEST(SoleCompliance, FollowRuleIsAFirstOrderLagWithTheFollowTime) {
  const SoleComplianceConfig config;  // follow_time 0.2 s, follow_dead_band 0.01
  SoleCompliance c(config);
  const Eigen::Isometry3d target = pose(rotZ(-0.3), Eigen::Vector3d(0.1, -0.1, 0.0));
  const double tilt = 0.05;
  // The estimated sole tilted about its target's y axis, the CoP at the sole centre.
  const Eigen::Isometry3d sole = pose(target.linear() * rotY(tilt), target.translation());
  const StabilizerFoot foot = footWithCop(sole, Eigen::Vector2d::Zero());
  const int n = static_cast<int>(std::lround(config.follow_time / kDt));  // 200 ticks = T
  for (int k = 0; k < n; ++k) c.settle(0, foot, sole, kSize, target, kDt);
  // Explicit Euler: theta_n = tilt (1 - (1 - h)^n), h = dt / T, n h = 1; |(1 - h)^n - e^-1|
  // <= e^-1 n h^2 (n h = 1, h = 0.005), so within tilt n h^2 of tilt (1 - e^-1).
  const double h = kDt / config.follow_time;
  EXPECT_NEAR(c.offset(0).y(), tilt * (1.0 - std::exp(-1.0)), tilt * n * h * h);
  EXPECT_EQ(c.offset(0).x(), 0.0);
  EXPECT_EQ(c.offset(0).z(), 0.0);  // turned about the CoP at the sole origin
  // After another 9 T it has reached the tilt (e^-10 of it left).
  for (int k = 0; k < 9 * n; ++k) c.settle(0, foot, sole, kSize, target, kDt);
  EXPECT_NEAR(c.offset(0).y(), tilt, 1e-5);
  // The target with its offsets is the sole's measured orientation.
  EXPECT_TRUE(c.apply(0, target).linear().isApprox(sole.linear(), 1e-4));

  // A tilt of 0.005 rad (inside the 0.01 dead band) is level ground: the offset returns to 0,
  // not to 0.005.
  const double theta0 = c.offset(0).y();
  const Eigen::Isometry3d nearly_level = pose(target.linear() * rotY(0.005), target.translation());
  const StabilizerFoot foot2 = footWithCop(nearly_level, Eigen::Vector2d::Zero());
  for (int k = 0; k < n; ++k) c.settle(0, foot2, nearly_level, kSize, target, kDt);
  EXPECT_NEAR(c.offset(0).y(), theta0 * std::exp(-1.0), theta0 * n * h * h);
  for (int k = 0; k < 9 * n; ++k) c.settle(0, foot2, nearly_level, kSize, target, kDt);
  EXPECT_LT(std::abs(c.offset(0).y()), 1e-5);
}

TEST(SoleCompliance, FollowRuleTakesPitchAndRollInTheOrderApplyUses) {
  SoleCompliance c;
  const Eigen::Isometry3d target = pose(rotZ(1.1), Eigen::Vector3d(0.0, 0.1, 0.0));
  // The sole tilted by R_y(0.04) R_x(-0.03) relative to its target (apply's order).
  const Eigen::Isometry3d sole = pose(target.linear() * rotY(0.04) * rotX(-0.03), target.translation());
  const StabilizerFoot foot = footWithCop(sole, Eigen::Vector2d::Zero());
  for (int k = 0; k < 2000; ++k) c.settle(1, foot, sole, kSize, target, kDt);  // 10 T
  EXPECT_NEAR(c.offset(1).y(), 0.04, 1e-5);
  EXPECT_NEAR(c.offset(1).x(), -0.03, 1e-5);
  EXPECT_TRUE(c.apply(1, target).linear().isApprox(sole.linear(), 1e-4));
}

// ---- 5. max_rotation ------------------------------------------------------------------------

TEST(SoleCompliance, MaxRotationClampsTheAngles) {
  SoleComplianceConfig config;
  config.max_rotation = 0.01;
  const Eigen::Isometry3d I = Eigen::Isometry3d::Identity();
  {  // A rim corner held for 2 s (unclamped: 30 * 0.0425 * 2 = 2.6 rad).
    SoleCompliance c(config);
    const Eigen::Vector2d cop(0.09, -0.045);
    for (int k = 0; k < 2000; ++k) c.settle(0, footWithCop(I, cop), I, kSize, I, kDt);
    EXPECT_DOUBLE_EQ(c.offset(0).y(), -0.01);
    EXPECT_DOUBLE_EQ(c.offset(0).x(), -0.01);
    // Only the increments actually taken moved the origin: dz of the clamped angles.
    EXPECT_NEAR(c.offset(0).z(), cop.x() * -0.01 - cop.y() * -0.01, 1e-12);
  }
  {  // The follow rule with a tilt beyond the clamp.
    SoleCompliance c(config);
    const Eigen::Isometry3d sole = pose(rotY(-0.05) * rotX(0.05), Eigen::Vector3d::Zero());
    for (int k = 0; k < 2000; ++k) c.settle(0, footWithCop(sole, {0, 0}), sole, kSize, I, kDt);
    EXPECT_DOUBLE_EQ(c.offset(0).y(), -0.01);
    EXPECT_DOUBLE_EQ(c.offset(0).x(), 0.01);
  }
}

// ---- 6. no usable contact: no change --------------------------------------------------------

TEST(SoleCompliance, NoChangeWithoutForceContactOrAFiniteWrench) {
  const SoleComplianceConfig config;  // min_force 40 N
  const Eigen::Isometry3d I = Eigen::Isometry3d::Identity();
  SoleCompliance c(config);
  // A non-zero starting offset, so that "unchanged" differs from "reset".
  for (int k = 0; k < 5; ++k) c.settle(0, footWithCop(I, {0.09, 0.04}), I, kSize, I, kDt);
  const Eigen::Vector3d before = c.offset(0);
  ASSERT_NE(before.x(), 0.0);
  ASSERT_NE(before.y(), 0.0);
  const Eigen::Vector2d rim(0.09, 0.04);
  const Eigen::Isometry3d tilted = pose(rotY(0.05), Eigen::Vector3d::Zero());
  const double nan = std::numeric_limits<double>::quiet_NaN();

  auto expectUnchanged = [&](const StabilizerFoot& f, const Eigen::Isometry3d& sole,
                             const Eigen::Isometry3d& target, const char* what) {
    for (int k = 0; k < 100; ++k) c.settle(0, f, sole, kSize, target, kDt);
    EXPECT_EQ(c.offset(0), before) << what;
  };
  expectUnchanged(footWithCop(I, rim, 30.0), I, I, "below min_force (rim)");
  expectUnchanged(footWithCop(tilted, {0, 0}, 30.0), tilted, I, "below min_force (follow)");
  expectUnchanged(footWithCop(I, rim, -kWeight), I, I, "pulling force");
  StabilizerFoot off = footWithCop(I, rim);
  off.in_contact = false;
  expectUnchanged(off, I, I, "not in contact");
  StabilizerFoot f = footWithCop(I, rim);
  f.wrench.torque.x() = nan;
  expectUnchanged(f, I, I, "NaN torque");
  f = footWithCop(I, rim);
  f.wrench.force.z() = nan;
  expectUnchanged(f, I, I, "NaN normal force");
  f = footWithCop(I, rim);
  f.wrench.force.x() = nan;
  expectUnchanged(f, I, I, "NaN tangential force");
  f = footWithCop(I, rim);
  f.wrench.point.y() = nan;
  expectUnchanged(f, I, I, "NaN point");
  f = footWithCop(I, {0, 0});
  f.wrench.torque.y() = std::numeric_limits<double>::infinity();
  expectUnchanged(f, I, I, "infinite torque");
  Eigen::Isometry3d bad = I;
  bad.linear()(0, 0) = nan;
  expectUnchanged(footWithCop(I, {0, 0}), bad, I, "NaN sole pose");
  expectUnchanged(footWithCop(tilted, {0, 0}), tilted, bad, "NaN target");
  // A usable contact moves it again.
  c.settle(0, footWithCop(I, rim), I, kSize, I, kDt);
  EXPECT_NE(c.offset(0), before);
}

// ---- 7. lift-off and swing ------------------------------------------------------------------

TEST(SoleCompliance, SwingFadesTheLiftOffOffsets) {
  SoleCompliance c;
  const Eigen::Isometry3d I = Eigen::Isometry3d::Identity();
  for (int k = 0; k < 10; ++k) c.settle(0, footWithCop(I, {-0.09, 0.04}), I, kSize, I, kDt);
  for (int k = 0; k < 10; ++k) c.settle(1, footWithCop(I, {0.09, -0.04}), I, kSize, I, kDt);
  const Eigen::Vector3d lift = c.offset(0), other = c.offset(1);
  ASSERT_GT(lift.cwiseAbs().minCoeff(), 0.0);
  c.liftOff(0);
  c.swing(0, 0.5);
  EXPECT_TRUE(c.offset(0).isApprox(0.5 * lift, 1e-15));
  c.swing(0, 0.5);  // from the lift-off offsets, not compounding
  EXPECT_TRUE(c.offset(0).isApprox(0.5 * lift, 1e-15));
  c.swing(0, 1.0);
  EXPECT_EQ(c.offset(0), lift);
  c.swing(0, 0.0);
  EXPECT_EQ(c.offset(0), Eigen::Vector3d::Zero());
  c.swing(0, 1.7);  // clamped to 1
  EXPECT_EQ(c.offset(0), lift);
  c.swing(0, -0.3);  // clamped to 0
  EXPECT_EQ(c.offset(0), Eigen::Vector3d::Zero());
  EXPECT_EQ(c.offset(1), other);  // the other foot untouched
  EXPECT_EQ(c.apply(0, I).translation().z(), 0.0);
  EXPECT_TRUE(c.apply(0, I).linear().isApprox(Eigen::Matrix3d::Identity(), 0.0));
  // reset() clears both the offsets and the lift-off offsets.
  c.swing(0, 1.0);
  c.reset();
  EXPECT_EQ(c.offset(1), Eigen::Vector3d::Zero());
  c.swing(0, 1.0);
  EXPECT_EQ(c.offset(0), Eigen::Vector3d::Zero());
}

// ---- 8. soleCop -----------------------------------------------------------------------------

TEST(SoleCompliance, SoleCopIsThePointOfZeroTangentialMoment) {
  // A tilted, yawed, displaced sole; the ground force at the sole point c (tangential part
  // too), plus a pure moment about the sole normal; the moment given about an arbitrary point.
  const Eigen::Isometry3d sole =
      pose(rotZ(0.6) * rotY(0.1) * rotX(-0.07), Eigen::Vector3d(0.3, -0.12, 0.05));
  const Eigen::Vector2d c(0.031, -0.017);
  const Eigen::Vector3d cw = sole * Eigen::Vector3d(c.x(), c.y(), 0.0);
  const Eigen::Vector3d n = sole.linear().col(2);
  StabilizerFoot f;
  f.in_contact = true;
  f.wrench.force = Eigen::Vector3d(12.0, -30.0, 350.0);
  const Eigen::Vector3d moment_at_c = 1.5 * n;  // the yaw moment of friction
  for (const Eigen::Vector3d point : {Eigen::Vector3d(0.3, -0.12, 0.05), Eigen::Vector3d(0.0, 0.0, 0.0),
                                      Eigen::Vector3d(0.3, -0.12, 0.15), Eigen::Vector3d(-1.0, 2.0, 0.7)}) {
    f.wrench.point = point;
    // The moment about `point` of the force at c and the moment at c.
    f.wrench.torque = moment_at_c + (cw - point).cross(f.wrench.force);
    const Eigen::Vector2d cop = soleCop(f, sole);
    EXPECT_NEAR(cop.x(), c.x(), 1e-12) << point.transpose();
    EXPECT_NEAR(cop.y(), c.y(), 1e-12) << point.transpose();
  }
  // The classical closed form on a level sole at the origin: moment (tx, ty) about the sole
  // origin, normal force fz: CoP (-ty / fz, tx / fz).
  StabilizerFoot g;
  g.wrench.force = Eigen::Vector3d(0, 0, 200.0);
  g.wrench.torque = Eigen::Vector3d(200.0 * -0.01, -200.0 * 0.02, 0.0);
  const Eigen::Vector2d cop = soleCop(g, Eigen::Isometry3d::Identity());
  EXPECT_NEAR(cop.x(), 0.02, 1e-15);
  EXPECT_NEAR(cop.y(), -0.01, 1e-15);
  // No positive normal force (in the sole frame): NaN.
  f.wrench.force = Eigen::Vector3d::Zero();
  f.wrench.torque = Eigen::Vector3d(1.0, 1.0, 0.0);
  EXPECT_TRUE(soleCop(f, sole).array().isNaN().all());
  f.wrench.force = -350.0 * n;
  EXPECT_TRUE(soleCop(f, sole).array().isNaN().all());
  f.wrench.force = Eigen::Vector3d(100.0, -20.0, 0.0);  // purely tangential on a level sole
  EXPECT_TRUE(soleCop(f, Eigen::Isometry3d::Identity()).array().isNaN().all());
}

// ---- 9. configuration -----------------------------------------------------------------------

SoleComplianceConfig loadText(const std::string& yaml) {
  return walk::test::loadConfigText<SoleComplianceConfig>(yaml, "sole_compliance.yaml");
}

TEST(SoleCompliance, ConfigLoadsEveryKeyStrictly) {
  const SoleComplianceConfig c = loadText(
      "enabled: false\ngain: 12.5\ndead_band: 0.3\nfollow_time: 0.05\nfollow_dead_band: 0.002\n"
      "max_rotation: 0.1\nmin_force: 80\n");
  EXPECT_FALSE(c.enabled);
  EXPECT_EQ(c.gain, 12.5);
  EXPECT_EQ(c.dead_band, 0.3);
  EXPECT_EQ(c.follow_time, 0.05);
  EXPECT_EQ(c.follow_dead_band, 0.002);
  EXPECT_EQ(c.max_rotation, 0.1);
  EXPECT_EQ(c.min_force, 80.0);
  // Every key optional: an empty map keeps the defaults.
  const SoleComplianceConfig d = loadText("{}");
  const SoleComplianceConfig defaults;
  EXPECT_EQ(d.enabled, defaults.enabled);
  EXPECT_EQ(d.gain, defaults.gain);
  EXPECT_EQ(d.dead_band, defaults.dead_band);
  EXPECT_EQ(d.follow_time, defaults.follow_time);
  EXPECT_EQ(d.follow_dead_band, defaults.follow_dead_band);
  EXPECT_EQ(d.max_rotation, defaults.max_rotation);
  EXPECT_EQ(d.min_force, defaults.min_force);
  // A loaded config builds a working compliance: its gain is the one that acts.
  SoleCompliance sc(c);
  const Eigen::Isometry3d I = Eigen::Isometry3d::Identity();
  sc.settle(0, footWithCop(I, {0.09, 0.0}), I, kSize, I, kDt);
  EXPECT_NEAR(sc.offset(0).y(), -kDt * 12.5 * (0.09 - 0.5 * 0.3 * kLength), 1e-15);

  // An unknown key is rejected when the node is finished, naming it.
  const std::string unknown = walk::test::errorOf([] { loadText("gain: 3\ngian: 4\n"); });
  EXPECT_CONTAINS(unknown, "gian");
  // Out-of-range values name their key.
  EXPECT_CONTAINS(walk::test::errorOf([] { loadText("dead_band: 1.5\n"); }), "dead_band");
  EXPECT_CONTAINS(walk::test::errorOf([] { loadText("follow_time: 0\n"); }), "follow_time");
  EXPECT_CONTAINS(walk::test::errorOf([] { loadText("gain: -1\n"); }), "gain");
  EXPECT_CONTAINS(walk::test::errorOf([] { loadText("max_rotation: 0\n"); }), "max_rotation");
  EXPECT_CONTAINS(walk::test::errorOf([] { loadText("min_force: 0\n"); }), "min_force");
  EXPECT_CONTAINS(walk::test::errorOf([] { loadText("follow_dead_band: -0.01\n"); }),
                  "follow_dead_band");
  EXPECT_CONTAINS(walk::test::errorOf([] { loadText("gain: .nan\n"); }), "gain");
  EXPECT_CONTAINS(walk::test::errorOf([] { loadText("enabled: 3\n"); }), "enabled");
}

TEST(SoleCompliance, ConstructorRejectsABadConfig) {
  EXPECT_NO_THROW(SoleCompliance{SoleComplianceConfig{}});
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto bad = [](auto set) {
    SoleComplianceConfig config;
    set(config);
    return config;
  };
  for (const SoleComplianceConfig& config :
       {bad([](auto& c) { c.dead_band = 1.5; }), bad([](auto& c) { c.dead_band = -0.1; }),
        bad([](auto& c) { c.follow_time = 0.0; }), bad([](auto& c) { c.gain = -1.0; }),
        bad([&](auto& c) { c.gain = nan; }), bad([](auto& c) { c.max_rotation = 0.0; }),
        bad([](auto& c) { c.min_force = 0.0; }), bad([](auto& c) { c.follow_dead_band = -1e-3; }),
        bad([&](auto& c) { c.follow_time = nan; })}) {
    EXPECT_THROW(SoleCompliance{config}, walk::Error);
  }
  // The edges of the ranges are accepted.
  EXPECT_NO_THROW(SoleCompliance{bad([](auto& c) { c.dead_band = 0.0; })});
  EXPECT_NO_THROW(SoleCompliance{bad([](auto& c) { c.dead_band = 1.0; })});
  EXPECT_NO_THROW(SoleCompliance{bad([](auto& c) { c.gain = 0.0; })});
}

// ---- 10. allocation-free --------------------------------------------------------------------

TEST(SoleCompliance, SettleSwingAndApplyAllocateNothing) {
  SoleCompliance c;
  const Eigen::Isometry3d I = Eigen::Isometry3d::Identity();
  const Eigen::Isometry3d tilted = pose(rotY(0.05), Eigen::Vector3d::Zero());
  const StabilizerFoot rim = footWithCop(I, {0.09, 0.04});
  const StabilizerFoot face = footWithCop(tilted, {0.0, 0.0});
  StabilizerFoot nan_foot = rim;
  nan_foot.wrench.torque.x() = std::nan("");
  double sink = 0.0;
  {
    walk::test::AllocationCounter counter;
    for (int k = 0; k < 100; ++k) {
      c.settle(0, rim, I, kSize, I, kDt);
      c.settle(1, face, tilted, kSize, I, kDt);
      c.settle(1, nan_foot, I, kSize, I, kDt);
      sink += c.apply(0, I).translation().z() + soleCop(rim, I).x();
    }
    c.liftOff(0);
    c.swing(0, 0.5);
    EXPECT_EQ(counter.count(), 0);
  }
  EXPECT_TRUE(std::isfinite(sink));
}

}  // namespace
}  // namespace walk::runner
