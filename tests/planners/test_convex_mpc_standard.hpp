#pragma once
// The standard convex MPC problem of issue 6 (shared by the tests and tests/bench/convex_mpc.cpp):
// 9 kg, I = diag(0.07, 0.26, 0.242), CoM 0.30 m above ground, feet at (+-0.19, +-0.114, -0.30) m
// from the CoM, commanded 0.5 m/s forward with actual 0.45 m/s, Q, R, mu = 0.4, f_max = 120 N.

#include <walk/planners/convex_mpc.hpp>
#include <walk/planners/gait.hpp>
#include <walk/planners/gait_scheduler.hpp>

namespace walk_test {

enum class MpcCase { AllStance, Trot, TrotPush };

inline walk::ConvexMpcConfig standardConfig(int horizon = 10) {
  walk::ConvexMpcConfig cfg;  // defaults are the standard problem
  cfg.horizon = horizon;
  cfg.dt = 0.03;
  return cfg;
}

/// Fill `pb` with the standard problem; `phase` (segments) cycles the trot gait.
inline void standardProblem(const walk::ConvexMpc& mpc, MpcCase c, int phase,
                            walk::ConvexMpcProblem& pb) {
  pb.state.setZero();
  pb.state(5) = 0.30;
  pb.state(9) = 0.45;
  if (c == MpcCase::TrotPush) {
    pb.state(10) = 0.6;  // lateral velocity error
    pb.state(0) = 0.15;  // roll
    pb.state(8) = 1.0;   // yaw rate
  }
  const double sx[4] = {0.19, 0.19, -0.19, -0.19}, sy[4] = {-0.114, 0.114, -0.114, 0.114};
  for (int i = 0; i < 4; ++i) pb.feet.col(i) << sx[i], sy[i], 0.0;
  for (int k = 0; k < mpc.horizon(); ++k) pb.feet_horizon.middleCols<4>(4 * k) = pb.feet;
  walk::MpcCommand cmd;
  cmd.velocity << 0.5, 0.0;
  cmd.height = 0.30;
  mpc.referenceFromCommand(cmd, pb.state, pb.reference);
  if (c == MpcCase::AllStance) {
    pb.contacts.setOnes();
  } else {
    walk::GaitScheduler sched(walk::namedGait("trot", mpc.config().dt));
    sched.advance(phase * mpc.config().dt);
    sched.contactTable(mpc.config().dt, pb.contacts);
  }
}

}  // namespace walk_test
