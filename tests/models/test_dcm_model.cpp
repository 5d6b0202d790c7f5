// DCM model: the cascade against the LIPM, its closed form, backward recursion,
// exact CoM step.
#include <gtest/gtest.h>

#include <cmath>

#include "walk/models/dcm_model.hpp"
#include "walk/models/lipm.hpp"
#include "support/rk4.hpp"

namespace {

using walk::DcmModel;
using walk::DcmState;

TEST(DcmModel, CascadeEqualsLipm) {
  const DcmModel model({0.8, 9.81});
  walk::LipmState s;
  s.position = {0.03, -0.02};
  s.velocity = {0.25, 0.4};
  const Eigen::Vector2d p(0.1, 0.05);
  DcmState d;
  d.com = s.position;
  d.dcm = model.dcm(s.position, s.velocity);
  EXPECT_LT((d.dcm - model.lipm().capturePoint(s)).norm(), 1e-15);
  for (double t : {0.0, 0.3, 0.9}) {
    const walk::LipmState l = model.lipm().evolve(s, p, t);
    const DcmState c = model.evolve(d, p, t);
    EXPECT_LT((c.com - l.position).norm(), 1e-12) << t;
    EXPECT_LT((c.dcm - model.dcm(l.position, l.velocity)).norm(), 1e-12) << t;
    // The cascade's velocity relations hold along the motion.
    EXPECT_LT((model.comVelocity(c.com, c.dcm) - l.velocity).norm(), 1e-12) << t;
  }
}

// Finite differences of the closed form equal xd = -w (x - xi) and xid = w (xi
// - p).
TEST(DcmModel, ClosedFormSatisfiesTheCascade) {
  const DcmModel model;
  DcmState d;
  d.com = {0.0, 0.1};
  d.dcm = {0.2, 0.05};
  const Eigen::Vector2d p(0.15, -0.02);
  const double h = 1e-6;
  for (double t : {0.1, 0.5}) {
    const DcmState c = model.evolve(d, p, t);
    const DcmState plus = model.evolve(d, p, t + h);
    const DcmState minus = model.evolve(d, p, t - h);
    EXPECT_LT(((plus.com - minus.com) / (2 * h) - model.comVelocity(c.com, c.dcm)).norm(), 1e-7);
    EXPECT_LT(((plus.dcm - minus.dcm) / (2 * h) - model.dcmVelocity(c.dcm, p)).norm(), 1e-7);
    // The ZMP recovered from the DCM velocity is the one applied.
    EXPECT_LT((model.zmp(c.dcm, model.dcmVelocity(c.dcm, p)) - p).norm(), 1e-14);
  }
}

// dcmAtStart is the backward recursion: evolving from it reaches the end point;
// constantZmp inverts it.
TEST(DcmModel, BackwardRecursionAndConstantZmpAreConsistent) {
  const DcmModel model;
  const Eigen::Vector2d p(0.2, 0.1);
  const Eigen::Vector2d end(0.35, -0.02);
  for (double t : {0.2, 0.8, 1.5}) {
    const Eigen::Vector2d start = model.dcmAtStart(p, end, t);
    DcmState s;
    s.dcm = start;
    EXPECT_LT((model.evolve(s, p, t).dcm - end).norm(), 1e-12) << t;
    EXPECT_LT((model.constantZmp(start, end, t) - p).norm(), 1e-11) << t;
  }
}

// The exact CoM step with a linear DCM equals RK4 integration of xd = -w (x -
// xi(t)).
TEST(DcmModel, ComStepEqualsIntegration) {
  const DcmModel model;
  const Eigen::Vector2d x0(0.01, -0.03);
  const Eigen::Vector2d a(0.05, 0.02);
  const Eigen::Vector2d b(0.09, -0.04);
  for (double dt : {0.001, 0.005, 0.05}) {
    auto xi = [&](double t) { return Eigen::Vector2d(a + (b - a) * (t / dt)); };
    auto f = [&](const Eigen::Vector2d &y, double t) { return model.comVelocity(y, xi(t)); };
    const Eigen::Vector2d x = walk::test::rk4(f, x0, 0.0, dt, 2000);
    EXPECT_LT((model.comStep(x0, a, b, dt) - x).norm(), 1e-13) << dt;
  }
}

}  // namespace
