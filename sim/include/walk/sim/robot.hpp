#pragma once
/// \file
/// A robot built in a World from a URDF: ODE bodies, joints, collision shapes, actuators.
///
/// Construction (URDF -> ODE):
///   - one ODE body per moving link, placed at the link's centre of mass with the link's
///     orientation; links attached by fixed joints are merged into their parent body (mass,
///     CoM and inertia combined by the parallel-axis theorem, collision shapes carried along);
///   - revolute joints become hinges with position stops [lower, upper] (ODE reads a hinge
///     angle wrapped into one turn; the stops are re-expressed in it whenever the turns
///     between it and the unwrapped q change, so ranges wider than +-pi and overshoots past
///     pi hold), continuous joints hinges without stops, prismatic joints sliders with stops;
///     a servo without an effort limit is bounded by its explicit PD torque at a stop (where
///     ODE applies the motor's bound as a plain torque);
///   - collision boxes, spheres, cylinders and capsules (a `<capsule radius length>` element,
///     `length` the cylindrical part, as Gazebo writes it) at their URDF offsets; meshes have no
///     collision shape;
///   - a floating base (free body) or a fixed base (welded to the world at the base pose).
/// The robot's geometry collides with the terrain and free bodies, never with itself.
///
/// Joint coordinates q (n x 1) follow the document order of the URDF's non-fixed <joint>
/// elements, as walk::RobotModel does. Positions are unwrapped (continuous joints count turns).
///
/// Actuation, evaluated at every simulation step from the last JointCommand:
///   Servo:  tau = kp (q_ref - q) + kd (qd_ref - qd) + tau_ff, the PD part realised as an
///           implicit ODE joint motor (target velocity qd_ref + kp/(h kp + kd) (q_ref - q),
///           CFM 1/(h kp + kd), force bound effort - |tau_ff|), stable for any gains;
///   Torque: tau = sat(tau_ff + kp (q_ref - q) + kd (qd_ref - qd)), evaluated explicitly with
///           the joint state at the start of the step (an explicit PD, like a motor driver).
///           Explicit damping is stable only for kd h < 2 I_eff, I_eff the inertia of the
///           mode the joint drives: the standing biped stands with kd = 30 N m s/rad at
///           h = 1 ms and falls with the servo scenarios' kd = 300 (it stands with kd = 300 at
///           h = 0.1 ms); tests/sim/test_torque_actuation.cpp.
/// Both are saturated at the URDF effort limit (a missing or zero effort means unlimited).
/// URDF <dynamics damping> adds -d qd; <dynamics friction> adds Coulomb friction (torque mode).
///
/// Warm start (WorldConfig::warm_start = b > 0): before each step every hinge applies b times
/// its constraint wrench of the last step as external forces in the current geometry (force
/// f at each body's anchor, +f on the child and -f on the parent; torque perpendicular to the
/// current axis; motor torque tau_m along it, at most half the motor's force bound), and the
/// motor row is shifted to match: bound fmax - |tau_m|, target velocity lowered by
/// CFM tau_m (the row reads qd_new = target - CFM tau). This lies in the span of the joint's
/// constraint rows, so the solver computes only the change; an exact (Dantzig) solve is
/// unchanged, QuickStep's sweeps start near the answer. No motor warm start within
/// 0.02 rad (or m) of a stop, where ODE shares the stop and motor row.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "walk/core/robot/robot_model.hpp"
#include "walk/sim/world.hpp"

namespace walk::sim {

/// How the joints turn commands into torques (see the file comment).
enum class ActuatorMode { Servo, Torque };

/// Name in scenario files ("servo", "torque") and back; the latter throws walk::Error.
std::string actuatorModeName(ActuatorMode mode);
ActuatorMode actuatorModeFromName(const std::string& name);

/// Joint-level command, held between control updates (all n x 1, joint order of the robot).
struct JointCommand {
  Eigen::VectorXd tau;  ///< feedforward torque / force [N m or N]
  Eigen::VectorXd q;    ///< position reference [rad or m]
  Eigen::VectorXd qd;   ///< velocity reference [rad/s or m/s]
  Eigen::VectorXd kp;   ///< position gain [N m/rad or N/m] (>= 0)
  Eigen::VectorXd kd;   ///< velocity gain [N m s/rad or N s/m] (>= 0)
  /// Zero torque, zero gains, references at `q_ref` (size n).
  static JointCommand zero(const Eigen::VectorXd& q_ref);
};

/// What to build and where.
struct RobotConfig {
  /// Path of the URDF file (ignored when urdf_xml is not empty).
  std::string urdf;
  /// URDF text; `urdf` then only names it in messages.
  std::string urdf_xml;
  /// Floating base (free) or fixed base (welded to the world at base_pose).
  BaseType base = BaseType::Floating;
  /// Initial world pose of the base link frame.
  Eigen::Isometry3d base_pose = Eigen::Isometry3d::Identity();
  /// Initial linear velocity of the base link origin and angular velocity, world [m/s, rad/s].
  Eigen::Vector3d base_linear_velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d base_angular_velocity = Eigen::Vector3d::Zero();
  /// Initial joint positions (n x 1); empty means all zero.
  Eigen::VectorXd q;
  /// Initial joint velocities (n x 1); empty means all zero.
  Eigen::VectorXd qd;
  /// Links whose contact wrench is measured (foot force/torque sensors at the link frame).
  std::vector<std::string> feet;
  /// Actuation of every joint.
  ActuatorMode actuation = ActuatorMode::Servo;
  /// Model error: link name -> factor in (0, kMaxMassScale] multiplying that link's mass and
  /// its rotational inertia about its own CoM (the CoM stays where the URDF puts it), in the
  /// simulated robot only. A controller that loads the URDF has the nominal model, wrong by
  /// the factor. Unknown link names are an error naming `robot.mass_scale.<link>`.
  std::map<std::string, double> mass_scale;
};

/// Largest factor of RobotConfig::mass_scale.
inline constexpr double kMaxMassScale = 100.0;

/// Physical ranges of a robot's initial state (a joint at 1.8e308 rad makes ODE assert).
/// Largest |q_i| [rad or m] and |qd_i| [rad/s or m/s].
inline constexpr double kMaxJointPosition = 1e3;
inline constexpr double kMaxJointVelocity = 1e4;
/// Largest base coordinate [m], base linear speed [m/s] and angular speed [rad/s].
inline constexpr double kMaxBasePosition = 1e4;
inline constexpr double kMaxBaseLinearVelocity = 1e3;
inline constexpr double kMaxBaseAngularVelocity = 1e4;

/// Throws walk::Error naming the scenario key (robot.joints[i], robot.base_position, ...) when
/// the initial state is out of the ranges above or the base rotation is not a rotation.
void validate(const RobotConfig& config);

/// Wrench the ground applies to a foot, at the foot (sole) frame origin, in sole coordinates.
struct FootWrench {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   ///< [N]
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();  ///< about the sole origin [N m]
  int contacts = 0;                                  ///< contact points this step
};

/// Velocity of a frame: linear velocity of its origin and angular velocity, world axes.
struct Twist {
  Eigen::Vector3d linear = Eigen::Vector3d::Zero();   ///< [m/s]
  Eigen::Vector3d angular = Eigen::Vector3d::Zero();  ///< [rad/s]
};

/// A simulated robot. Lives inside one World (which must outlive it); not copyable.
class Robot {
 public:
  /// Parses the URDF and builds the bodies, joints and shapes at the initial state.
  /// Throws walk::Error naming the file and the problem (unreadable file, invalid URDF,
  /// unsupported joint type, unknown foot link, wrong size of q).
  Robot(World& world, const RobotConfig& config);
  ~Robot();
  Robot(const Robot&) = delete;
  Robot& operator=(const Robot&) = delete;

  const RobotConfig& config() const;
  /// The world the robot lives in.
  const World& world() const;
  const std::string& name() const;
  /// Number of joints n.
  int nq() const;
  const std::vector<std::string>& jointNames() const;
  /// Index of a joint by name; throws walk::Error when unknown.
  int jointIndex(const std::string& name) const;
  /// Effort limits (n x 1), +inf where unlimited.
  const Eigen::VectorXd& effortLimits() const;
  /// Lower and upper position limits (n x 1), +-inf where unlimited.
  const Eigen::VectorXd& lowerLimits() const;
  const Eigen::VectorXd& upperLimits() const;
  /// Every URDF link name; index into linkPose() and friends.
  const std::vector<std::string>& linkNames() const;
  /// Index of a link by name; throws walk::Error when unknown.
  int linkIndex(const std::string& name) const;
  /// Name of the base (root) link.
  const std::string& baseLink() const;
  /// Number of ODE bodies (moving links after merging fixed joints).
  int bodyCount() const;

  /// Places the robot: base pose and twist (base link origin, world), joints q and qd.
  /// Empty q / qd mean zeros; a fixed base is re-welded at `base`. Throws on wrong sizes.
  void setState(const Eigen::Isometry3d& base, const Eigen::VectorXd& q,
                const Eigen::Vector3d& base_linear = Eigen::Vector3d::Zero(),
                const Eigen::Vector3d& base_angular = Eigen::Vector3d::Zero(),
                const Eigen::VectorXd& qd = Eigen::VectorXd());

  /// The command applied from the next step on (copied; sizes must be n, else ignored and
  /// false returned). Never throws, never allocates.
  bool setCommand(const JointCommand& command);
  const JointCommand& command() const;

  /// Joint positions and velocities after the last step (or setState) (n x 1).
  const Eigen::VectorXd& jointPositions() const;
  const Eigen::VectorXd& jointVelocities() const;
  /// Actuator torques of the last step (n x 1): servo motor + feedforward, or the saturated
  /// explicit torque; joint-stop torques are included for servo joints at a stop.
  const Eigen::VectorXd& jointTorques() const;

  /// World pose of link `link`.
  Eigen::Isometry3d linkPose(int link) const;
  /// Twist of link `link` (origin velocity and angular velocity, world).
  Twist linkTwist(int link) const;
  /// Base link pose and twist (ground truth).
  Eigen::Isometry3d basePose() const;
  Twist baseTwist() const;
  /// Acceleration of the origin of `link` over the last step, (v_k - v_{k-1}) / h, world
  /// [m/s^2]; zero right after setState(). Only tracked for links passed to trackAcceleration().
  Eigen::Vector3d linkAcceleration(int link) const;
  /// Starts tracking the acceleration of link `link` (e.g. the IMU link).
  void trackAcceleration(int link);

  /// Total mass [kg], whole-body CoM [m], its velocity [m/s] and linear momentum [kg m/s],
  /// world coordinates (sums over the ODE bodies; with RobotConfig::mass_scale applied).
  double totalMass() const;
  /// Total mass the URDF gives [kg], before RobotConfig::mass_scale (what a controller's model
  /// of the robot has).
  double urdfMass() const;
  Eigen::Vector3d centerOfMass() const;
  Eigen::Vector3d centerOfMassVelocity() const;
  Eigen::Vector3d linearMomentum() const;

  /// Foot names (RobotConfig::feet) and the wrench on each during the last step.
  const std::vector<std::string>& feet() const;
  /// Link index of foot `foot`.
  int footLink(int foot) const;
  FootWrench footWrench(int foot) const;
  /// Total contact force on all foot bodies during the last step, world [N].
  Eigen::Vector3d totalFootForce() const;

  /// Link index of the body frame of the first ODE body (in body order) that touched the
  /// terrain during the last step and is not the body of a foot (RobotConfig::feet, with
  /// the links merged into it by fixed joints), or -1 if only foot bodies did. Never throws,
  /// never allocates.
  int nonFootTerrainContact() const;

  /// Adds a force (world, [N]) at `point` in link `link`'s frame [m] for the next step.
  void addForce(int link, const Eigen::Vector3d& force, const Eigen::Vector3d& point);

  /// True if every body position, velocity and orientation is finite, |p| <= max_position,
  /// |v| <= max_velocity and |omega| <= max_angular_velocity; otherwise fills `what` (if not
  /// null) with the first offending body and quantity. Never throws.
  bool stateIsSane(double max_position, double max_velocity, double max_angular_velocity,
                   std::string* what) const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace walk::sim
