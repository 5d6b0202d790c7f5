#pragma once
/// \file
/// Online step adaptation of the `walking` controller (push recovery by stepping): from the
/// estimated DCM (StateObserver, never the simulator's ground truth) the layer moves the swing
/// foot's landing and re-plans the pattern's CoM, ZMP and DCM references from there.
///
/// Re-planning by superposition. The pattern (any PatternGenerator) is a LIPM motion of its
/// plan; the LIPM is linear, so the pattern of the plan with every foot moved by its shift,
/// started from a disturbed DCM, is the planned pattern plus the LIPM response o to the ZMP
/// offset o_p (world x-y, m):
///
///   o_xi' = w (o_xi - o_p),   o_c' = -w (o_c - o_xi),   o_cd = w (o_xi - o_c),
///
/// integrated exactly per tick for o_p constant over the tick. o_p is the shift of the feet
/// under the pattern's ZMP: the stance foot's shift in single support; in double support the
/// feet's shifts mixed by where the pattern's ZMP lies on the segment between the two soles
/// (0 at the right sole, 1 at the left). The references handed to the stabilizer are the
/// pattern's plus o (CoM, CoM velocity, ZMP, DCM), and each sole target is moved by its foot's
/// shift. With no disturbance o stays 0 and every shift 0: the pattern is walked unchanged.
///
/// Re-planning from the estimate (in single support only, while more than freeze_time of the
/// swing remains). The estimated CoM and DCM are first taken relative to the estimated stance
/// sole and moved onto the planned one (the estimator's odometry drift moves them alike). With
/// the re-planned DCM xi_r = xi_pattern + o_xi and the error e = xi_e - xi_r, the stance ankle
/// can hold the error while the ZMP p_r + e that keeps it still (p_r = p_pattern + o_p) stays
/// in the ankle's share A of the sole (the sole rectangle scaled by ankle_fraction). When it
/// leaves A (in the foot frame, in any direction), or when the estimated CoM is farther than
/// com_tolerance from the re-planned one (the ankle holds the DCM, but the walking controller
/// would stop on its tracking_limit), the swing is re-planned: o_xi and o_c are set so that
/// the references equal the estimate, and the stance ZMP gets the offset z, the point of A
/// nearest to the DCM offset from the foot (o_p = D + z in single support). An error towards
/// the stance foot's outer edge is re-planned too (the ankle strategy: z at A's outer edge;
/// the swing foot lands towards the push, no closer than min_step_width, since the feet never
/// cross; what that landing cannot take is the transfer's and the next step's, below; measured
/// on the push experiments: without it the stance-side limit was the fixed plan's, the walk
/// stopping on the tracking limit while the ankle still held the DCM). From then until the
/// landing is frozen the re-plan follows the estimate on every tick (stepping is the feedback
/// of that swing). At the start of every swing the DCM offset is reset to the stance shift,
/// o_xi = o_p: the rest of the plan translated, without a transient of its own (the CoM offset
/// converges to it), so that a residual error is the stabilizer's or the next re-plan's.
///
/// The landing shift. With t_r the time left in the swing (real time), t_p the pattern's, D the
/// stance foot's shift and T the following double support, the DCM offset at touch-down from
/// the pattern's own is
///
///   y = p_r + (xi_r - p_r) e^{w t_r} - (p_pattern + (xi_pattern - p_pattern) e^{w t_p}),
///
/// and over a double support in which o_p moves linearly from D + z to the landing shift D + d
/// that offset ends at rest on the new foot (o_xi = o_p = D + d) exactly when
///
///   d = z + (y - D - z) w T / (1 - e^{-w T}),
///
/// so the swing foot's landing target is the plan's landing plus D + d (through a first-order
/// filter of time constant target_filter), and every later step inherits the new stance shift:
/// the rest of the plan is walked translated by it. Once an adapted foot has landed, its shift
/// is where it is estimated to be.
///
/// The weight transfer after an adapted swing. When the landing could not take the whole
/// offset (a clamped landing: towards the stance side, the feet cannot cross), the planned
/// transfer, the ZMP linear to the new stance foot, would leave the DCM beyond that foot's
/// ankle share, and the next swing would start from a state its 0.8 s swing cannot catch. So,
/// on every tick of the double support after an adapted swing, with t_l the time left in it,
/// the estimated DCM at its end under the planned transfer is predicted from the LIPM (ZMP
/// linear from p_r to the new foot's), against the pattern's own DCM there xi_end (its ZMP
/// linear to the schedule's) translated by the new foot's shift D'. If it lies outside A of
/// the new foot, the transfer is re-planned from the estimate (until its end): o_xi and o_c
/// equal the estimate, and the ZMP is held at the constant p_h that brings the DCM to rest at
/// r = xi_end + D' + z' by the end of the transfer,
///
///   p_h = (xi_e e^{w t_l} - r) / (e^{w t_l} - 1),
///
/// z' the point of the new foot's A nearest to the DCM offset from it (the new stance's
/// ankle share, kept for its swing), p_h clamped to the convex hull of both feet's A. Held
/// rather than moved linearly, the ZMP stays on the old foot's edge longest, which is what
/// moves the DCM towards the new foot fastest (measured on the push experiments, with the
/// stance-side re-plan above and the timing below: the stance-side limit 5.0-6.56 N s, from
/// 4.06-4.69; applied after every adapted swing instead of only when predicted necessary, it
/// lowered the forward limit from 12.2-13.8 to 10.3-11.2 N s). Otherwise the transfer is
/// walked as planned.
///
/// Timing (adapt_timing, off by default). A re-planned swing with more than
/// max(step_time, t_p / max_speedup) left touches down then: the pattern clock runs faster
/// until touch-down (advance() is how far it is ahead of real time), so the swing foot and the
/// support phases follow the shortened swing. The swing right after an adapted one (the second
/// step of a two-step recovery) adapts its timing whenever it is re-planned, adapt_timing or
/// not: its DCM error has grown through a whole step already (measured with the transfer
/// re-planned after every adapted swing: a stance-side push of 5.5 N s was lost without it, at
/// 6.5 s, the wide second step landing too late, and survived with it, as did 6.5 N s).
///
/// Limits (capture_point.hpp, capture_region.hpp). A landing that differs from the translated
/// plan (d != 0) must lie in the capture_steps-step capture region of the estimated state from
/// the stance foot, with t_r as the time to touch-down,
///
///   C = L_leg  n  ((e^{w t_r} xi_e + (1 - e^{w t_r}) S) + (-D_{N-1}(other leg))),
///
/// (world frame: the foot-frame regions of CapturePoint rotated by the stance foot's heading
/// and moved to it) so that the walk could still stop within N - 1 more steps; a target
/// outside it is moved to its closest point, or, when C is empty (not capturable in N steps),
/// to the closest point of the reachable set L_leg (max_step_length, min_step_width: the
/// kinematic limits, feet never cross). The swing foot moves to its target linearly in time,
/// arriving freeze_time before touch-down; then the target is frozen.
///
/// Allocation-free after construction (CaptureRegion has fixed storage); never throws.

#include <array>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "walk/planners/capture_point.hpp"
#include "walk/planners/capture_region.hpp"
#include "walk/planners/footstep_plan.hpp"
#include "walk/planners/step_schedule.hpp"
#include "walk/stabilizers/stabilizer.hpp"

namespace walk {

class ConfigNode;

namespace runner {

/// Key controller.config.step_adaptation of the `walking` controller (every key optional).
struct StepAdaptationConfig {
  /// Key enabled: adapt the steps (default off: the plan is walked as planned).
  bool enabled = false;
  /// Key ankle_fraction (0..1): the ankle's share A of the sole, the sole rectangle scaled by
  /// it about its centre; the ZMP that holds the DCM error may go that far before the error is
  /// taken into the steps (the rest of the sole is left to the stabilizer).
  double ankle_fraction = 0.75;
  /// Key freeze_time [s] (>= 0): the landing target is fixed in the last freeze_time of a swing.
  double freeze_time = 0.1;
  /// Key target_filter [s] (>= 0): time constant of the first-order filter through which the
  /// landing target follows the computed landing (0: none).
  double target_filter = 0.05;
  /// Key adapt_timing: step earlier, no later than step_time after the adaptation starts (off
  /// by default: on the shipped biped the faster swing costs more than the earlier step gains).
  bool adapt_timing = false;
  /// Key step_time [s] (> 0): the earliest touch-down after an adaptation starts; a swing with
  /// more time left is shortened to it (the pattern clock runs faster until touch-down).
  double step_time = 0.25;
  /// Key max_speedup (>= 1): the rest of a swing is shortened by at most this factor (the
  /// swing foot moves at most that much faster than planned).
  double max_speedup = 2.0;
  /// Key max_step_length [m] (> 0): radius of the reachable landing displacements.
  double max_step_length = 0.45;
  /// Key min_step_width [m] (>= 0): least lateral distance of the landing foot from the stance
  /// foot, towards the swing foot's side (feet never cross).
  double min_step_width = 0.12;
  /// Key com_tolerance [m] (0..1, 0: off): a swing is also re-planned when the estimated CoM
  /// is farther than this from the re-planned CoM, before the walking controller's
  /// tracking_limit (0.05 m) stops the walk. Measured: the backward push limit 15-17.5 N s
  /// from 14.1 (zmp_admittance), 14.1 from 12.8-13.1 (dcm_feedback); 0.03 re-planned the
  /// unpushed long_steps plan (0.035 did not), 0.04 lost a forward cell (13.8 to 13.1 N s).
  double com_tolerance = 0.045;
  /// Key capture_steps (1..4): N of the capture region an adapted landing must lie in.
  int capture_steps = 3;
};

/// Strict loading of controller.config.step_adaptation.
void load(const ConfigNode& node, StepAdaptationConfig& config);

/// The latest adapted landing (for tests and logs; world x-y, m).
struct AdaptedLanding {
  int step = -1;  ///< plan step index, -1 none yet
  int foot = -1;  ///< swinging foot (0 right, 1 left)
  Eigen::Vector2d planned = Eigen::Vector2d::Zero();  ///< the plan's landing
  Eigen::Vector2d target = Eigen::Vector2d::Zero();   ///< the adapted landing
  Eigen::Vector2d stance = Eigen::Vector2d::Zero();   ///< the stance sole (shifted)
  double stance_yaw = 0.0;                            ///< [rad]
  bool in_capture_region = false;  ///< the target lies in the N-step capture region
};

/// Step adaptation over one walked plan (see the file comment).
class StepAdaptationLayer {
 public:
  /// `plan` as walked (aligned on the robot), the robot's sole (length, width) [m]. Throws
  /// walk::Error naming controller.config.step_adaptation for invalid limits.
  StepAdaptationLayer(const StepAdaptationConfig& config, const FootstepPlan& plan,
                      double sole_length, double sole_width);

  /// Offsets and shifts back to zero.
  void reset();

  /// One tick at pattern time t inside `phase`: re-anchors on the estimated DCM `dcm` (single
  /// support), updates the landing target and the swing foot's shift, propagates the offsets by
  /// dt, and adds them to `reference` and to the sole targets (2, right, left). Allocates
  /// nothing, never throws; a non-finite `dcm` is ignored (the caller fails on it).
  void update(const SchedulePhase& phase, double t, double dt, const Eigen::Vector2d& com,
              const Eigen::Vector2d& dcm, const std::array<Eigen::Vector2d, 2>& soles,
              const std::array<bool, 2>& in_contact,
              StabilizerReference& reference, std::vector<Eigen::Isometry3d>& sole_targets);

  /// Current shift of each foot from the plan (world x-y) [m].
  const Eigen::Vector2d& shift(int foot) const { return shift_[static_cast<std::size_t>(foot)]; }
  /// Current DCM offset o_xi [m].
  const Eigen::Vector2d& dcmOffset() const { return o_xi_; }
  /// How far the pattern clock is ahead of real time (earlier touch-downs) [s]: the
  /// controller samples the pattern at t + advance().
  double advance() const { return advance_; }
  /// Number of ticks on which the plan was re-anchored.
  int reanchors() const { return reanchors_; }
  /// The latest adapted landing.
  const AdaptedLanding& lastLanding() const { return landing_; }
  const CapturePoint& capturePoint() const { return capture_; }

 private:
  StepAdaptationConfig config_;
  CapturePoint capture_;
  double omega_ = 1.0, double_support_ = 0.2;
  CaptureRegion ankle_;  ///< A, foot frame
  Eigen::Vector2d o_xi_ = Eigen::Vector2d::Zero(), o_c_ = Eigen::Vector2d::Zero();
  std::array<Eigen::Vector2d, 2> shift_{};
  std::array<Eigen::Vector2d, 2> ankle_zmp_{};  ///< z of each foot (world x-y), 0 once it lifts
  Eigen::Vector2d target_ = Eigen::Vector2d::Zero();  ///< landing shift of the current swing
  int swing_step_ = -1;  ///< plan step of the current swing
  bool active_ = false;  ///< re-planning from the estimate in this swing
  double clock_ = 0.0;     ///< real time since reset [s]
  double advance_ = 0.0;   ///< pattern time - real time [s]
  double deadline_ = -1.0; ///< real time of the adapted touch-down, < 0: the plan's
  int landed_ = -1;        ///< foot of an adapted swing whose landing is not taken yet
  int recover_ = -1;       ///< foot of the adapted swing whose weight transfer is re-planned
  bool second_ = false;    ///< this swing follows an adapted one (its timing is adapted)
  bool transfer_active_ = false;  ///< the weight transfer is re-planned from the estimate
  int reanchors_ = 0;
  AdaptedLanding landing_;
};

}  // namespace runner
}  // namespace walk
