#pragma once
/// \file
/// `quadruped_mpc`: the locomotion loop of a torque-controlled quadruped in walk-sim, the way
/// the MIT Cheetah 3 control architecture composes it (seed 000; seeds 002 and 003 for the
/// foot placement and leg control):
///
///   sensors -> QuadrupedObserver: orientation filter, then the linear Kalman filter of base
///              position, velocity and feet, each foot's measurement trust following its
///              contact phase (ramping in over trust_window of the stance after touch-down
///              and out before lift-off, 0 in swing); CoM and feet by forward kinematics
///           -> command schedule (velocity, yaw rate, gait, height), ramped by max_acceleration
///           -> GaitScheduler (gait.hpp; segment = the MPC step dt; a new gait starts at a cycle
///              boundary)
///           -> ConvexMpc every dt (horizon N) on the CoM state, the reference integrated from a
///              desired pose (x, y, yaw) kept within pose_error_limit of the estimate, the
///              contact table of the gait; its first forces held until the next solve
///           -> leg control at the control rate (quadruped_leg_control.hpp): stance legs
///              tau = h - J^T f, swing legs the Cartesian PD with Lambda a_d feed-forward along
///              a SwingTrajectory from lift-off to the FootPlacement foothold (Raibert +
///              capture point + yaw-rate terms), re-planned every tick
///
/// Touch-down: a swing foot whose sensor sees the ground after touchdown_phase of its swing is
/// in early contact and carries no force until its stance starts; a foot scheduled in stance
/// that has not touched keeps descending at late_descent_speed (at most late_depth below the
/// foothold) with no force asked of it until it touches.
///
/// Ground: the plane z = a0 + a1 x + a2 y fitted by least squares through the four feet's
/// last touch-down points (seed 002), flat z = 0 until every foot has touched once. Footholds
/// are put on it, the CoM height reference is taken above it and, with slope_adaptation, the
/// body's roll and pitch references follow it.
///
/// A failed estimate (NaN, missing data), a base tilted beyond max_tilt or non-finite torques
/// give Failed with a damping command (zero torque, joint damping): the robot is let down
/// softly. update() allocates nothing and never throws.
///
/// Published references (log columns ref_*): com_ref_x/y/z, com_x/y/z (estimated), vel_x, vel_y
/// (estimated CoM velocity, yaw frame), vel_cmd_x, vel_cmd_y (ramped command), yaw_rate,
/// yaw_rate_cmd, roll, pitch, yaw (estimated), per leg FR, FL, HR, HL: <leg>_stance (1
/// scheduled stance), <leg>_contact (1 touched), <leg>_fx/fy/fz (stance force command, world)
/// and <leg>_px/py/pz (foot target: the swing reference, or the foot in stance), then
/// ground_a0, ground_a1, ground_a2 and mpc_status (0 solved).

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "walk/planners/convex_mpc.hpp"
#include "walk/planners/foot_placement.hpp"
#include "walk/planners/gait_scheduler.hpp"
#include "walk/planners/swing_trajectory.hpp"
#include "walk/runner/damped_torque_command.hpp"
#include "walk/runner/quadruped_command.hpp"
#include "walk/runner/quadruped_leg_control.hpp"
#include "walk/runner/quadruped_observer.hpp"
#include "walk/sim/controller.hpp"

namespace walk::runner {

/// Where the MPC's body inertia comes from (QuadrupedMpcConfig::mpc_inertia_source).
enum class MpcInertia { Gait, Base, Robot };

/// Configuration of `quadruped_mpc` (scenario key controller.config; every key optional).
struct QuadrupedMpcConfig {
  /// Key `observer`: contact_force, estimator.
  QuadrupedObserverConfig observer;
  /// Key `mpc`: horizon, dt, state_weights (12), force_weight, mu, f_min, f_max. The body's
  /// mass and inertia come from the model at the starting posture.
  ConvexMpcConfig mpc = defaultMpc();
  /// Key `mpc.inertia`: the rotational inertia of the MPC's single rigid body: `gait`, `base`
  /// (the base link's own, about the whole-body CoM), `robot` (the composite inertia of the
  /// whole robot at the starting posture) or [Ixx, Iyy, Izz] (principal, base axes) [kg m^2].
  /// Why not `robot`: the legs are torque-controlled, a stance leg's foot is pinned and the leg
  /// does not turn with the base, and a swing leg is held to it only by its swing servo. The
  /// shipped quadruped carries 63 % of its mass in the legs, and its composite inertia (0.091,
  /// 0.29, 0.31) is 17x the base's in roll: an MPC planning with it asks for several times the
  /// torque the body needs, and the roll diverges in a two-solve (60 ms) oscillation even
  /// standing (measured: falls at 1.6 s). The default `gait` builds one MPC per commanded gait
  /// with I = I_base + sum_i s_i C^(1/2) I_i C^(1/2): I_i leg i as a point mass at its CoM about
  /// the whole-body CoM, s_i the fraction of the gait's supported time (some foot in stance:
  /// when contact forces act) that leg i swings, C = diag(swing_leg_coupling). Measured, each
  /// gait at 0.5 and 1 m/s for 4 s: `base` trots, walks, paces and pronks but bounds and gallops
  /// fall; `gait` with full coupling (1, 1, 1) does all six but paces rolled 0.8 rad; with the
  /// default coupling all six hold, tilting at most 0.07-0.54 rad. The mass is the robot's.
  MpcInertia mpc_inertia_source = MpcInertia::Gait;
  /// Key `mpc.swing_leg_coupling` [roll, pitch, yaw] in [0, 1] (see mpc_inertia_source).
  Eigen::Vector3d swing_leg_coupling = Eigen::Vector3d(0.2, 1.0, 1.0);
  std::optional<Eigen::Vector3d> mpc_inertia;
  /// Key `commands` (quadruped_command.hpp).
  QuadrupedCommandSchedule commands;
  /// Key `swing`: {height, kp [3], kd [3], feedforward}.
  double swing_height = 0.07;  ///< apex above the higher end [m]
  SwingGains swing;
  /// Key `max_offset` [x, y]: the foothold box around the nominal foot [m].
  Eigen::Vector2d max_offset = Eigen::Vector2d(0.15, 0.10);
  double stance_damping = 5.0;      ///< damping of a stance foot's velocity d [N s/m]
  double joint_damping = 0.0;       ///< actuator joint damping (servo kd) [N m s/rad]
  double failure_damping = 1.0;     ///< joint damping after a failure [N m s/rad]
  double max_acceleration = 2.0;    ///< ramp of the commanded velocity [m/s^2]
  double max_yaw_acceleration = 4.0;  ///< ramp of the commanded yaw rate [rad/s^2]
  double trust_window = 0.2;        ///< stance fraction of the trust ramps [-], in [0, 0.5]
  double touchdown_phase = 0.5;     ///< swing fraction after which a touch is early contact
  double late_descent_speed = 1.0;  ///< [m/s]
  double late_depth = 0.05;         ///< [m]
  double pose_error_limit = 0.1;    ///< desired pose kept this close to the estimate [m, rad]
  bool slope_adaptation = true;     ///< body roll and pitch references follow the ground plane
  double max_tilt = 1.0;            ///< base tilt taken as a fall [rad]

  static ConvexMpcConfig defaultMpc();
};

void load(const ConfigNode& node, QuadrupedMpcConfig& config);

class QuadrupedMpcController final : public sim::Controller {
 public:
  explicit QuadrupedMpcController(const QuadrupedMpcConfig& config = {});
  ~QuadrupedMpcController() override;
  std::string name() const override { return "quadruped_mpc"; }
  void reset(const sim::ControllerContext& context, const sim::SensorData& sensors) override;
  sim::ControlStatus update(const sim::SensorData& sensors, sim::JointCommand& command) override;
  std::vector<std::string> referenceNames() const override;
  const Eigen::VectorXd& references() const override { return references_; }
  std::string failureMessage() const override { return output_.failure(); }

  const QuadrupedMpcConfig& config() const { return config_; }
  const QuadrupedObserver& observer() const { return *observer_; }
  const GaitScheduler& scheduler() const { return scheduler_; }
  /// The MPC of the current gait.
  const ConvexMpc& mpc() const { return *mpc_; }
  const ConvexMpcSolution& lastSolution() const { return solution_; }
  /// Number of MPC solves so far, and of those that did not return Solved.
  int mpcSolves() const { return solves_; }
  int mpcFailures() const { return mpc_failures_; }
  /// Ground plane coefficients (a0, a1, a2).
  const Eigen::Vector3d& groundPlane() const { return plane_; }

 private:
  enum class LegMode { Stance, Swing, EarlyContact, LateContact };

  void solveMpc();
  void fitGround();
  double groundHeight(double x, double y) const {
    return plane_(0) + plane_(1) * x + plane_(2) * y;
  }

  QuadrupedMpcConfig config_;
  std::unique_ptr<RobotModel> model_;
  std::unique_ptr<QuadrupedObserver> observer_;
  std::unique_ptr<QuadrupedLegControl> legs_;
  std::vector<std::unique_ptr<ConvexMpc>> mpcs_;  ///< one per command (its gait's inertia)
  ConvexMpc* mpc_ = nullptr;                     ///< the current gait's
  std::unique_ptr<FootPlacement> placement_;
  GaitScheduler scheduler_;
  std::vector<Gait> gaits_;                  ///< the commands' gaits, one per command
  ConvexMpcProblem problem_;
  ConvexMpcSolution solution_;
  Eigen::Matrix<double, 3, kQuadrupedLegs> forces_ = Eigen::Matrix<double, 3, kQuadrupedLegs>::Zero();
  std::array<bool, kQuadrupedLegs> mpc_stance_{};  ///< stance in the last solve's first step
  double dt_ = 1e-3;
  int iterations_ = 30;  ///< control ticks per MPC step
  long tick_ = 0;
  int solves_ = 0;
  int mpc_failures_ = 0;
  int last_mpc_status_ = 0;
  double foot_radius_ = 0.02;
  double height_ = 0.25;          ///< CoM height above the ground commanded by default
  Eigen::Vector2d velocity_cmd_ = Eigen::Vector2d::Zero();  ///< ramped, yaw frame
  double yaw_rate_cmd_ = 0.0;
  Eigen::Vector3d pose_des_ = Eigen::Vector3d::Zero();  ///< desired x, y, yaw
  std::array<LegMode, kQuadrupedLegs> mode_{};
  std::array<bool, kQuadrupedLegs> scheduled_stance_{};
  std::array<double, kQuadrupedLegs> trust_{};
  std::array<double, kQuadrupedLegs> late_time_{};
  std::array<Eigen::Vector3d, kQuadrupedLegs> liftoff_{};
  std::array<Eigen::Vector3d, kQuadrupedLegs> touchdown_{};   ///< last touch-down points
  std::array<Eigen::Vector3d, kQuadrupedLegs> target_{};      ///< foot target of the tick
  std::array<Eigen::Vector3d, kQuadrupedLegs> foothold_{};
  Eigen::Vector3d plane_ = Eigen::Vector3d::Zero();
  Eigen::VectorXd tau_;
  DampedTorqueCommand output_;
  Eigen::VectorXd references_;
};

}  // namespace walk::runner
