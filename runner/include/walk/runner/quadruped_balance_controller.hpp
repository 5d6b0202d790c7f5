#pragma once
/// \file
/// `quadruped_balance`: the balance controller of a torque-controlled quadruped standing on
/// its four feet in walk-sim, the lumped-mass balance controller of MIT Cheetah 3 (seed 002,
/// section 1(1); Bledt et al., "MIT Cheetah 3: Design and Control of a Robust, Dynamic
/// Quadruped Robot", IROS 2018; after Focchi et al., "High-slope terrain locomotion for
/// torque-controlled quadruped robots", Autonomous Robots 2017):
///
///   sensors -> QuadrupedObserver: orientation filter, then the linear Kalman filter of base
///              position, velocity and feet (a foot's measurement trusted while its force
///              sensor sees contact, ContactSource::Trust with the last tick's touch-down, or
///              as observer.estimator.contact_source says); CoM, base orientation R, angular
///              velocity omega (world) and feet p_i by forward kinematics
///           -> pose command schedule (quadruped_command.hpp: height, offset [x, y, z], rpy
///              [roll, pitch, yaw offset]), each of the six pose coordinates rate-limited
///              (reference.max_velocity, max_angular_velocity) and then passed through a
///              critically damped second-order filter of natural frequency
///              reference.bandwidth: the reference p_d, R_d = R(rpy_d) and its rates pd_d,
///              omega_d = E_w(rpy_d) rpy_d_dot are continuous, with bounded accelerations
///           -> desired CoM and angular accelerations by PD (gains in the commanded heading
///              frame, diagonal):
///                pdd_d = K_p (p_d - p) + K_d (pd_d - pd),
///                wd_d  = K_p,w log(R_d R^T) + K_d,w (omega_d - omega),
///              and the desired body wrench about the CoM, world axes,
///                b_d = [m (pdd_d + g); I_G wd_d],   g = (0, 0, 9.81) m/s^2,
///              m the robot's mass and I_G = R I_B R^T its rotational inertia (`inertia`)
///           -> the contact-force QP (ContactForceDistribution::solveBalance) over the four
///              point feet at their sphere's lowest point,
///                min_F (A F - b_d)' S (A F - b_d) + alpha |F|^2 + beta |F - F_prev|^2,
///                A = [I_3 ... I_3; [p_1 - c]x ... [p_4 - c]x],
///                s.t. |f_x|, |f_y| <= mu f_z, f_min <= f_z <= f_max   (per foot),
///              F_prev the previous tick's solution
///           -> leg control (quadruped_leg_control.hpp), each leg in stance:
///                tau_i = h_i - J_i^T (f_i + d v_i).
///
/// Why I_G is the whole robot's composite inertia by default (`inertia: robot`), unlike
/// quadruped_mpc's: this PD law acts every 1 ms, so an inertia larger than the one the contact
/// torques really turn only raises the effective rotational gains, while too small a one
/// leaves the lean short; quadruped_mpc holds its forces for 30 ms, and there an inertia too
/// large overshoots each hold and diverges. Measured on sim/scenarios/quadruped_stand_balance.yaml (largest |error| from the ground truth
/// over the last 0.4 s of each 1 s pose command): `robot` holds roll and pitch +-0.2 rad within
/// 0.008 rad and yaw +-0.3 rad within 0.027 rad; `base` (the base link's own inertia, 1/17 of
/// it in roll) leaves a -0.2 rad pitch 0.096 rad short and swings the yaw 0.23 rad past +-0.3.
///
/// A failed estimate (NaN, missing data), a base tilted beyond max_tilt, a QP that is not
/// solved or non-finite torques give Failed with a damping command (zero torque, joint
/// damping): the robot is let down softly. update() allocates nothing and never throws.
///
/// Published references (log columns ref_*): com_ref_x/y/z (the filtered reference p_d),
/// com_x/y/z (estimated CoM), com_vel_ref_x/y/z (pd_d), roll_ref, pitch_ref, yaw_ref (rpy_d),
/// roll, pitch, yaw (estimated base), wrench_fx/fy/fz/mx/my/mz (b_d, world, about the CoM),
/// wrench_error_fx/.../mz (A F - b_d), per leg FR, FL, HR, HL: <leg>_contact (1 touched),
/// <leg>_fx/fy/fz (the QP's force, world), then qp_status (0 solved) and qp_iterations.

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "walk/core/wrench/contact_force_distribution.hpp"
#include "walk/runner/damped_torque_command.hpp"
#include "walk/runner/quadruped_command.hpp"
#include "walk/runner/quadruped_leg_control.hpp"
#include "walk/runner/quadruped_observer.hpp"
#include "walk/sim/controller.hpp"

namespace walk::runner {

/// Where the balance controller's body inertia I_B comes from (QuadrupedBalanceConfig).
enum class BalanceInertia { Base, Robot };

/// Configuration of `quadruped_balance` (scenario key controller.config; every key optional).
struct QuadrupedBalanceConfig {
  /// Key `observer`: contact_force, estimator.
  QuadrupedObserverConfig observer;
  /// Key `commands` (quadruped_command.hpp): the pose schedule. Only `stand` with zero velocity
  /// and yaw rate is accepted; height, offset and rpy are the pose. Offsets are in the starting
  /// heading's frame; the yaw of rpy is relative to the starting heading.
  QuadrupedCommandSchedule commands;
  /// Key `gains`: kp, kd [1/s^2, 1/s] of the CoM, kp_rotation, kd_rotation of the orientation,
  /// each [x, y, z] in the commanded heading frame (x forward, y left, z up).
  Eigen::Vector3d kp = Eigen::Vector3d(100.0, 100.0, 200.0);
  Eigen::Vector3d kd = Eigen::Vector3d(20.0, 20.0, 25.0);
  Eigen::Vector3d kp_rotation = Eigen::Vector3d(300.0, 300.0, 150.0);
  Eigen::Vector3d kd_rotation = Eigen::Vector3d(30.0, 30.0, 20.0);
  /// Key `qp`: S (6: force x y z, moment x y z), alpha, beta, mu, f_min, f_max,
  /// max_iterations.
  BalanceWeights weights;
  double mu = 0.6;       ///< friction coefficient of the pyramids [-] (the world's is 0.8)
  double f_min = 2.0;    ///< least normal force of a foot [N] (keeps every foot loaded)
  double f_max = 150.0;  ///< largest normal force of a foot [N]
  /// Active-set changes allowed per solve (QpSettings::max_iterations); a solve stopped by it
  /// is a failed QP.
  int max_iterations = 1000;
  /// Key `inertia`: `robot` (the composite inertia at the starting posture; see the file
  /// comment), `base` (the base link's own inertia about the whole-body CoM) or [Ixx, Iyy, Izz]
  /// (base axes) [kg m^2].
  BalanceInertia inertia_source = BalanceInertia::Robot;
  std::optional<Eigen::Vector3d> inertia;
  /// Key `reference`: max_velocity [m/s], max_angular_velocity [rad/s] of the rate limit,
  /// bandwidth [rad/s] of the second-order filter after it.
  double max_velocity = 0.3;
  double max_angular_velocity = 1.5;
  double bandwidth = 15.0;
  double stance_damping = 5.0;   ///< damping of a stance foot's velocity d [N s/m]
  double joint_damping = 0.0;    ///< actuator joint damping (servo kd) [N m s/rad]
  double failure_damping = 1.0;  ///< joint damping after a failure [N m s/rad]
  double max_tilt = 1.0;         ///< base tilt taken as a fall [rad]
};

/// Strict loading (unknown keys rejected, errors name the key).
void load(const ConfigNode& node, QuadrupedBalanceConfig& config);

class QuadrupedBalanceController final : public sim::Controller {
 public:
  explicit QuadrupedBalanceController(const QuadrupedBalanceConfig& config = {});
  ~QuadrupedBalanceController() override;
  std::string name() const override { return "quadruped_balance"; }
  void reset(const sim::ControllerContext& context, const sim::SensorData& sensors) override;
  sim::ControlStatus update(const sim::SensorData& sensors, sim::JointCommand& command) override;
  std::vector<std::string> referenceNames() const override;
  const Eigen::VectorXd& references() const override { return references_; }
  std::string failureMessage() const override { return output_.failure(); }

  const QuadrupedBalanceConfig& config() const { return config_; }
  const QuadrupedObserver& observer() const { return *observer_; }
  /// The last QP solution (forces world axes, the environment on the feet).
  const ContactForces& forces() const { return forces_; }
  /// The desired wrench b_d of the last tick [N, N m] (world, about the CoM).
  const Eigen::Matrix<double, 6, 1>& desiredWrench() const { return wrench_; }
  /// The body mass m and inertia I_B (base axes) used.
  double mass() const { return mass_; }
  const Eigen::Matrix3d& bodyInertia() const { return inertia_; }
  /// The pose reference of the last tick: CoM p_d (estimator frame) and rpy_d.
  Eigen::Vector3d comReference() const { return pose_.head<3>(); }
  Eigen::Vector3d rpyReference() const { return pose_.tail<3>(); }

 private:
  using Vector6 = Eigen::Matrix<double, 6, 1>;

  /// The unfiltered pose [p; rpy] of a command (estimator frame).
  Vector6 commandedPose(const QuadrupedCommand& c) const;

  QuadrupedBalanceConfig config_;
  std::unique_ptr<RobotModel> model_;
  std::unique_ptr<QuadrupedObserver> observer_;
  std::unique_ptr<QuadrupedLegControl> legs_;
  std::unique_ptr<ContactForceDistribution> qp_;
  std::array<ContactPoint, kQuadrupedLegs> contacts_{};
  std::array<bool, kQuadrupedLegs> active_{true, true, true, true};
  std::array<double, kQuadrupedLegs> trust_{1.0, 1.0, 1.0, 1.0};
  ContactForces forces_;
  double dt_ = 1e-3;
  long tick_ = 0;
  double mass_ = 9.0;
  Eigen::Matrix3d inertia_ = Eigen::Matrix3d::Identity();  ///< I_B, base axes
  double foot_radius_ = 0.02;
  Eigen::Vector3d start_com_ = Eigen::Vector3d::Zero();
  double start_yaw_ = 0.0;
  double ground_ = 0.0;               ///< ground height under the feet at the start [m]
  Vector6 ramp_ = Vector6::Zero();    ///< rate-limited command
  Vector6 pose_ = Vector6::Zero();    ///< filtered reference [p_d; rpy_d]
  Vector6 rate_ = Vector6::Zero();    ///< its rate [pd_d; rpy_d_dot]
  Vector6 wrench_ = Vector6::Zero();  ///< b_d
  int qp_status_ = 0;
  Eigen::VectorXd tau_;
  DampedTorqueCommand output_;
  Eigen::VectorXd references_;
};

}  // namespace walk::runner
