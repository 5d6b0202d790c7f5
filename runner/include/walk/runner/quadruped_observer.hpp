#pragma once
/// \file
/// What a quadruped controller knows at one control tick, computed only from the robot's
/// sensors (sim::SensorData: encoders, IMU, foot force sensors): the floating base from the
/// two-stage FloatingBaseEstimator (MIT Cheetah 3, seed 000), then by forward kinematics at the
/// estimated base pose
///   c = CoM(T_B, q),  c_dot = J_c [v_B; omega_B; qd]          (whole-body CoM, world),
///   p_i = foot frame origin,  v_i = J_i [v_B; omega_B; qd]   (foot i, world),
///   J_i,q = the 3 x 3 block of J_i on leg i's joints           (for J^T f leg torques),
/// the roll-pitch-yaw of the base, and touch-down from the foot sensors: foot i is in contact
/// when the normal (world z) component of its measured force exceeds contact_force.
///
/// The estimator's contact trust comes from the caller (ContactSource::Trust, e.g. following
/// the gait's contact phase), from the force sensors, or from a schedule, as configured.
/// Construction allocates; reset() and update() allocate nothing and never throw.

#include <array>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "walk/core/estimation/floating_base_estimator.hpp"
#include "walk/core/robot/kinematics.hpp"
#include "walk/sim/sensors.hpp"

namespace walk {
class ConfigNode;
}

namespace walk::runner {

inline constexpr int kQuadrupedLegs = 4;

/// Settings of the QuadrupedObserver.
struct QuadrupedObserverConfig {
  /// Normal force above which a foot counts as touched down [N] (> 0).
  double contact_force = 8.0;
  /// The floating-base estimator (feet and imu_frame filled from the robot when empty;
  /// foot_contact_height is the foot sphere's radius by default).
  FloatingBaseEstimatorConfig estimator = defaultEstimator();

  static FloatingBaseEstimatorConfig defaultEstimator();
};

/// Strict loading: contact_force and the `estimator` map, both optional.
void load(const ConfigNode& node, QuadrupedObserverConfig& config);

/// The observed state of one tick (world frame of the estimator).
struct QuadrupedState {
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();  ///< estimated base pose
  Eigen::Vector3d base_velocity = Eigen::Vector3d::Zero();  ///< v_B [m/s]
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();  ///< omega_B, world [rad/s]
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();            ///< base roll, pitch, yaw [rad]
  Eigen::Vector3d com = Eigen::Vector3d::Zero();            ///< c [m]
  Eigen::Vector3d com_velocity = Eigen::Vector3d::Zero();   ///< c_dot [m/s]
  Eigen::Matrix<double, 3, kQuadrupedLegs> feet = Eigen::Matrix<double, 3, kQuadrupedLegs>::Zero();
  Eigen::Matrix<double, 3, kQuadrupedLegs> foot_velocities =
      Eigen::Matrix<double, 3, kQuadrupedLegs>::Zero();
  std::array<double, kQuadrupedLegs> normal_forces{};      ///< world z of the sensed force [N]
  std::array<bool, kQuadrupedLegs> touchdown{};            ///< normal force > contact_force
};

class QuadrupedObserver {
 public:
  /// `feet` are the foot links in SensorData::feet order (FR, FL, HR, HL), each the end of one
  /// of the model's legs of 3 joints. Throws walk::Error naming the problem.
  QuadrupedObserver(const RobotModel& model, const std::vector<std::string>& feet,
                    const QuadrupedObserverConfig& config = {});

  /// Starts the estimator from a sample (heading 0, base above the origin, all feet trusted).
  EstimatorStatus reset(const sim::SensorData& sensors);
  /// One tick after dt [s]. `trust` (4 values in [0, 1]) is the estimator's contact trust with
  /// ContactSource::Trust (ignored otherwise). Failed (state kept) on bad input.
  EstimatorStatus update(const sim::SensorData& sensors, double dt,
                         std::span<const double> trust = {});

  const QuadrupedState& state() const { return state_; }
  /// Leg i's joint Jacobian block (3 x 3, world axes) at the estimated pose.
  const Eigen::Matrix3d& legJacobian(int leg) const { return leg_jacobian_[leg]; }
  /// Indices into q of leg i's joints (from the base to the foot).
  const std::array<int, 3>& legJoints(int leg) const { return leg_joints_[leg]; }
  /// Generalised velocity [v_B; omega_B; qd] of the last update (nv).
  const Eigen::VectorXd& velocity() const { return v_; }
  /// Forward kinematics at the estimated pose (valid after update()).
  RobotData& data() { return data_; }
  const FloatingBaseEstimator& estimator() const { return estimator_; }
  const QuadrupedObserverConfig& config() const { return config_; }

 private:
  EstimatorStatus observe(const sim::SensorData& sensors);
  /// The estimator's input viewing `sensors` (and forces_); false for missing or non-finite
  /// foot forces.
  bool fillInput(const sim::SensorData& sensors, EstimatorInput& in);

  const RobotModel* model_;
  QuadrupedObserverConfig config_;
  FloatingBaseEstimator estimator_;
  RobotData data_;
  std::array<int, kQuadrupedLegs> foot_frames_{};
  std::array<std::array<int, 3>, kQuadrupedLegs> leg_joints_{};
  std::array<Eigen::Matrix3d, kQuadrupedLegs> leg_jacobian_{};
  std::vector<Eigen::Vector3d> forces_;  ///< sensor forces (foot axes) for the estimator
  std::array<double, kQuadrupedLegs> all_trusted_{1.0, 1.0, 1.0, 1.0};
  Matrix6X jacobian_;
  Eigen::Matrix3Xd com_jacobian_;
  Eigen::VectorXd v_;
  QuadrupedState state_;
};

}  // namespace walk::runner
