// ZMP tracking (runner/zmp_tracking.hpp): how a position-controlled walker realises the desired
// ZMP p_d of a ZMP-command stabilizer. Tested here:
// - the closed-loop property of the header: Choi's admittance about p_d, with the DCM feedback
//   p_d = p_ref + (1 + k / w)(xi - xi_ref), on the LIPM with an ideal position tracker, gives the
//   CoM error e = x - x_ref the second-order ODE
//     (K_P / w^2) edd + (1 + K_P (1 + k / w) / w) ed + (K_X + K_P k / w) e = 0;
//   the discrete loop (DcmFeedback -> ZmpTracking -> robot, the ZMP of the same period solved
//   implicitly as in test_zmp_admittance.cpp) is compared with an RK4 integration of that ODE,
//   its deviation must shrink with dt (first order), and a larger DCM gain k must lower the
//   error where the ODE says it does;
// - the feed-forward: with no error, the target follows a moving consistent reference;
// - p_d (not the pattern's ZMP) is the ZMP the admittance regulates to;
// - the `lipm` type is LipmComTarget;
// - failures (non-finite estimate, no measured ZMP) return false with a reason and leave the
//   target and the admittance state untouched;
// - Choi's condition checked at construction (errors prefixed with the key), strict YAML
//   loading, and no allocation in comTarget().
#include "support/allocation_counter.hpp"
#include "support/config_text.hpp"
#include "support/error_of.hpp"
#include "support/rk4.hpp"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "stabilizers/lipm_plant.hpp"
#include "walk/core/config/config_file.hpp"
#include "walk/core/config/config_node.hpp"
#include "walk/core/contact/support_polygon.hpp"
#include "walk/core/error.hpp"
#include "walk/runner/position_stabilizer.hpp"
#include "walk/runner/zmp_tracking.hpp"
#include "walk/stabilizers/dcm_feedback.hpp"

namespace walk::runner {
namespace {

using test::LipmParams;

constexpr const char* kKey = "controller.config.zmp_tracking";

// ---- 1. Closed loop against the derived ODE ----------------------------------------------------

// The CoM error of the discrete loop, e_k = x(k dt) - x_ref, k = 0 .. n.
struct ClosedLoopRun {
  std::vector<Eigen::Vector2d> error;
  double worst_residual = 0.0;  ///< |p used - p of the LIPM| over the run [m]
  bool clamped = false;         ///< DcmFeedback ever clamped p_d (must not: a linear loop)
  bool ok = true;               ///< every update succeeded
};

// Stance reference at the origin (x_ref = xd_ref = p_ref = xi_ref = 0), CoM offset e0 at rest.
// Each period: DcmFeedback (k_p = k, k_i = 0) gives p_d from the estimate (x, xd); ZmpTracking
// gives x_d; the robot tracks it exactly (x <- x_d, xd <- (x_d - x) / dt) and its soles carry
// the LIPM's ZMP p = x - xdd / w^2 with xdd = (xd_next - xd) / dt, the change of velocity
// within the period. That ZMP depends on the target of the same period, so it is solved for:
// x_d is affine in the measured ZMP, and a probe ZmpTracking restarted at the current CoM (the
// admittance starts x_d at the estimate, which here equals the real tracker's x_d) gives the
// intercept and slope per axis. DcmFeedback's law does not read the measured ZMP.
ClosedLoopRun runClosedLoop(const ZmpTrackingConfig& config, double k, double dt, double t_end,
                            const Eigen::Vector2d& e0) {
  const LipmParams m;
  const double w = m.omega();
  const double weight = m.mass * m.gravity;
  DcmFeedbackConfig dcm_config;
  dcm_config.com_height = m.com_height;
  dcm_config.gravity = m.gravity;
  dcm_config.control_period = dt;
  dcm_config.k_p = k;
  dcm_config.k_i = 0.0;
  DcmFeedback dcm(dcm_config);
  ZmpTracking tracking(config, 0.02, m.com_height, m.gravity, dt, kKey);
  ZmpTracking probe(config, 0.02, m.com_height, m.gravity, dt, kKey);
  SupportPolygon polygon;
  test::squarePolygon(polygon, Eigen::Vector2d::Zero(), 1.0);  // never reached

  Eigen::Vector2d x = e0, v = Eigen::Vector2d::Zero();
  tracking.reset(x);
  StabilizerInput in;
  in.reference = test::standingReference(Eigen::Vector2d::Zero(), m.com_height);
  in.support_polygon = &polygon;
  StabilizerOutput dcm_out;
  ClosedLoopRun run;
  const int n = static_cast<int>(std::lround(t_end / dt));
  run.error.reserve(static_cast<std::size_t>(n) + 1);
  run.error.push_back(x);
  const double c = 1.0 / (dt * w * w);
  for (int i = 0; i < n; ++i) {
    in.estimate.com_position = Eigen::Vector3d(x.x(), x.y(), m.com_height);
    in.estimate.com_velocity = Eigen::Vector3d(v.x(), v.y(), 0.0);
    test::setSingleFoot(in, Eigen::Vector2d::Zero(), weight);  // not read by the DCM law
    if (dcm.update(in, dcm_out) != StabilizerStatus::Ok) run.ok = false;
    run.clamped = run.clamped || dcm_out.zmp_clamped;
    auto target = [&](ZmpTracking& t, const Eigen::Vector2d& p) {
      test::setSingleFoot(in, p, weight);
      Eigen::Vector3d com = Eigen::Vector3d::Zero();
      StabilizerFailure failure = StabilizerFailure::None;
      if (!t.comTarget(in, dcm_out, x, v, w, m.com_height, dt, com, failure)) run.ok = false;
      return Eigen::Vector2d(com.head<2>());
    };
    probe.reset(x);
    const Eigen::Vector2d a = target(probe, Eigen::Vector2d::Zero());
    probe.reset(x);
    const Eigen::Vector2d b = target(probe, Eigen::Vector2d::Ones()) - a;
    // p = x - c ((x_d(p) - x) / dt - v), x_d(p) = a + b p, solved per axis.
    Eigen::Vector2d p;
    for (int j = 0; j < 2; ++j) {
      p(j) = (x(j) - c * ((a(j) - x(j)) / dt - v(j))) / (1.0 + c * b(j) / dt);
    }
    const Eigen::Vector2d next = target(tracking, p);
    const Eigen::Vector2d v_next = (next - x) / dt;
    run.worst_residual = std::max(run.worst_residual, (p - (x - c * (v_next - v))).norm());
    x = next;
    v = v_next;
    run.error.push_back(x);
  }
  return run;
}

// The header's ODE for a unit initial error at rest, e(0) = 1, ed(0) = 0, by RK4 at dt / 20,
// sampled every dt: u_k = e(k dt), k = 0 .. n.
std::vector<double> odeSolution(double k_x, double k_p, double k, double w, double dt, int n) {
  const double a = k_p / (w * w);
  const double damping = 1.0 + k_p * (1.0 + k / w) / w;
  const double stiffness = k_x + k_p * k / w;
  auto f = [&](const Eigen::Vector2d& y, double) {
    return Eigen::Vector2d(y(1), -(damping * y(1) + stiffness * y(0)) / a);
  };
  const int sub = 20;
  Eigen::Vector2d y(1.0, 0.0);
  std::vector<double> u;
  u.reserve(static_cast<std::size_t>(n) + 1);
  u.push_back(y(0));
  for (int i = 0; i < n; ++i) {
    y = walk::test::rk4(f, y, i * dt, dt, sub);
    u.push_back(y(0));
  }
  return u;
}

// max_k |e_k - e0 u_k| / |e0| per axis, the larger of the two.
double deviation(const ClosedLoopRun& run, const std::vector<double>& u,
                 const Eigen::Vector2d& e0) {
  double worst = 0.0;
  for (std::size_t i = 0; i < run.error.size(); ++i) {
    for (int j = 0; j < 2; ++j) {
      worst = std::max(worst, std::abs(run.error[i](j) - e0(j) * u[i]) / std::abs(e0(j)));
    }
  }
  return worst;
}

// The largest |e| from time t on (the envelope: e oscillates and crosses zero).
double envelopeFrom(const std::vector<Eigen::Vector2d>& e, double t, double dt) {
  double worst = 0.0;
  for (std::size_t i = static_cast<std::size_t>(std::lround(t / dt)); i < e.size(); ++i) {
    worst = std::max(worst, e[i].norm());
  }
  return worst;
}

// The roots of the ODE's characteristic polynomial (K_P / w^2) s^2 + (1 + K_P (1 + k / w) / w) s
// + (K_X + K_P k / w).
std::pair<std::complex<double>, std::complex<double>> odePoles(double k_x, double k_p, double k,
                                                               double w) {
  const double a = k_p / (w * w);
  const double b = 1.0 + k_p * (1.0 + k / w) / w;
  const double c = k_x + k_p * k / w;
  const std::complex<double> root = std::sqrt(std::complex<double>(b * b - 4.0 * a * c));
  return {(-b + root) / (2.0 * a), (-b - root) / (2.0 * a)};
}

// Discretisation tolerance of the loop against the ODE, relative to e0: the loop differs from
// the ODE at first order in dt (the estimated velocity is a backward difference, the
// acceleration in the LIPM's ZMP a forward one, the target an explicit Euler step), so e(t)
// deviates by O(|s| dt) of e0, |s| the largest pole magnitude (8.7 1/s for the default gains and
// k = 3: 0.9 % at 1 ms). The bound is |s| dt; the first test also checks that halving dt halves
// the deviation, which an error in the ODE's coefficients would not do.
double discretisationTolerance(double k_x, double k_p, double k, double w, double dt) {
  const auto [s1, s2] = odePoles(k_x, k_p, k, w);
  return std::max(std::abs(s1), std::abs(s2)) * dt;
}

TEST(ZmpTracking, ClosedLoopWithDcmFeedbackFollowsTheDerivedOde) {
  const LipmParams m;
  const double w = m.omega();
  const ZmpTrackingConfig config;  // admittance, K_X 8, K_P 1.5 1/s
  const Eigen::Vector2d e0(0.01, -0.006);
  const double t_end = 2.0, k = 3.0;
  const auto [s1, s2] = odePoles(config.k_x, config.k_p, k, w);
  const double decay = -std::max(s1.real(), s2.real());  // 7.3 1/s
  ASSERT_GT(decay, 0.0);
  double last_deviation = 0.0;
  for (const double dt : {1e-3, 5e-4}) {
    const ClosedLoopRun run = runClosedLoop(config, k, dt, t_end, e0);
    ASSERT_TRUE(run.ok);
    ASSERT_FALSE(run.clamped);
    // The robot's ZMP is the LIPM's (the implicit solve is exact up to rounding).
    EXPECT_LT(run.worst_residual, 1e-9);
    const int n = static_cast<int>(run.error.size()) - 1;
    const std::vector<double> u = odeSolution(config.k_x, config.k_p, k, w, dt, n);
    const double dev = deviation(run, u, e0);
    EXPECT_LT(dev, discretisationTolerance(config.k_x, config.k_p, k, w, dt)) << "dt " << dt;
    if (last_deviation > 0.0) {  // first order in dt
      EXPECT_GT(last_deviation / dev, 1.7) << last_deviation << " -> " << dev;
      EXPECT_LT(last_deviation / dev, 2.3) << last_deviation << " -> " << dev;
    }
    last_deviation = dev;
    // e decays at the poles' rate: from 1.5 s on, |e| <= 2 e^{-decay 1.5} |e0| (1e-5 |e0|; the
    // factor 2 covers the oscillation's amplitude, 1.9 here).
    EXPECT_LT(envelopeFrom(run.error, 1.5, dt), 2.0 * std::exp(-decay * 1.5) * e0.norm());
  }
}

TEST(ZmpTracking, LargerDcmGainLowersTheErrorAsTheOdePredicts) {
  // Underdamped, the ODE's poles have Re s = -(w^2 / (2 K_P)) (1 + K_P (1 + k / w) / w): k = 0.5
  // gives -6.1 1/s, k = 3 gives -7.3 1/s. The two responses oscillate at different frequencies,
  // so the error is compared where the ODE separates them (|e(0.6 s)|, 5x apart) and by the
  // phase-insensitive tail integral of |e| from 0.5 s (3.5x apart); the loop must agree.
  // (Not at every instant, by the ODE itself: at 0.3 s the k = 3 error is the larger, 0.19 vs
  // 0.17 of e0; and past critical damping, k = 7.45 here, the slow pole moves back towards zero:
  // -8.0 1/s at k = 8, -4.2 1/s at k = 50.)
  const LipmParams m;
  const double w = m.omega();
  const ZmpTrackingConfig config;
  const Eigen::Vector2d e0(0.01, 0.0);
  const double dt = 1e-3, t_end = 1.5, t_check = 0.6, t_tail = 0.5;
  const double gains[2] = {0.5, 3.0};
  double measured[2], predicted[2], measured_tail[2], predicted_tail[2];
  for (int g = 0; g < 2; ++g) {
    const double k = gains[g];
    const ClosedLoopRun run = runClosedLoop(config, k, dt, t_end, e0);
    ASSERT_TRUE(run.ok);
    ASSERT_FALSE(run.clamped);
    const std::vector<double> u =
        odeSolution(config.k_x, config.k_p, k, w, dt, static_cast<int>(run.error.size()) - 1);
    EXPECT_LT(deviation(run, u, e0), discretisationTolerance(config.k_x, config.k_p, k, w, dt))
        << "k " << k;
    const auto i = static_cast<std::size_t>(std::lround(t_check / dt));
    measured[g] = std::abs(run.error[i].x());
    predicted[g] = std::abs(e0.x() * u[i]);
    measured_tail[g] = predicted_tail[g] = 0.0;
    for (std::size_t j = static_cast<std::size_t>(std::lround(t_tail / dt)); j < u.size(); ++j) {
      measured_tail[g] += dt * std::abs(run.error[j].x());
      predicted_tail[g] += dt * std::abs(e0.x() * u[j]);
    }
  }
  EXPECT_LT(predicted[1], 0.5 * predicted[0]) << predicted[0] << " " << predicted[1];
  EXPECT_LT(measured[1], 0.5 * measured[0]) << measured[0] << " " << measured[1];
  EXPECT_LT(predicted_tail[1], 0.5 * predicted_tail[0]);
  EXPECT_LT(measured_tail[1], 0.5 * measured_tail[0]);
  for (int g = 0; g < 2; ++g) {
    const double tol = discretisationTolerance(config.k_x, config.k_p, gains[g], w, dt);
    EXPECT_NEAR(measured[g], predicted[g], tol * e0.norm()) << "k " << gains[g];
    EXPECT_NEAR(measured_tail[g], predicted_tail[g], tol * e0.norm() * (t_end - t_tail));
  }
}

// ---- 2. Feed-forward and the ZMP the admittance regulates to --------------------------------

TEST(ZmpTracking, TargetMovesWithAMovingReferenceWhenThereIsNoError) {
  const LipmParams m;
  const double w = m.omega(), dt = 1e-3;
  const double weight = m.mass * m.gravity;
  DcmFeedbackConfig dcm_config;
  dcm_config.com_height = m.com_height;
  DcmFeedback dcm(dcm_config);
  ZmpTracking tracking(ZmpTrackingConfig{}, 0.02, m.com_height, m.gravity, dt, kKey);
  SupportPolygon polygon;
  test::squarePolygon(polygon, Eigen::Vector2d::Zero(), 5.0);
  const Eigen::Vector2d start(0.1, -0.05), velocity(0.3, -0.1);  // x_ref(t) = start + v t
  auto reference = [&](double t) {
    const Eigen::Vector2d x_ref = start + velocity * t;
    StabilizerReference r;
    r.com_position = Eigen::Vector3d(x_ref.x(), x_ref.y(), m.com_height);
    r.com_velocity = Eigen::Vector3d(velocity.x(), velocity.y(), 0.0);
    r.zmp = x_ref;                  // xdd_ref = 0
    r.dcm = x_ref + velocity / w;   // xi_ref
    return r;
  };
  StabilizerInput in;
  in.support_polygon = &polygon;
  StabilizerOutput dcm_out;
  Eigen::Vector2d x = start, v = velocity;  // the robot, on the reference
  tracking.reset(x);
  double worst_offset = 0.0, worst_zmp = 0.0;
  for (int i = 0; i < 1000; ++i) {
    const double t = i * dt;
    in.reference = reference(t);
    in.estimate.com_position = Eigen::Vector3d(x.x(), x.y(), m.com_height);
    in.estimate.com_velocity = Eigen::Vector3d(v.x(), v.y(), 0.0);
    test::setSingleFoot(in, in.reference.zmp, weight);
    ASSERT_EQ(dcm.update(in, dcm_out), StabilizerStatus::Ok);
    worst_zmp = std::max(worst_zmp, (dcm_out.zmp - in.reference.zmp).norm());
    test::setSingleFoot(in, dcm_out.zmp, weight);  // the robot realises p_d
    Eigen::Vector3d com;
    StabilizerFailure failure = StabilizerFailure::None;
    ASSERT_TRUE(tracking.comTarget(in, dcm_out, x, v, w, m.com_height, dt, com, failure));
    EXPECT_EQ(com.z(), m.com_height);
    // The target of the period at t is where the reference is one period later.
    const Eigen::Vector2d x_next = reference(t + dt).com_position.head<2>();
    worst_offset = std::max(worst_offset, (com.head<2>() - x_next).norm());
    v = (com.head<2>() - x) / dt;
    x = com.head<2>();
  }
  EXPECT_LT(worst_zmp, 1e-12);
  EXPECT_LT(worst_offset, 1e-12);
  EXPECT_NEAR((x - start).x(), velocity.x() * 1.0, 1e-12);  // 1 s travelled
  EXPECT_NEAR((x - start).y(), velocity.y() * 1.0, 1e-12);
}

TEST(ZmpTracking, AdmittanceRegulatesTheMeasuredZmpToTheDesiredOne) {
  // One period from rest on a stance reference with the measured ZMP at p_ref and the desired
  // ZMP p_d = p_ref + delta: the law gives xd_d = K_P (p - p_d) = -K_P delta.
  const LipmParams m;
  const double dt = 1e-3;
  ZmpTrackingConfig config;
  config.k_x = 6.0;
  config.k_p = 2.0;
  ZmpTracking tracking(config, 0.02, m.com_height, m.gravity, dt, kKey);
  const Eigen::Vector2d ground(0.2, 0.1), delta(0.03, -0.02);
  StabilizerInput in;
  in.reference = test::standingReference(ground, m.com_height);
  in.estimate.com_position = in.reference.com_position;
  test::setSingleFoot(in, ground, m.mass * m.gravity);
  StabilizerOutput out;
  out.zmp = ground + delta;
  out.cmp = out.zmp;
  tracking.reset(ground);
  Eigen::Vector3d com;
  StabilizerFailure failure = StabilizerFailure::None;
  ASSERT_TRUE(tracking.comTarget(in, out, ground, Eigen::Vector2d::Zero(), m.omega(), 0.75, dt,
                                 com, failure));
  EXPECT_NEAR(com.x(), ground.x() - dt * config.k_p * delta.x(), 1e-15);
  EXPECT_NEAR(com.y(), ground.y() - dt * config.k_p * delta.y(), 1e-15);
  EXPECT_EQ(com.z(), 0.75);  // the height given, not the reference's
}

// ---- 3. lipm ------------------------------------------------------------------------------------

TEST(ZmpTracking, LipmTypeIsTheLipmComTarget) {
  const LipmParams m;
  const double w = m.omega(), dt = 1e-3, max_offset = 0.02;
  ZmpTrackingConfig config;
  config.admittance = false;
  ZmpTracking tracking(config, max_offset, m.com_height, m.gravity, dt, kKey);
  LipmComTarget lipm(max_offset);
  const Eigen::Vector2d c0(0.05, -0.02);
  tracking.reset(c0);
  lipm.reset(c0, Eigen::Vector2d::Zero());
  StabilizerInput in;
  in.reference = test::standingReference(c0, m.com_height);
  test::setSingleFoot(in, c0, m.mass * m.gravity);
  StabilizerOutput out;
  bool limited = false;
  for (int i = 0; i < 800; ++i) {
    const double t = i * dt;
    // An estimate swaying about c0 and a CMP that first follows it, then (after 0.4 s) stays
    // 10 cm away so that the max_offset limit is reached.
    const Eigen::Vector2d c = c0 + 0.01 * Eigen::Vector2d(std::sin(5.0 * t), std::cos(3.0 * t));
    const Eigen::Vector2d c_dot =
        0.01 * Eigen::Vector2d(5.0 * std::cos(5.0 * t), -3.0 * std::sin(3.0 * t));
    out.cmp = t < 0.4 ? Eigen::Vector2d(c + Eigen::Vector2d(0.002, -0.001))
                      : Eigen::Vector2d(c + Eigen::Vector2d(-0.1, 0.1));
    out.zmp = out.cmp + Eigen::Vector2d(0.01, 0.0);  // the CMP drives lipm, not the ZMP
    in.estimate.com_position = Eigen::Vector3d(c.x(), c.y(), m.com_height);
    in.estimate.com_velocity = Eigen::Vector3d(c_dot.x(), c_dot.y(), 0.0);
    const double height = 0.78;
    Eigen::Vector3d com;
    StabilizerFailure failure = StabilizerFailure::None;
    ASSERT_TRUE(tracking.comTarget(in, out, c, c_dot, w, height, dt, com, failure));
    const Eigen::Vector3d expected =
        lipm.comTarget(StabilizerCommand::Zmp, out, c, c_dot, w, height, dt);
    ASSERT_EQ(com, expected) << "period " << i;
    const Eigen::Vector2d offset = expected.head<2>() - c;
    limited = limited || std::abs(offset.cwiseAbs().maxCoeff() - max_offset) < 1e-12;
  }
  EXPECT_TRUE(limited);  // the bound was exercised
}

// ---- 4. Failures --------------------------------------------------------------------------------

struct StanceCase {
  LipmParams m;
  double dt = 1e-3;
  SupportPolygon polygon;
  StabilizerInput in;
  StabilizerOutput out;
  StanceCase() {
    test::squarePolygon(polygon, Eigen::Vector2d::Zero(), 1.0);
    in.reference = test::standingReference(Eigen::Vector2d::Zero(), m.com_height);
    in.estimate.com_position = Eigen::Vector3d(0.01, 0.0, m.com_height);
    in.support_polygon = &polygon;
    test::setSingleFoot(in, Eigen::Vector2d(0.004, -0.002), m.mass * m.gravity);
    out.zmp = Eigen::Vector2d(0.02, 0.01);
    out.cmp = out.zmp;
  }
  bool step(ZmpTracking& t, const StabilizerInput& input, Eigen::Vector3d& com,
            StabilizerFailure& failure) {
    return t.comTarget(input, out, input.estimate.com_position.head<2>(),
                       input.estimate.com_velocity.head<2>(), m.omega(), m.com_height, dt, com,
                       failure);
  }
};

TEST(ZmpTracking, FailsOnANonFiniteEstimateOrNoMeasuredZmpLeavingTheTargetAlone) {
  StanceCase s;
  ZmpTracking tracking(ZmpTrackingConfig{}, 0.02, s.m.com_height, s.m.gravity, s.dt, kKey);
  ZmpTracking twin(ZmpTrackingConfig{}, 0.02, s.m.com_height, s.m.gravity, s.dt, kKey);
  tracking.reset(s.in.estimate.com_position.head<2>());
  twin.reset(s.in.estimate.com_position.head<2>());
  Eigen::Vector3d com, twin_com;
  StabilizerFailure failure = StabilizerFailure::None;
  for (int i = 0; i < 10; ++i) {
    ASSERT_TRUE(s.step(tracking, s.in, com, failure));
    ASSERT_TRUE(s.step(twin, s.in, twin_com, failure));
  }
  const Eigen::Vector3d sentinel(7.0, 8.0, 9.0);

  StabilizerInput nan_estimate = s.in;
  nan_estimate.estimate.com_position.x() = std::numeric_limits<double>::quiet_NaN();
  StabilizerInput inf_velocity = s.in;
  inf_velocity.estimate.com_velocity.y() = std::numeric_limits<double>::infinity();
  StabilizerInput no_contact = s.in;
  no_contact.feet[0].in_contact = false;
  StabilizerInput no_feet = s.in;
  no_feet.foot_count = 0;
  StabilizerInput unloaded = s.in;
  unloaded.feet[0].wrench.force.setZero();
  struct Case {
    const char* name;
    const StabilizerInput* input;
    StabilizerFailure reason;
  };
  for (const Case& c : {Case{"NaN CoM", &nan_estimate, StabilizerFailure::NonFiniteEstimate},
                        Case{"infinite velocity", &inf_velocity,
                             StabilizerFailure::NonFiniteEstimate},
                        Case{"foot not in contact", &no_contact, StabilizerFailure::NoContact},
                        Case{"no feet", &no_feet, StabilizerFailure::NoContact},
                        Case{"no normal force", &unloaded, StabilizerFailure::NoContact}}) {
    com = sentinel;
    failure = StabilizerFailure::None;
    EXPECT_FALSE(s.step(tracking, *c.input, com, failure)) << c.name;
    EXPECT_EQ(com, sentinel) << c.name;
    EXPECT_EQ(failure, c.reason) << c.name << ": " << describe(failure);
    EXPECT_STRNE(describe(failure), describe(StabilizerFailure::None)) << c.name;
  }
  // The failed periods left the admittance's x_d alone: the next good period is the twin's,
  // which never saw them.
  for (int i = 0; i < 5; ++i) {
    ASSERT_TRUE(s.step(tracking, s.in, com, failure));
    ASSERT_TRUE(s.step(twin, s.in, twin_com, failure));
    EXPECT_EQ(com, twin_com);
  }
}

// ---- 5. Config ----------------------------------------------------------------------------------

TEST(ZmpTracking, GainsBreakingChoisConditionThrowNamingTheKey) {
  const LipmParams m;
  const double w = m.omega();  // 3.50 1/s
  auto build = [&](double k_x, double k_p) {
    ZmpTrackingConfig c;
    c.k_x = k_x;
    c.k_p = k_p;
    ZmpTracking t(c, 0.02, m.com_height, m.gravity, 1e-3, kKey);
  };
  EXPECT_NO_THROW(build(8.0, 1.5));
  EXPECT_NO_THROW(build(w + 0.01, w - 0.01));
  struct Case {
    double k_x, k_p;
    const char* key;
  };
  for (const Case& c : {Case{w, 1.5, "k_x"}, Case{w - 0.01, 1.5, "k_x"}, Case{2.0, 1.5, "k_x"},
                        Case{8.0, w, "k_p"}, Case{8.0, w + 0.01, "k_p"}, Case{8.0, 0.0, "k_p"},
                        Case{8.0, -0.5, "k_p"}}) {
    const std::string msg = test::errorOf([&] { build(c.k_x, c.k_p); });
    EXPECT_EQ(msg.rfind(std::string(kKey) + ":", 0), 0u) << msg;  // prefixed with the key
    EXPECT_CONTAINS(msg, c.key);
    const std::string other = std::string(c.key) == "k_x" ? "k_p" : "k_x";
    EXPECT_EQ(msg.find(other), std::string::npos) << "names the wrong key: " << msg;
  }
  // The lipm type has no admittance gains to check.
  ZmpTrackingConfig lipm;
  lipm.admittance = false;
  lipm.k_x = 1.0;
  EXPECT_NO_THROW(ZmpTracking(lipm, 0.02, m.com_height, m.gravity, 1e-3, kKey));
}

ZmpTrackingConfig loadYaml(const std::string& text) {
  return walk::test::loadConfigText<ZmpTrackingConfig>(text, "zmp_tracking.yaml");
}

TEST(ZmpTracking, YamlLoadingIsStrict) {
  const ZmpTrackingConfig defaults;
  const ZmpTrackingConfig empty = loadYaml("{}");
  EXPECT_TRUE(empty.admittance);
  EXPECT_EQ(empty.k_x, defaults.k_x);
  EXPECT_EQ(empty.k_p, defaults.k_p);
  EXPECT_EQ(empty.max_com_offset, defaults.max_com_offset);
  const ZmpTrackingConfig all =
      loadYaml("type: lipm\nk_x: 9.5\nk_p: 2.5\nmax_com_offset: 0.05\n");
  EXPECT_FALSE(all.admittance);
  EXPECT_EQ(all.k_x, 9.5);
  EXPECT_EQ(all.k_p, 2.5);
  EXPECT_EQ(all.max_com_offset, 0.05);
  EXPECT_TRUE(loadYaml("type: admittance\n").admittance);

  std::string msg = test::errorOf([] { loadYaml("k_x: 9.0\nk_z: 1.0\n"); });
  EXPECT_CONTAINS(msg, "k_z");
  EXPECT_CONTAINS(msg, "zmp_tracking.yaml");
  msg = test::errorOf([] { loadYaml("type: spring\n"); });
  EXPECT_CONTAINS(msg, "spring");
  EXPECT_CONTAINS(msg, "type");
  msg = test::errorOf([] { loadYaml("max_com_offset: -0.1\n"); });
  EXPECT_CONTAINS(msg, "max_com_offset");
  msg = test::errorOf([] { loadYaml("k_p: fast\n"); });
  EXPECT_CONTAINS(msg, "k_p");
}

// ---- 6. Allocation ------------------------------------------------------------------------------

TEST(ZmpTracking, ComTargetAllocatesNothing) {
  StanceCase s;
  ZmpTrackingConfig lipm_config;
  lipm_config.admittance = false;
  ZmpTracking admittance(ZmpTrackingConfig{}, 0.02, s.m.com_height, s.m.gravity, s.dt, kKey);
  ZmpTracking lipm(lipm_config, 0.02, s.m.com_height, s.m.gravity, s.dt, kKey);
  StabilizerInput no_contact = s.in;
  no_contact.foot_count = 0;
  StabilizerInput nan_estimate = s.in;
  nan_estimate.estimate.com_position.y() = std::numeric_limits<double>::quiet_NaN();
  Eigen::Vector3d com;
  StabilizerFailure failure = StabilizerFailure::None;
  int succeeded = 0;
  long allocations = 0;
  {
    test::AllocationCounter counter;
    admittance.reset(s.in.estimate.com_position.head<2>());
    lipm.reset(s.in.estimate.com_position.head<2>());
    for (int i = 0; i < 500; ++i) {
      succeeded += s.step(admittance, s.in, com, failure) ? 1 : 0;
      succeeded += s.step(lipm, s.in, com, failure) ? 1 : 0;
      if (i % 50 == 0) {
        s.step(admittance, no_contact, com, failure);
        s.step(admittance, nan_estimate, com, failure);
      }
    }
    allocations = counter.count();
  }
  EXPECT_EQ(succeeded, 1000);
  EXPECT_EQ(allocations, 0);
}

}  // namespace
}  // namespace walk::runner
