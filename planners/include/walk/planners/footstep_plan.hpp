#pragma once
/// \file
/// Footstep plan of a biped walk: model and controller parameters, step timing and the steps.
///
/// YAML format (every key required; unknown keys, non-finite numbers and inconsistent values
/// are errors naming the key path; see planners/plans/default.yaml):
///
/// \code{.yaml}
///   com_height: 0.8            # z_c, CoM height above the ground [m], > 0
///   gravity: 9.81              # g [m/s^2], > 0
///   sample_period: 0.005       # T [s], > 0
///   preview_horizon: 1.6       # preview length [s] (or preview_samples: 320, exactly one;
///                              # a null value counts as absent)
///   weights: {qe: 1.0, qx: [0.0, 0.0, 0.0], r: 1.0e-6}  # preview-control cost weights
///   timing:
///     single_support: 0.8          # swing time of one step [s]
///     double_support: 0.2          # weight transfer before each step and after the last [s]
///     initial_double_support: 1.6  # standing time before the first weight transfer [s]
///     final_double_support: 2.0    # standing time after the last weight transfer [s]
///   swing_height: 0.05         # apex of the swing foot above the higher end point [m], >= 0
///   sole: {length: 0.22, width: 0.12}  # sole rectangle centred on the foot position [m]
///   initial_feet:              # where the robot stands at t = 0
///     right: {position: [0.0, -0.1], yaw: 0.0}
///     left: {position: [0.0, 0.1], yaw: 0.0}
///   steps:                     # in walking order; the feet alternate
///     - {foot: right, position: [0.2, -0.1], yaw: 0.0}
///     - {foot: left, position: [0.4, 0.1], yaw: 0.0}
///     - {foot: right, position: [0.6, -0.1], yaw: 0.0, z: 0.05}  # optional sole height
///     - {foot: left, position: [0.8, 0.1], yaw: 0.0, z: 0.07, pitch: -0.0873}  # and pitch
/// \endcode
///
/// Positions are the sole centres in the world frame [m], yaw the foot heading about world z
/// [rad]. A step's optional `z` is the height of its sole centre above the plan's ground, the
/// plane of the initial feet (z = 0), and its optional `pitch` the sole's pitch about its own
/// lateral axis (FootPose::pitch; toe up on ground rising ahead is negative); absent they are
/// 0, so 2-D plans load unchanged, and they are written only when non-zero. The generators plan the CoM and ZMP on the horizontal plane; the
/// swing foot's apex lies swing_height above the higher of lift-off and touch-down, and the CoM
/// height follows the mean support height (foot_trajectory.hpp). Timeline: stand for initial_double_support with the ZMP at the
/// centre of the feet; for each step a double support of double_support (ZMP moves linearly
/// to the stance foot) then a single support of single_support (ZMP at the stance foot, the
/// other foot swings to the step); finally a double support of double_support (ZMP moves to the
/// centre of the final feet) and final_double_support of standing.

#include <Eigen/Core>
#include <string>
#include <vector>

namespace walk {

class ConfigNode;
class ConfigWriter;

/// Biped legs: right = 0, left = 1 (DESIGN.md).
enum class Foot { Right = 0, Left = 1 };

/// Name of a foot in plans and output ("right", "left").
const char* footName(Foot foot);

/// Pose of a flat foot on the ground.
struct FootPose {
  /// Sole centre in the world frame (x, y) [m]; the sole lies on z = 0.
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  /// Heading about world z [rad].
  double yaw = 0.0;
  /// Sole height above the plan's ground [m] (0 for the initial feet).
  double z = 0.0;
  /// Sole pitch [rad]: the rotation about the sole's own lateral (y) axis after its heading,
  /// right-handed (toe down > 0); a sole on ground rising along its heading by angle a has
  /// pitch -a (0 for the initial feet).
  double pitch = 0.0;
};

/// One footstep: which foot lands where.
struct Footstep {
  /// The foot that swings and lands.
  Foot foot = Foot::Right;
  /// Landing sole centre (x, y) in the world frame [m].
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  /// Landing heading about world z [rad].
  double yaw = 0.0;
  /// Landing sole height above the plan's ground [m] (key z, optional, default 0).
  double z = 0.0;
  /// Landing sole pitch [rad] (key pitch, optional, default 0, |pitch| <= kMaxPitch): see
  /// FootPose::pitch. Only the foot's orientation: the pattern's ZMP stays on the plan's
  /// ground plane.
  double pitch = 0.0;
};

/// Durations of the phases of the walk [s].
struct StepTiming {
  /// Single support: the swing time of one step [s], > 0.
  double single_support = 0.8;
  /// Double support: the weight transfer before each step and after the last one [s], > 0.
  double double_support = 0.2;
  /// Standing time at the start, before the first weight transfer [s], > 0. A robot that
  /// starts at rest needs about the preview horizon here, or the first transfer already
  /// lies within the horizon and the start-up costs a large ZMP error.
  double initial_double_support = 1.6;
  /// Standing time at the end, after the weight returned to the centre of the feet [s], > 0;
  /// long enough for the CoM to come to rest over the final ZMP.
  double final_double_support = 2.0;
};

/// Weights of the preview-control cost (walk/planners/preview_control.hpp).
struct PreviewWeights {
  /// Qe on the squared ZMP error [1/m^2], > 0.
  double qe = 1.0;
  /// Diagonal of Qx on the CoM state increments [x, xd, xdd], each >= 0.
  Eigen::Vector3d qx = Eigen::Vector3d::Zero();
  /// R on the squared jerk increment, > 0.
  double r = 1e-6;
};

/// Sole rectangle centred on the foot position, axes along the foot heading [m].
struct SoleSize {
  /// Length along the foot x axis [m], > 0.
  double length = 0.22;
  /// Width along the foot y axis [m], > 0.
  double width = 0.12;
};

/// Physical ranges of a plan, checked by validate() and load(): beyond them the pattern
/// arithmetic overflows or the arrays cannot be allocated.
struct FootstepPlanLimits {
  static constexpr double kMinComHeight = 0.01;    ///< [m]
  static constexpr double kMaxComHeight = 100.0;   ///< [m]
  static constexpr double kMaxGravity = 1e3;       ///< [m/s^2]
  static constexpr double kMaxSamplePeriod = 1.0;  ///< [s]
  static constexpr double kMaxPhase = 1e4;         ///< longest phase duration [s]
  static constexpr double kMaxCoordinate = 1e4;    ///< foot positions, swing height, sole [m]
  static constexpr double kMaxYaw = 1e3;           ///< foot headings [rad]
  static constexpr double kMaxPitch = 0.5;         ///< sole pitch [rad]
  static constexpr double kMaxSamples = 1e7;       ///< samples of the whole pattern
  static constexpr int kMaxPreviewSamples = 100000;  ///< preview horizon N
};

/// A complete footstep plan (defaults: the built-in default plan without its steps).
/// Ranges: FootstepPlanLimits.
struct FootstepPlan {
  /// CoM height z_c above the ground [m], > 0.
  double com_height = 0.8;
  /// Gravity g [m/s^2], > 0.
  double gravity = 9.81;
  /// Sample period T of the pattern [s], > 0.
  double sample_period = 0.005;
  /// Preview horizon [s] (used when preview_samples is 0), >= T.
  double preview_horizon = 1.6;
  /// Preview horizon in samples; 0 means round(preview_horizon / T).
  int preview_samples = 0;
  /// Preview-control cost weights.
  PreviewWeights weights;
  /// Phase durations.
  StepTiming timing;
  /// Apex height of the swing foot above the higher of lift-off and touch-down [m], >= 0.
  double swing_height = 0.05;
  /// Sole size, used to reject overlapping feet.
  SoleSize sole;
  /// Pose of the right foot at t = 0.
  FootPose initial_right{Eigen::Vector2d(0.0, -0.1), 0.0};
  /// Pose of the left foot at t = 0.
  FootPose initial_left{Eigen::Vector2d(0.0, 0.1), 0.0};
  /// The steps in walking order (feet alternate), at least one.
  std::vector<Footstep> steps;

  /// Preview horizon N in samples.
  int previewSamples() const;
  /// Total duration of the walk [s].
  double duration() const;
};

/// The built-in default plan: 10 steps forward of 0.2 m (right foot first), single support
/// 0.8 s, double support 0.2 s, feet 0.2 m apart, CoM height 0.8 m, T = 5 ms, 1.6 s preview.
FootstepPlan defaultFootstepPlan();

/// Straight walk of `steps` steps of `length` [m] along x, feet `width` apart, right foot first,
/// with the default timing and parameters.
FootstepPlan straightFootstepPlan(int steps, double length, double width);

/// Throws walk::Error "footstep plan: key '<path>': <what is wrong>" for the first inconsistency:
/// non-positive or non-finite parameters, a phase shorter than one sample, feet that do not
/// alternate, soles that overlap (initial feet, or a landing foot and the stance foot).
void validate(const FootstepPlan& plan);

/// Strict YAML loading (walk::ConfigNode convention, found by argument-dependent lookup):
/// every key required, errors name file, line and key path. Runs the checks of validate().
void load(const ConfigNode& node, FootstepPlan& plan);
/// Writes the plan in the YAML format above.
void save(ConfigWriter& writer, const FootstepPlan& plan);

/// Loads a plan file (or the built-in default when `path` is empty) and applies command-line
/// overrides "key.path=value" (e.g. "timing.single_support=0.7", "steps[2].position=[0.5, 0.1]")
/// before the strict loading. Throws walk::Error naming the file, key and value.
FootstepPlan loadFootstepPlan(const std::string& path,
                              const std::vector<std::string>& overrides = {});

/// The plan as YAML text (what --dump-plan prints); loading it gives the same plan.
std::string footstepPlanToYaml(const FootstepPlan& plan);

/// The plan moved by the planar rigid motion p -> R(angle) p + offset (yaws + angle).
FootstepPlan transformed(const FootstepPlan& plan, const Eigen::Vector2d& offset, double angle);

}  // namespace walk
