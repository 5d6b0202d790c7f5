// LIPM: closed form against numerical integration, orbital energy, capture
// point.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "walk/core/error.hpp"
#include "walk/models/lipm.hpp"
#include "support/lipm_rk4.hpp"

namespace {

using walk::Lipm;
using walk::LipmState;

// RK4 on xdd = w^2 (x - p), an integration independent of the closed form.
LipmState integrateRk4(const Lipm &lipm, LipmState s, const Eigen::Vector2d &p, double t,
                       int steps) {
  return walk::test::integrateLipm(lipm, s, p, t, steps);
}

TEST(Lipm, OmegaIsSqrtGravityOverHeight) {
  const Lipm lipm({0.814, 9.81});
  EXPECT_NEAR(lipm.omega(), std::sqrt(9.81 / 0.814), 1e-15);
}

// The closed form equals RK4 integration for several states, ZMPs and horizons.
TEST(Lipm, ClosedFormEqualsIntegration) {
  const Lipm lipm({0.8, 9.81});
  const Eigen::Vector2d zmps[] = {{0.0, 0.0}, {0.1, -0.05}, {-0.3, 0.2}};
  LipmState initial;
  initial.position = {0.02, -0.01};
  initial.velocity = {0.3, 0.15};
  for (const auto &p : zmps) {
    for (double t : {0.1, 0.5, 1.0}) {
      const LipmState exact = lipm.evolve(initial, p, t);
      const LipmState numeric = integrateRk4(lipm, initial, p, t, 4000);
      const double scale = 1.0 + exact.velocity.norm();
      EXPECT_LT((exact.position - numeric.position).norm(), 1e-10 * scale) << t;
      EXPECT_LT((exact.velocity - numeric.velocity).norm(), 1e-10 * scale) << t;
      // The closed form satisfies the ODE: central difference of the velocity.
      const double h = 1e-5;
      const Eigen::Vector2d acc_fd =
          (lipm.evolve(initial, p, t + h).velocity - lipm.evolve(initial, p, t - h).velocity) /
          (2 * h);
      EXPECT_LT((acc_fd - lipm.acceleration(exact.position, p)).norm(), 1e-5 * scale);
    }
  }
}

// The orbital energy about a constant ZMP is conserved along the motion.
TEST(Lipm, OrbitalEnergyIsConserved) {
  const Lipm lipm;
  LipmState s;
  s.position = {-0.05, 0.03};
  s.velocity = {0.4, -0.1};
  const Eigen::Vector2d p(0.01, 0.0);
  const Eigen::Vector2d e0 = lipm.orbitalEnergy(s, p);
  for (double t : {0.2, 0.7, 1.3}) {
    const Eigen::Vector2d e = lipm.orbitalEnergy(lipm.evolve(s, p, t), p);
    EXPECT_LT((e - e0).norm(), 1e-10 * (1.0 + std::exp(2 * lipm.omega() * t))) << t;
  }
}

// Stepping exactly onto the capture point brings the LIPM to rest over it;
// short of it (or beyond it) the CoM does not come to rest and diverges.
TEST(Lipm, SteppingOntoTheCapturePointComesToRest) {
  const Lipm lipm({0.8, 9.81});
  LipmState s;
  s.position = {0.0, 0.0};
  s.velocity = {0.5, -0.2};
  const Eigen::Vector2d capture = lipm.capturePoint(s);
  // Theory: zero orbital energy about the capture point, and x - p = (x0 - p)
  // e^{-w t}.
  EXPECT_LT(lipm.orbitalEnergy(s, capture).cwiseAbs().maxCoeff(), 1e-15);
  for (double t : {1.0, 3.0, 6.0}) {
    const LipmState exact = lipm.evolve(s, capture, t);
    const LipmState numeric = integrateRk4(lipm, s, capture, t, 20000);
    const double decay = std::exp(-lipm.omega() * t);
    // Rounding: cosh and sinh cancel, so allow a few ulps of cosh(w t) times
    // the offset.
    const double rounding = 1e-15 * std::cosh(lipm.omega() * t) * capture.norm();
    EXPECT_LT((exact.position - capture).norm(), 1.01 * decay * capture.norm() + rounding) << t;
    EXPECT_LT(exact.velocity.norm(), 1.01 * decay * s.velocity.norm() + rounding * lipm.omega())
        << t;
    // RK4 (step 0.3 ms) has its own error, which the unstable mode amplifies.
    EXPECT_LT((numeric.position - capture).norm(), 1.01 * decay * capture.norm() + 1e-6) << t;
  }
  EXPECT_LT(lipm.evolve(s, capture, 6.0).velocity.norm(), 1e-4);

  for (double shortfall : {0.01, -0.01}) {
    const Eigen::Vector2d p = capture - shortfall * s.velocity.normalized();
    const LipmState later = lipm.evolve(s, p, 3.0);
    // The capture point of the new state moved away from the ZMP: the pendulum
    // diverges.
    const double distance = (lipm.capturePoint(later) - p).norm();
    EXPECT_GT(distance, 100.0 * std::abs(shortfall)) << shortfall;
    EXPECT_GT(later.velocity.norm(), s.velocity.norm()) << shortfall;
    if (shortfall > 0) {  // stepped short: the CoM passes over the foot and keeps going
      EXPECT_GT((later.position - p).dot(s.velocity), 0.0);
    } else {  // stepped too far: the CoM falls back before reaching the foot
      EXPECT_LT((later.position - p).dot(s.velocity), 0.0);
    }
  }
}

TEST(Lipm, InvalidConfigThrowsNamingTheParameter) {
  for (double bad : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN()}) {
    try {
      Lipm lipm({bad, 9.81});
      FAIL() << "no throw";
    } catch (const walk::Error &e) {
      EXPECT_NE(std::string(e.what()).find("com_height"), std::string::npos) << e.what();
    }
    try {
      Lipm lipm({0.8, bad});
      FAIL() << "no throw";
    } catch (const walk::Error &e) {
      EXPECT_NE(std::string(e.what()).find("gravity"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
