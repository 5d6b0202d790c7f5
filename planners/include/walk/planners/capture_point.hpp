#pragma once
/// \file
/// Capture point and N-step capturability of the LIPM with a finite sole (Koolen et al. 2012,
/// "Capturability-based analysis and control of legged locomotion, part 1").
///
/// Model: LIPM xdd = w^2 (x - p), w = sqrt(g / z_c), with the ZMP p anywhere in the stance sole
/// S (a rectangle of sole_length x sole_width centred on the foot position, along the foot
/// heading). The instantaneous capture point (ICP) xi = x + xd / w obeys xid = w (xi - p), so
/// for a ZMP p held in S for a time t
///
///   xi(t) = p + (xi(0) - p) e^{w t},
///
/// and any time-varying ZMP in the convex S acts as one constant p in S. A step moves the
/// stance foot by a displacement in the reachable set L (the disk of radius max_step_length,
/// approximated from inside by a regular polygon) no earlier than step_time after now; the
/// new foot keeps the heading of the current one.
///
/// Capturability regions, as ICP offsets from the stance foot in the foot frame [m]:
///
///   D_0 = S                                        (0-step capturable: ICP in the sole)
///   D_N = e^{-w dt} (L + D_{N-1}) + (1 - e^{-w dt}) S     (Minkowski sums, dt = step_time)
///
/// A state is N-step capturable iff its ICP offset lies in D_N: write the offset as
/// e^{-w dt} y + (1 - e^{-w dt}) p with p in S (the ZMP held until touch-down) and y the ICP at
/// touch-down in L + D_{N-1}, i.e. a step s in L that leaves y - s in D_{N-1}. For disks
/// (sole radius r, step length l) this is Koolen's d_N = (d_{N-1} + l - r) e^{-w dt} + r, and
/// along each axis of the rectangle the support function obeys the same scalar recursion.
/// Stepping at the earliest time is optimal: later steps shrink D_N.
///
/// The N-step capture region of a state (Koolen's set of next-step locations) is, in the foot
/// frame,  C_N = L  intersected with  (e^{w dt} xi + (1 - e^{w dt}) S) + (-D_{N-1}).
///
/// Legs: with StanceLeg::Any every foot may land anywhere in the disk (the classical analysis).
/// With StanceLeg::Right (Left) the swing foot is the left (right) one and must land at least
/// min_step_width to the left (right) of the stance foot, in the stance-foot frame, so feet
/// never cross: L_Right = disk n {y >= min_step_width}, L_Left = disk n {y <= -min_step_width},
/// and the stance alternates, D_N(leg) = e^{-w dt} (L_leg + D_{N-1}(other leg)) +
/// (1 - e^{-w dt}) S. L_leg does not contain 0, so D_N(leg) is the set capturable with exactly
/// N steps; "in at most N steps" is the union over n <= N (stepsToCapture checks each n).

#include <Eigen/Core>

#include "walk/models/lipm.hpp"
#include "walk/planners/capture_region.hpp"

namespace walk {

/// Parameters of the capturability analysis.
struct CapturePointConfig {
  /// CoM height z_c [m], > 0.
  double com_height = 0.8;
  /// Gravity g [m/s^2], > 0.
  double gravity = 9.81;
  /// Sole length along the foot x axis [m], > 0 (the biped's sole is 0.19 m).
  double sole_length = 0.19;
  /// Sole width along the foot y axis [m], > 0 (the biped's sole is 0.095 m).
  double sole_width = 0.095;
  /// Maximum step length: radius of the disk of reachable foot displacements [m], > 0.
  double max_step_length = 0.4;
  /// Minimum step time: the earliest touch-down after the query [s], > 0.
  double step_time = 0.3;
  /// Largest N for which D_N is precomputed, 0..kMaxSteps.
  int max_steps = 3;
  /// Least lateral distance of the landing foot from the stance foot, towards the swing foot's
  /// side, in the stance-foot frame [m], |.| < max_step_length (used for StanceLeg Right/Left).
  double min_step_width = 0.1;
  /// Vertices of the polygon that approximates the reachable disk from inside, 8..64, a
  /// multiple of 4 (so the extents along the foot axes are exact).
  int reach_vertices = 32;
};

class ConfigNode;

/// Strict YAML loading (walk::ConfigNode convention): every field above is a required key of
/// the same name; unknown keys, non-finite or out-of-range numbers are errors naming the key.
void load(const ConfigNode& node, CapturePointConfig& config);

/// Which leg is in stance (Any: no leg-crossing constraint, see the file comment).
enum class StanceLeg { Any = 0, Right = 1, Left = 2 };

/// The stance leg after a step: Right <-> Left, Any stays Any.
inline StanceLeg nextStanceLeg(StanceLeg leg) {
  return leg == StanceLeg::Any ? leg
                               : (leg == StanceLeg::Right ? StanceLeg::Left : StanceLeg::Right);
}

/// Pose of the stance foot on the ground.
struct StanceFoot {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  ///< sole centre (x, y) world [m]
  double yaw = 0.0;                                    ///< heading about world z [rad]
  StanceLeg leg = StanceLeg::Any;                      ///< which leg stands on it
};

/// Immutable capturability analysis (regions D_0..D_max precomputed at construction).
class CapturePoint {
 public:
  static constexpr int kMaxSteps = 4;

  /// Throws walk::Error naming the CapturePointConfig field that is not valid.
  explicit CapturePoint(const CapturePointConfig& config = {});

  const CapturePointConfig& config() const { return config_; }
  const Lipm& lipm() const { return lipm_; }
  double omega() const { return lipm_.omega(); }

  /// Instantaneous capture point xi = x + xd / w (world x-y) [m].
  Eigen::Vector2d instantaneous(const LipmState& state) const { return lipm_.capturePoint(state); }
  /// ICP after holding the ZMP p for t [s]: p + (xi - p) e^{w t}.
  Eigen::Vector2d afterTime(const Eigen::Vector2d& capture_point, const Eigen::Vector2d& zmp,
                            double t) const;

  /// The sole S (foot frame, centred on the foot position).
  const CaptureRegion& sole() const { return sole_; }
  /// The reachable step displacements L_leg (foot frame).
  const CaptureRegion& reach(StanceLeg leg = StanceLeg::Any) const {
    return reach_[static_cast<int>(leg)];
  }
  /// D_n(leg) (foot frame, ICP offsets from the stance foot), 0 <= n <= config().max_steps.
  const CaptureRegion& capturable(int n, StanceLeg leg = StanceLeg::Any) const {
    return regions_[static_cast<int>(leg)][n];
  }
  /// L_leg + D_n(next leg): the ICP offsets at touch-down from which one step leaves D_n.
  const CaptureRegion& touchdownTargets(int n, StanceLeg leg = StanceLeg::Any) const {
    return targets_[static_cast<int>(leg)][n];
  }
  /// Koolen's ICP distance bound along the unit foot-frame direction u: the support function
  /// of D_n, h_n(u) = e^{-w dt} (h_L(u) + h_{n-1}(u)) + (1 - e^{-w dt}) h_S(u).
  double capturableExtent(int n, const Eigen::Vector2d& direction) const {
    return regions_[0][n].support(direction);
  }

  /// ICP offset of a state from the stance foot, in the foot frame [m].
  Eigen::Vector2d footOffset(const LipmState& state, const StanceFoot& stance) const;
  /// True if the state is n-step capturable (ICP offset in D_n(stance.leg) to tol [m]).
  bool isCapturable(const LipmState& state, const StanceFoot& stance, int n,
                    double tol = 1e-12) const;
  /// The smallest n <= max_steps for which the state is n-step capturable, or -1.
  int stepsToCapture(const LipmState& state, const StanceFoot& stance, double tol = 1e-12) const;
  /// The n-step capture region (1 <= n <= max_steps) of next-step foot positions, world frame
  /// (empty when the state is not n-step capturable). Allocates nothing.
  CaptureRegion captureRegion(const LipmState& state, const StanceFoot& stance, int n) const;

 private:
  CapturePointConfig config_;
  Lipm lipm_;
  CaptureRegion sole_;
  CaptureRegion reach_[3];                   ///< per StanceLeg
  CaptureRegion regions_[3][kMaxSteps + 1];  ///< D_n per StanceLeg
  CaptureRegion targets_[3][kMaxSteps + 1];  ///< L_leg + D_n(next leg)
};

}  // namespace walk
