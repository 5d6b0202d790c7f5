#pragma once
/// \file
/// One ODE physics world: gravity, time step, contact model, terrain and free rigid bodies.
///
/// Every World owns its own ODE world, collision spaces and contact-joint group; nothing is
/// shared between worlds, so several worlds can live in one process and step in parallel
/// threads (ODE is initialised once per process and per thread automatically).
///
/// Contact model: every contact point is a soft unilateral constraint with a normal spring
/// kp [N/m] and damper kd [N s/m] realised by ODE's error-reduction and constraint-force-mixing
/// parameters for the step h:
///   ERP = h kp / (h kp + kd),   CFM = 1 / (h kp + kd),
/// and a Coulomb friction pyramid with coefficient mu (ODE's dContactApprox1: the friction
/// bound of each tangent direction is mu times the normal force of the same contact).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <span>
#include <string>

#include "walk/sim/terrain.hpp"

namespace walk::sim {

/// How ODE solves the constraint problem of each step.
enum class StepMethod {
  Dantzig,    ///< dWorldStep: exact LCP (Dantzig pivoting), O(m^3); accurate, deterministic
  QuickStep,  ///< dWorldQuickStep: projected Gauss-Seidel with `iterations` sweeps; fast
};

/// Name of a step method in scenario files ("dantzig", "quickstep").
std::string stepMethodName(StepMethod method);
/// Inverse of stepMethodName(); throws walk::Error naming the valid names.
StepMethod stepMethodFromName(const std::string& name);

/// Physical ranges of the world parameters (ODE asserts, e.g. in dxNormalize4, when a body's
/// state overflows; these bounds keep every step's arithmetic far from overflow).
/// Largest gravity component [m/s^2] (100 g).
inline constexpr double kMaxGravity = 1e3;
/// Time-step range [s].
inline constexpr double kMinTimeStep = 1e-6;
inline constexpr double kMaxTimeStep = 1.0;
/// Largest contact stiffness [N/m], damping [N s/m] and friction coefficient.
inline constexpr double kMaxContactStiffness = 1e12;
inline constexpr double kMaxContactDamping = 1e9;
inline constexpr double kMaxFriction = 1e3;
/// Most QuickStep sweeps per step.
inline constexpr int kMaxIterations = 100000;

/// Ground-contact parameters, per contact point.
struct ContactConfig {
  /// Normal stiffness kp of one contact point [N/m] (0 < kp <= kMaxContactStiffness).
  double stiffness = 5.0e5;
  /// Normal damping kd of one contact point [N s/m] (0 <= kd <= kMaxContactDamping).
  double damping = 2.0e3;
  /// Coulomb friction coefficient mu (0 <= mu <= kMaxFriction; 0 is frictionless).
  double friction = 0.8;
  /// Maximum number of contact points per pair of colliding geometries (1..64).
  int max_contacts = 4;

  /// ERP = h kp / (h kp + kd) for step h [s].
  double erp(double h) const { return h * stiffness / (h * stiffness + damping); }
  /// CFM = 1 / (h kp + kd) for step h [s] (units m/(N s), ODE's convention).
  double cfm(double h) const { return 1.0 / (h * stiffness + damping); }
};

/// Parameters of a World.
struct WorldConfig {
  /// Gravity acceleration in world [m/s^2] (each component within +-kMaxGravity).
  Eigen::Vector3d gravity = Eigen::Vector3d(0.0, 0.0, -9.81);
  /// Integration step h [s] (kMinTimeStep <= h <= kMaxTimeStep).
  double time_step = 1.0e-3;
  /// Constraint solver. The exact Dantzig LCP is the default and the shipped scenarios' choice:
  /// QuickStep settings do not reliably keep a standing robot's loads symmetric within 1 %, its
  /// base within 0.5 mm of the exact height and its tilt creep below 0.1 mrad/s on both shipped
  /// robots (one pass at 40 sweeps, failing at 32 and 48; bench_sim_contact, sim/README.md).
  StepMethod method = StepMethod::Dantzig;
  /// QuickStep sweeps per step (1..kMaxIterations). Up to 8 sweeps ODE never reorders the rows
  /// randomly, so runs are deterministic even with worlds stepping in parallel threads; above 8
  /// the world saves and restores ODE's random seed around the step under a process-wide lock.
  int iterations = 8;
  /// QuickStep successive over-relaxation factor w (0 < w < 2; ODE's default 1.3).
  double sor = 1.3;
  /// QuickStep only: every `exact_interval`-th step (k = 0, N, 2N, ...) is solved by the exact
  /// Dantzig LCP instead (0: never).
  int exact_interval = 0;
  /// Warm start of the robot joints, a fraction in [0, 1] (0: off). ODE starts every step's
  /// constraint solve from zero forces, which a few QuickStep sweeps cannot bring up to the
  /// load of a standing robot; with warm_start = b each hinge starts from b times its
  /// constraint wrench and motor torque of the last step (see robot.hpp). For the exact
  /// Dantzig solver this changes nothing but round-off; below 1 it damps the internal forces
  /// of closed loops (two feet on the ground), which PGS does not determine.
  double warm_start = 0.0;
  /// Error reduction of the robot joints (ODE global ERP, 0..1).
  double joint_erp = 0.2;
  /// Constraint force mixing of the robot joints (ODE global CFM, 0..1).
  double joint_cfm = 1.0e-10;
  /// Ground contact model.
  ContactConfig contact;
  /// Ground geometry.
  TerrainConfig terrain;
};

/// Throws walk::Error naming the field when a parameter is out of range.
void validate(const WorldConfig& config);

/// Contact wrench that the environment applies to one body during the last step, summed over
/// its contact points, in world coordinates.
struct ContactWrench {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   ///< total contact force on the body [N]
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();  ///< about the body's CoM [N m]
  int contacts = 0;                                  ///< number of contact points
  int terrain_contacts = 0;  ///< of which with the terrain (static or moving ground)
};

/// Pose and velocity of a rigid body's centre of mass, world coordinates.
struct BodyState {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();          ///< CoM [m]
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  ///< body -> world
  Eigen::Vector3d linear_velocity = Eigen::Vector3d::Zero();   ///< CoM velocity [m/s]
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();  ///< [rad/s]
};

class Robot;

/// A physics world. Not copyable; move-only through std::unique_ptr if needed.
class World {
 public:
  /// Builds the ODE world and the terrain; throws walk::Error for an invalid config.
  explicit World(const WorldConfig& config = {});
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  const WorldConfig& config() const;
  /// Integration step h [s].
  double timeStep() const;
  /// Simulated time [s] = stepCount() * h.
  double time() const;
  /// Number of steps taken.
  std::int64_t stepCount() const;

  /// One step: collision detection, contact joints, forces accumulated since the last step,
  /// integration by h, contact-force readout. Allocates nothing after the first steps and
  /// never throws.
  void step();

  /// Analytic height of the terrain surface under (x, y) in world [m], at the current time()
  /// for the moving grounds (platforms, tilting plane; terrain.hpp).
  double terrainHeight(double x, double y) const;

  /// Most contact points robotTerrainContacts() keeps per step.
  static constexpr int kMaxRecordedContacts = 1024;
  /// World positions [m] of the contact points between robot geometry and the terrain that
  /// the last step's collision detection found (at the start of that step), at most
  /// kMaxRecordedContacts. Empty before the first step.
  std::span<const Eigen::Vector3d> robotTerrainContacts() const;

  /// Adds a free box (mass [kg], edge lengths [m]) with its centre at `pose`; returns its id.
  int addBox(double mass, const Eigen::Vector3d& size, const Eigen::Isometry3d& pose);
  /// Adds a free sphere (mass [kg], radius [m]) centred at `position`; returns its id.
  int addSphere(double mass, double radius, const Eigen::Vector3d& position);
  /// State of free body `id`.
  BodyState bodyState(int id) const;
  /// Sets the CoM linear and angular velocity of free body `id` (world) [m/s, rad/s].
  void setBodyVelocity(int id, const Eigen::Vector3d& linear, const Eigen::Vector3d& angular);
  /// Contact wrench on free body `id` during the last step.
  const ContactWrench& bodyContactWrench(int id) const;
  /// Adds a force [N] at world point `point` [m] to free body `id` for the next step.
  void addBodyForce(int id, const Eigen::Vector3d& force, const Eigen::Vector3d& point);

  /// Number of ODE solver messages (e.g. "LCP internal error") raised while stepping.
  std::int64_t solverMessages() const;

  struct Impl;
  /// Engine internals (used by Robot; the type is private to walk::sim).
  Impl& impl() { return *impl_; }
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace walk::sim
