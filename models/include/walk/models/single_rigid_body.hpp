#pragma once
/// \file
/// Single-rigid-body (SRB) model of a legged robot, in the convex form of the MIT Cheetah 3 MPC
/// (seeds 000, 003) and as a full nonlinear rigid body for simulation.
///
/// Convex model, world frame, 13 states with the gravity state:
///   x = [Theta (3, roll-pitch-yaw, rad); p (3, CoM position, m); omega (3, world angular
///        velocity, rad/s); pd (3, CoM velocity, m/s); g (1, gravity state = -9.81 m/s^2)],
///   u = [f_1; ...; f_c] (3c, world-frame ground-reaction forces of the c feet considered, N),
///   xdot = A_c(psi) x + B_c(r_1..r_c, psi) u,
///   A_c: Theta_dot = R_z(psi)^T omega, p_dot = pd, omega_dot = 0, pd_dot = g e_z, g_dot = 0,
///   B_c: omega_dot += I_w^-1 [r_i]x f_i,  pd_dot += f_i / m,
/// with r_i = p_foot_i - p (m, world) and the yaw-only world inertia I_w = R_z I_B R_z^T: roll and
/// pitch are taken small and the gyroscopic term omega x I_w omega is dropped (convex model).
/// Discretisation with sample T is exact: exp([A_c B_c; 0 0] T) = [A_d B_d; 0 I]. The block matrix
/// M = [A_c B_c; 0 0] is nilpotent with M^3 = 0 (omega, pd and g are integrated at most twice),
/// so the exponential is the terminating series I + M T + M^2 T^2 / 2:
///   A_d = I + A_c T + A_c^2 T^2/2,   B_d = B_c T + A_c B_c T^2/2.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace walk {

/// Mass properties of the single rigid body.
struct SingleRigidBodyConfig {
  /// Total mass m, kg (> 0). Default: MIT mini-cheetah-class robot.
  double mass = 9.0;
  /// Rotational inertia I_B about the CoM in body axes, kg m^2 (symmetric positive definite).
  Eigen::Matrix3d inertia = Eigen::Vector3d(0.07, 0.26, 0.242).asDiagonal();
  /// Magnitude of gravity |g|, m/s^2; the gravity state holds -gravity.
  double gravity = 9.81;
};

class RobotModel;

/// Mass properties of a whole robot lumped into one rigid body: total mass and composite
/// inertia about the CoM at joint configuration q (nominal stance), in the base axes (base at
/// the identity orientation). Throws walk::Error if q has the wrong size.
SingleRigidBodyConfig singleRigidBodyFromRobot(const RobotModel& model,
                                               const Eigen::Ref<const Eigen::VectorXd>& q,
                                               double gravity = 9.81);

/// Full rigid-body state for nonlinear simulation (world frame).
struct RigidBodyState {
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  ///< body -> world
  Eigen::Vector3d position = Eigen::Vector3d::Zero();               ///< CoM, m
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();       ///< world frame, rad/s
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();               ///< CoM, m/s
};

/// Immutable SRB model: continuous and exact discrete convex dynamics, nonlinear integration.
class SingleRigidBody {
 public:
  static constexpr int kStates = 13;  ///< convex state size, with the gravity state
  static constexpr int kMaxFeet = 4;  ///< at most four feet (quadruped)
  using StateVector = Eigen::Matrix<double, 13, 1>;
  using StateMatrix = Eigen::Matrix<double, 13, 13>;
  /// (13 x 3c) input matrix, c <= 4 feet; fixed maximum size, never allocates.
  using InputMatrix = Eigen::Matrix<double, 13, Eigen::Dynamic, 0, 13, 12>;
  /// (3 x c) foot positions relative to the CoM, c <= 4.
  using FootMatrix = Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, 4>;

  /// Throws walk::Error if mass or gravity is not positive or the inertia is not SPD.
  explicit SingleRigidBody(const SingleRigidBodyConfig& config = {});

  const SingleRigidBodyConfig& config() const { return config_; }
  double mass() const { return config_.mass; }
  double gravity() const { return config_.gravity; }
  const Eigen::Matrix3d& bodyInertia() const { return config_.inertia; }
  const Eigen::Matrix3d& bodyInertiaInverse() const { return inertia_inverse_; }

  /// Yaw-only world inertia I_w = R_z(yaw) I_B R_z(yaw)^T, kg m^2.
  Eigen::Matrix3d worldInertia(double yaw) const;
  /// Its inverse R_z I_B^-1 R_z^T.
  Eigen::Matrix3d worldInertiaInverse(double yaw) const;

  /// Continuous A_c(yaw) (13 x 13) and B_c (13 x 3c) for feet r (3 x c, relative to the CoM).
  void continuous(double yaw, const Eigen::Ref<const Eigen::Matrix3Xd>& feet, StateMatrix& A,
                  InputMatrix& B) const;
  /// Exact discretisation with sample dt (s): A_d (13 x 13), B_d (13 x 3c). Allocates nothing.
  void discrete(double yaw, const Eigen::Ref<const Eigen::Matrix3Xd>& feet, double dt,
                StateMatrix& A_d, InputMatrix& B_d) const;

  /// Convex 12-state [rpy, p, omega, pd] of a full rigid-body state (rpy: R = Rz Ry Rx).
  static Eigen::Matrix<double, 12, 1> convexState(const RigidBodyState& state);
  /// The 13-state with the gravity state appended.
  StateVector convexState13(const RigidBodyState& state) const;

  /// Integrate the full nonlinear rigid body (Newton-Euler in the world frame with the
  /// gyroscopic term, world inertia R I_B R^T) over dt with `substeps` semi-implicit Euler
  /// steps: forces (3 x c, N, world) applied at feet (3 x c, m, world positions), constant over dt.
  void integrate(RigidBodyState& state, const Eigen::Ref<const Eigen::Matrix3Xd>& forces,
                 const Eigen::Ref<const Eigen::Matrix3Xd>& feet_world, double dt,
                 int substeps = 10) const;

 private:
  SingleRigidBodyConfig config_;
  Eigen::Matrix3d inertia_inverse_;
};

}  // namespace walk
