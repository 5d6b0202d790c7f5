#pragma once
/// \file
/// Gait scheduler: runs a Gait in time, answers each leg's contact state, phase and remaining
/// stance/swing time, fills the contact table over an MPC horizon, and switches gaits at a cycle
/// boundary (seed 000).

#include <Eigen/Core>

#include "walk/planners/gait.hpp"

namespace walk {

/// Runs a gait in time. Allocates nothing after construction (gaits are copied on request).
class GaitScheduler {
 public:
  /// Starts `gait` at cycle time 0. Throws walk::Error if the gait is invalid.
  explicit GaitScheduler(const Gait& gait = namedGait("stand"));

  /// Advance time by dt >= 0 (s). When the cycle wraps and a gait was requested, the new gait
  /// starts at cycle time 0 (plus the overshoot past the boundary).
  void advance(double dt);
  /// Request a gait change at the next cycle boundary (immediately if the current cycle time
  /// is 0). Throws walk::Error if the gait is invalid.
  void requestGait(const Gait& next);
  /// True if a requested gait has not yet started.
  bool transitionPending() const { return pending_; }

  const Gait& gait() const { return gait_; }
  /// Time in the current cycle, s, in [0, period).
  double cycleTime() const { return time_; }

  /// Leg's contact state now (FR, FL, HR, HL = 0..3).
  bool inStance(int leg) const { return gait_.inStance(leg, time_); }
  /// Progress through the current stance in [0, 1); 0 while swinging.
  double stancePhase(int leg) const;
  /// Progress through the current swing in [0, 1); 0 while in stance.
  double swingPhase(int leg) const;
  /// Time left in the current stance, s; 0 while swinging.
  double remainingStance(int leg) const;
  /// Time left in the current swing, s; 0 while in stance.
  double remainingSwing(int leg) const;

  /// Contact table for `table.cols()` steps of dt (s) from now: column k is the contact state at
  /// time now + k dt (a pending gait is used from the cycle boundary on). Allocates nothing.
  void contactTable(double dt, Eigen::Ref<ContactTable> table) const;

 private:
  Gait gait_;
  Gait next_;
  bool pending_ = false;
  double time_ = 0.0;
};

}  // namespace walk
