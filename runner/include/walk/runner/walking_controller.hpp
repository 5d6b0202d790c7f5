#pragma once
/// \file
/// `walking`: a position-controlled biped walking a footstep plan in walk-sim.
///
///   footstep plan -> PatternGenerator (preview | dcm): CoM, ZMP, DCM, feet, support phases
///   sensors -> StateObserver -> stabilizer (zmp_admittance | dcm_feedback | hip_strategy) on
///   the pattern's reference -> CoM target (ZMP tracking) -> whole-body IK with the pattern's feet (swing
///   trajectories; foot admittance on the stance feet) -> joint position servos.
///
/// At reset the plan (controller.config.plan: a plan file, default the built-in 10 steps of
/// 0.2 m; optionally only its first `steps` steps) is moved onto the robot: its initial feet's
/// midpoint and heading to those of the robot's soles (walk::transformed), its CoM height to the
/// robot's measured CoM height above the soles; the generator is built and the pattern computed
/// once (allocations happen here). Pattern time starts at the first sample.
///
/// Per tick at pattern time t (linear interpolation between the pattern's samples of period T,
/// the last sample held after the end):
///  - reference: CoM position and velocity, the ZMP of the pattern's CoM motion, its DCM;
///  - sole targets: the pattern's foot pose (x, y, z above the initial sole height, yaw) and
///    the plan's sole pitch (Footstep::pitch: the stance foot's; a swing foot turns from its
///    lift-off pitch to its landing pitch along a smoothstep of the swing); the plan's step
///    heights (Footstep::z) are heights above the initial soles, so stairs and slopes are
///    walked from the plan alone, never from the simulator's terrain;
///  - CoM height: the pattern's, which follows the plan's mean support height, above the
///    initial soles;
///  - touch-down: a planned swing foot that already carries more than touchdown_force in the
///    second half of its swing (early contact) is not lowered further; a foot planned in
///    contact that carries less in double support (late contact) keeps descending at
///    touchdown_speed, from touchdown_delay after the planned touch-down and at most
///    touchdown_depth below the pattern, until it does. The height
///    where a foot found the ground is kept through its stance (on uneven ground a sole pushed
///    back to the plan's height would lift the robot or leave a foot hanging) and fades out
///    over the first half of its next swing; each sole starts at its own initial height;
///  - footholds (touchdown.foothold): once a landed foot carries touchdown_force in double
///    support, its target moves (x, y, yaw; blended in over foothold_blend) to where it stands
///    relative to the other stance foot's target, from the encoders alone: T_k = T_o (S_o^-1 S_k)
///    with S the estimated sole poses, whose relative transform does not depend on the
///    estimated base. The servos' landing error of a step then stays that step's: it is not
///    pressed out of the legs in double support (which made the trailing foot slip as it
///    unloaded) nor carried into the next steps. The correction fades over the first half of
///    the foot's next swing, which lands on the plan;
///  - landing compliance (sole_compliance, sole_compliance.hpp): from a foot's touch-down until
///    the other foot lifts off (at most the plan's double support time), its sole target turns
///    about the measured centre of pressure towards the side that hangs while that CoP lies on
///    the sole's rim (half the sole from its centre), and otherwise follows the sole's measured
///    tilt (beyond 10 mrad; less is level ground); the settled orientation is held through the
///    stance and turned back over the first half of the next swing. On uneven ground the plan
///    does not know (a tile edge under the sole, an incline planned with level soles) the sole
///    then rests on the ground instead of on one rim, and the stiff ankle does not tip the
///    robot over that rim once the sole carries it alone;
///  - stance anchoring (stance_anchor): each tick the observed state is moved horizontally by
///    the mean offset from the estimated stance soles (in contact, foothold measured) to their
///    targets (StateObserver::translate), after the step adaptation layer; the stabilizer sees
///    the CoM, DCM and ZMP relative to the feet it commands, free of the odometry's drift;
///  - tilt compensation (tilt_compensation): the reference's LIPM acceleration g / z_c (c - p)
///    is the orientation filter's expected acceleration of the next tick
///    (EstimatorInput::expected_acceleration), so the step-to-step CoM acceleration is not
///    taken for a tilt of the base;
///  - base target: upright, the mean heading of the two sole targets;
///  - joint velocity references: the rate of the IK solution, (q_k - q_k-1) / dt;
///  - feed-forward torques tau = g_q - sum J_q^T w of the measured (filtered) wrenches of the
///    feet in contact at the estimated configuration (contact_torques.hpp), so that the stiff
///    servos do not sag under the load (off with feedforward: false).
///  - CoM target: the stabilizer's for a CoM-command stabilizer (zmp_admittance); for a
///    ZMP-command one (dcm_feedback, hip_strategy) Choi's CoM-ZMP admittance about the pattern
///    towards the stabilizer's desired ZMP (key zmp_tracking, zmp_tracking.hpp).
/// Everything else (stabilizer, IK, the failure rules) is as in `balance`
/// (position_balance_controller.hpp), except that the stance feet's admittance is off unless
/// enabled (WalkingConfig::layer); in addition the walk
/// fails when the estimated CoM is farther than tracking_limit from the pattern's CoM, relative
/// to the planned stance feet.
///
/// Step adaptation (controller.config.step_adaptation: {enabled: true, ...}, default off;
/// step_adaptation_layer.hpp): from the estimated DCM, the swing foot's landing is moved when
/// the stance ankle cannot hold the DCM error (inside the capture region and the kinematic
/// limits), and the references are re-planned from there; off, the plan is walked unchanged.
///
/// Published references (log columns ref_*): com_x, com_y, com_z (desired CoM), zmp_x, zmp_y
/// (desired ZMP), zmp_ref_x, zmp_ref_y (pattern ZMP), zmp_meas_x, zmp_meas_y (measured),
/// dcm_ref_x, dcm_ref_y, dcm_est_x, dcm_est_y, r_foot_x, r_foot_y, r_foot_z, l_foot_x,
/// l_foot_y, l_foot_z (sole targets), support (0 double, 1 right, 2 left: planned),
/// r_sole_roll, r_sole_pitch, l_sole_roll, l_sole_pitch (landing compliance offsets [rad]),
/// r_cop_x, r_cop_y, l_cop_x, l_cop_y (measured CoP in each sole's frame, 0 out of contact).

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "walk/core/robot/robot_model.hpp"
#include "walk/core/robot/whole_body_ik.hpp"
#include "walk/planners/footstep_plan.hpp"
#include "walk/planners/pattern_generator.hpp"
#include "walk/planners/step_schedule.hpp"
#include "walk/runner/contact_torques.hpp"
#include "walk/runner/foot_admittance.hpp"
#include "walk/runner/position_layer.hpp"
#include "walk/runner/position_stabilizer.hpp"
#include "walk/runner/sole_compliance.hpp"
#include "walk/runner/state_observer.hpp"
#include "walk/runner/step_adaptation_layer.hpp"
#include "walk/runner/zmp_tracking.hpp"
#include "walk/sim/controller.hpp"

namespace walk::runner {

/// The plan moved onto a robot's feet: its initial feet's midpoint and mean heading onto those
/// of the soles `right`, `left` (world poses; walk::transformed), and its CoM height set to
/// com_height. Used by the controller (estimated soles) and by scoring (true soles).
FootstepPlan alignPlan(const FootstepPlan& plan, const Eigen::Isometry3d& right,
                       const Eigen::Isometry3d& left, double com_height);

/// Configuration of the `walking` controller (scenario key controller.config).
struct WalkingConfig {
  /// Footstep plan file (key plan): absolute, or relative to the scenario's folder, then to
  /// walk's data (walk::dataPath). Empty: the built-in default plan.
  std::string plan;
  /// Where relative plan paths are looked for first (the scenario's folder; set by loading).
  std::string plan_folder;
  /// Only the first `steps` steps of the plan (key steps, >= 1); 0: all.
  int steps = 0;
  /// Key `straight: {steps, step_length, cadence, double_support_fraction}`: instead of a plan
  /// file, walk::straightFootstepPlan(steps, step_length, 0.2 m feet apart) with step time
  /// 1 / cadence [steps/s] split into double support (the fraction) and single support (the
  /// rest). For sweeps: the largest cadence that still walks is the shortest step time.
  bool straight = false;
  int straight_steps = 10;
  double straight_step_length = 0.2;
  double straight_cadence = 1.0;
  double straight_double_support_fraction = 0.2;
  /// Pattern generator (key generator: preview | dcm).
  std::string generator = "preview";
  /// Key `stabilizer` (position_stabilizer.hpp), default dcm_feedback.
  PositionStabilizerConfig stabilizer = [] {
    PositionStabilizerConfig s;
    s.type = "dcm_feedback";
    return s;
  }();
  StateObserverConfig observer;
  /// The joint layer's keys (position_layer.hpp): foot_admittance, max_com_offset, servo. Unlike
  /// in `balance`, the stance feet's admittance is off unless foot_admittance.enabled is true,
  /// for every stabilizer: on the shipped biped it turns the stance sole while the other foot
  /// lands (landings 4 cm and 2 degrees off with dcm_feedback, against 4 mm without).
  PositionLayerConfig layer;
  /// How a ZMP-command stabilizer's desired ZMP becomes the CoM target (key zmp_tracking,
  /// zmp_tracking.hpp).
  ZmpTrackingConfig zmp_tracking;
  /// Gravity feed-forward from the measured foot wrenches (key feedforward, contact_torques.hpp).
  bool feedforward = true;
  /// Largest horizontal distance of the estimated CoM from the pattern's CoM, both relative to
  /// the mean of the planned stance soles (estimated and planned), [m] (key tracking_limit,
  /// > 0): beyond it the robot has lost its pattern and the controller stops with Failed (a walk
  /// that merely does not fall is not a walk of the plan).
  double tracking_limit = 0.05;
  /// Touch-down detection (key touchdown: {force, speed, depth, delay}).
  double touchdown_force = 40.0;  ///< [N] (> 0)
  double touchdown_speed = 0.1;   ///< [m/s] (> 0)
  double touchdown_depth = 0.03;  ///< [m] (>= 0)
  /// [s] (>= 0): a late contact starts descending only this long after the planned touch-down
  /// (a foot that lands on time but lags its target by a millimetre is not pressed down).
  double touchdown_delay = 0.03;
  /// Foothold re-anchoring (key touchdown.foothold): once a landed foot carries
  /// touchdown_force in double support, its target is moved (x, y, yaw) to where it stands
  /// relative to the other stance foot's target, measured by the encoders alone (the sole
  /// poses' relative transform does not depend on the estimated base). Without it the servos'
  /// landing error of each step stays in the commanded feet: the legs are pressed against each
  /// other in double support, the trailing foot slips when it unloads, and the landings drift
  /// from the plan step after step.
  bool touchdown_foothold = true;
  /// Time constant [s] (0..1) of the first-order blend from the planned to the measured
  /// foothold (key touchdown.foothold_blend).
  double touchdown_foothold_blend = 0.05;
  /// Stance anchoring (key stance_anchor): the observed state is moved horizontally, each
  /// tick, by the mean offset from the estimated stance soles to their targets (feet in
  /// contact whose foothold is measured), so that the stabilizer sees the CoM, DCM and ZMP
  /// relative to the feet it commands. Without it the estimator's horizontal drift (about
  /// 4 cm over the 8 steps of 0.3 m) moves the CoM away from the feet by as much.
  bool stance_anchor = true;
  /// Tilt compensation (key tilt_compensation): the pattern's CoM acceleration of the last
  /// tick, g / z_c (c - p) horizontally (LIPM), is given to the orientation filter as the
  /// base's expected acceleration. Without it the filter takes the CoM's step-to-step
  /// acceleration for a tilt: 0.01-0.02 rad of pitch and roll error while walking, which puts
  /// the estimated CoM 1-2 cm off the feet.
  bool tilt_compensation = true;
  /// Sole compliance of the stance feet (key sole_compliance, sole_compliance.hpp): a sole
  /// whose centre of pressure reaches its rim turns about it onto the ground it rests on.
  SoleComplianceConfig sole_compliance;
  /// Online step adaptation for push recovery (key step_adaptation, default off).
  StepAdaptationConfig step_adaptation;
};

/// Strict loading of controller.config (every key optional).
void load(const ConfigNode& node, WalkingConfig& config);

class WalkingController final : public sim::Controller {
 public:
  explicit WalkingController(const WalkingConfig& config = {});
  ~WalkingController() override;
  std::string name() const override { return "walking"; }
  void reset(const sim::ControllerContext& context, const sim::SensorData& sensors) override;
  sim::ControlStatus update(const sim::SensorData& sensors, sim::JointCommand& command) override;
  std::vector<std::string> referenceNames() const override;
  const Eigen::VectorXd& references() const override { return references_; }
  std::string failureMessage() const override { return failure_; }

  /// The plan as loaded (before alignPlan) and as walked (moved onto the estimated feet).
  const FootstepPlan& loadedPlan() const { return loaded_plan_; }
  const FootstepPlan& plan() const { return plan_; }
  const PatternGenerator& generator() const { return *generator_; }
  const StateObserver& observer() const { return *observer_; }
  /// The step adaptation layer, or null when step_adaptation is off.
  const StepAdaptationLayer* stepAdaptation() const { return adaptation_.get(); }

 private:
  sim::ControlStatus fail(const char* why);
  // Pattern sample interpolation at time t: fills input_.reference, sole_targets_, support_.
  void sampleReference(double t);
  // Foot k carries more than touchdown_force (filtered normal force).
  bool touchedDown(const ObservedState& s, std::size_t k) const;
  // Measures the foothold correction of a foot loaded in double support (touchdown.foothold);
  // a stance foot in contact keeps its target as its foothold when footholds are off, or when
  // it is still unmeasured in single support.
  void anchorFootholds(const ObservedState& s);
  // Mean offset from the estimated stance soles (in contact, foothold measured) to their
  // targets; none when no such foot (stance_anchor).
  std::optional<Eigen::Vector2d> anchorOffset(const ObservedState& s) const;

  WalkingConfig config_;
  FootstepPlan loaded_plan_, plan_;
  std::unique_ptr<RobotModel> model_;
  std::unique_ptr<PatternGenerator> generator_;
  std::unique_ptr<StepSchedule> schedule_;
  std::unique_ptr<StateObserver> observer_;
  std::unique_ptr<Stabilizer> stabilizer_;
  std::unique_ptr<WholeBodyIk> ik_;
  std::unique_ptr<FootAdmittance> feet_admittance_;
  std::unique_ptr<SoleCompliance> sole_compliance_;
  std::unique_ptr<ContactTorques> contact_torques_;
  std::unique_ptr<RobotData> ff_data_;
  std::unique_ptr<StepAdaptationLayer> adaptation_;
  std::array<Eigen::Vector2d, 2> sole_xy_{};  ///< estimated soles (x, y) for adaptation
  std::array<bool, 2> sole_contact_{};
  std::array<int, 2> sole_frames_{};
  std::array<ContactWrench, 2> ff_wrenches_{};
  std::unique_ptr<ZmpTracking> zmp_tracking_;  ///< for a ZMP-command stabilizer
  double dt_ = 1e-3, t0_ = 0.0, ground_ = 0.0;
  StabilizerInput input_;
  StabilizerOutput output_;
  std::array<Eigen::Vector2d, kStabilizerMaxFeet> sole_size_{};
  std::vector<Eigen::Isometry3d> sole_targets_, feet_;
  std::array<double, 2> swing_fraction_{};  ///< progress of each foot's swing (0..1), -1 stance
  std::array<double, 2> hold_height_{};     ///< z (above ground) where an early contact stopped
  std::array<bool, 2> holding_{};
  std::array<bool, 2> swinging_{};
  /// Sole height correction from touch-down (early contact > 0, late contact < 0), kept through
  /// the stance; its value at lift-off fades out over the first half of the next swing.
  std::array<double, 2> height_offset_{}, liftoff_offset_{};
  /// Planar foothold correction (x, y, yaw) of each sole target: where a landed foot is,
  /// measured from the other stance foot, minus where the pattern puts it; kept through the
  /// stance and faded out over the first half of the next swing, like the height correction.
  /// foothold_goal_ is the measured correction, foothold_offset_ the one applied (blended in).
  std::array<Eigen::Vector3d, 2> foothold_offset_{}, foothold_goal_{}, liftoff_foothold_{};
  std::array<bool, 2> anchored_{};  ///< the stance foot's foothold correction is measured
  /// The foot is settling onto the ground (sole_compliance): from its touch-down (or the
  /// start) until the other foot lifts off.
  std::array<bool, 2> settling_{};
  Eigen::Vector2d anchor_ = Eigen::Vector2d::Zero();  ///< last stance anchoring offset
  Eigen::Vector3d expected_acceleration_ = Eigen::Vector3d::Zero();  ///< tilt_compensation
  int support_ = 0;
  int phase_hint_ = 0;
  Eigen::Isometry3d base_target_ = Eigen::Isometry3d::Identity();
  Eigen::VectorXd q_;
  sim::JointCommand command_;
  Eigen::VectorXd references_;
  std::string failure_;
  bool failed_ = false;
};

}  // namespace walk::runner
