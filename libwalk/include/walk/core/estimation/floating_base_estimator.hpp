#pragma once
/// \file
/// Floating-base state estimator in two stages (MIT Cheetah 3, seed 000), for any number of
/// feet: an OrientationFilter on the IMU, then a BaseKalmanFilter fusing the IMU acceleration
/// with the leg kinematics of the feet in contact.
///
/// Per update, with the encoders q, qd (n_q), the IMU gyro w and specific force a (IMU axes),
/// and per foot i either its force/torque sensor's force f_i (sensor = foot frame axes) or the
/// planned contact:
///   1. R_I = world_R_imu from the orientation filter; base orientation R = R_I imu_R_base
///      (the IMU frame must be fixed to the base link); base angular velocity
///      omega = R_I (w - b) (world axes).
///   2. Forward kinematics at the base pose (R, 0) and q: r_i = p_i - p_b, the foot frame
///      origin relative to the base origin (world axes), and its velocity relative to the base
///      J_i [0; omega; qd] = omega x r_i + J_i,q qd; the kinematic base velocity of foot i is
///      v_i = -(omega x r_c + J_c,q qd), taken at the material point c of the foot
///      foot_contact_height below the frame origin (world z), the one that touches the ground
///      and stays at rest in stance: a round foot rolls, and its centre moves by radius x the
///      shank's rotation (6 mm per trot stance on the shipped quadruped).
///   3. Contact trust c_i in [0, 1]: from the force, the normal component (R R_foot f_i).z
///      ramped linearly from contact_force_min (0) to contact_force_full (1); or the schedule
///      (1 planned stance, 0 swing); or given by the caller per sample (ContactSource::Trust:
///      MIT's trust that follows the contact phase, ramping in after touch-down and out before
///      lift-off).
///   4. Kalman filter with u = R_I a + (0, 0, -g), the r_i, v_i and the height of a foot in
///      contact, foot_contact_height (the foot frame origin above a flat ground at z = 0).
/// Quantities of the base refer to the origin of the base link frame (the IMU's lever arm to
/// it is neglected in u). The model is held by reference and must outlive the estimator.

#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "walk/core/estimation/base_kalman_filter.hpp"
#include "walk/core/estimation/estimator_status.hpp"
#include "walk/core/estimation/orientation_filter.hpp"
#include "walk/core/robot/robot_data.hpp"
#include "walk/core/robot/robot_model.hpp"

namespace walk {

class ConfigNode;

/// Where the contact trust of a foot comes from.
enum class ContactSource {
  Force,     ///< the foot's force sensor (normal force ramp)
  Schedule,  ///< the planned contact schedule
  Trust,     ///< a trust in [0, 1] per foot given with each sample (EstimatorInput::contact_trust)
};

/// Configuration of the FloatingBaseEstimator.
struct FloatingBaseEstimatorConfig {
  /// Frame (URDF link) of the IMU, fixed to the base link.
  std::string imu_frame = "imu";
  /// Foot frames (URDF links), in the order of the force sensors; empty: the model's legs.
  std::vector<std::string> feet;
  /// Contact trust source (key `contact_source`: force | schedule | trust).
  ContactSource contact_source = ContactSource::Force;
  /// Normal force below which a foot is in swing [N] (>= 0).
  double contact_force_min = 5.0;
  /// Normal force above which a foot is fully trusted in stance [N] (> contact_force_min).
  /// Keep it well below a stance foot's share of the weight (9 kg quadruped: 22 N per foot):
  /// a partly trusted foot has its noise scaled by up to 1 + swing_noise_factor.
  double contact_force_full = 15.0;
  /// Height of a foot frame's origin above the ground in contact [m] (the sole: 0; a sphere
  /// foot with its frame at the centre: the radius).
  double foot_contact_height = 0.0;
  /// First stage.
  OrientationFilterConfig orientation;
  /// Second stage.
  BaseKalmanFilterConfig kalman;
};

/// Strict loading: every field above an optional key of the same name (`orientation` and
/// `kalman` maps of their own fields); unknown keys are rejected by ConfigNode::finish().
void load(const ConfigNode& node, FloatingBaseEstimatorConfig& config);

/// One sample of what the robot measures. Spans view the caller's data.
struct EstimatorInput {
  std::span<const double> q;   ///< joint positions (n_q) [rad or m]
  std::span<const double> qd;  ///< joint velocities (n_q) [rad/s or m/s]
  Eigen::Vector3d gyro = Eigen::Vector3d::Zero();   ///< angular velocity, IMU axes [rad/s]
  Eigen::Vector3d accel = Eigen::Vector3d::Zero();  ///< specific force, IMU axes [m/s^2]
  /// Force of the ground on each foot, foot frame axes [N] (ContactSource::Force; feet order).
  std::span<const Eigen::Vector3d> foot_forces = {};
  /// Planned contact of each foot (ContactSource::Schedule; feet order).
  std::span<const bool> contact_schedule = {};
  /// Contact trust of each foot in [0, 1] (ContactSource::Trust; feet order).
  std::span<const double> contact_trust = {};
  /// Acceleration of the IMU that the caller expects, world axes [m/s^2] (zero: none; must be
  /// finite). Only the orientation filter sees it: its tilt correction takes the specific force
  /// minus this acceleration (rotated into IMU axes by the last orientation) as the measured up
  /// axis. A walking robot's CoM accelerates at about 1 m/s^2 from step to step, which the
  /// plain filter takes for a tilt of about 0.1 rad and follows at its correction gain's rate.
  /// The Kalman filter's input u is always the raw specific force.
  Eigen::Vector3d expected_acceleration = Eigen::Vector3d::Zero();
};

/// The estimate after an update (world frame, base link origin).
struct FloatingBaseEstimate {
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  ///< world_R_base
  Eigen::Vector3d position = Eigen::Vector3d::Zero();               ///< p_b [m]
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();               ///< v_b [m/s]
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();       ///< omega, world [rad/s]
  Eigen::Vector3d gyro_bias = Eigen::Vector3d::Zero();              ///< b, IMU axes [rad/s]
  Eigen::Matrix3Xd foot_positions;  ///< p_i (3 x n_feet) [m]
  Eigen::VectorXd contact;          ///< contact trust c_i (n_feet) [-]
  /// The base pose (orientation, position) as one transform.
  Eigen::Isometry3d pose() const {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.linear() = orientation.toRotationMatrix();
    t.translation() = position;
    return t;
  }
};

/// Two-stage floating-base estimator (see the file comment). Construction allocates every
/// buffer; reset() and update() allocate nothing and never throw.
class FloatingBaseEstimator {
 public:
  /// Throws walk::Error for a fixed-base model, an unknown frame, an IMU not fixed to the base
  /// link, no feet, or a config out of range (naming the field).
  FloatingBaseEstimator(const RobotModel& model, const FloatingBaseEstimatorConfig& config = {});

  /// Starts from a sample: the tilt from its accelerometer, heading `yaw` (rad), zero gyro bias,
  /// the base at horizontal position `base_xy` [m] and at the height that puts the feet in
  /// contact at foot_contact_height (all feet if none is in contact), at rest.
  /// Failed (estimate unchanged) for missing or non-finite input.
  EstimatorStatus reset(const EstimatorInput& input, double yaw = 0.0,
                        const Eigen::Vector2d& base_xy = Eigen::Vector2d::Zero());
  /// One sample after a period dt [s]. Failed, with the estimate left at the last good one, for
  /// non-finite or missing input (wrong span sizes), dt <= 0, or before a successful reset().
  EstimatorStatus update(const EstimatorInput& input, double dt);

  const FloatingBaseEstimate& estimate() const { return estimate_; }
  const OrientationFilter& orientationFilter() const { return orientation_; }
  const BaseKalmanFilter& kalmanFilter() const { return kalman_; }
  const FloatingBaseEstimatorConfig& config() const { return config_; }
  int feet() const { return static_cast<int>(feet_.size()); }
  /// Frame index of foot i in the model.
  int footFrame(int i) const { return feet_[static_cast<std::size_t>(i)]; }
  bool initialized() const { return initialized_; }

 private:
  bool inputValid(const EstimatorInput& input) const;
  // Forward kinematics at (R, 0): fills relative_ and kinematic_velocity_, and the trust.
  void legKinematics(const EstimatorInput& input, const Eigen::Matrix3d& base_rotation,
                     const Eigen::Vector3d& omega);
  void publish();

  const RobotModel* model_;
  FloatingBaseEstimatorConfig config_;
  RobotData data_;
  OrientationFilter orientation_;
  BaseKalmanFilter kalman_;
  std::vector<int> feet_;
  Eigen::Quaterniond imu_to_base_ = Eigen::Quaterniond::Identity();  ///< imu_R_base
  Eigen::VectorXd qd_full_;       ///< [0; omega; qd] (nv)
  Eigen::Matrix<double, 6, Eigen::Dynamic> jacobian_;  ///< 6 x nv
  Eigen::Matrix3Xd relative_;            ///< r_i (3 x n_feet)
  Eigen::Matrix3Xd kinematic_velocity_;  ///< v_i (3 x n_feet)
  Eigen::VectorXd trust_;                ///< c_i (n_feet)
  FloatingBaseEstimate estimate_;
  bool initialized_ = false;
};

}  // namespace walk
