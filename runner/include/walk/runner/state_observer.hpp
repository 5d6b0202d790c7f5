#pragma once
/// \file
/// What a balance controller knows of its robot at one control tick, computed only from what
/// the robot measures (sim::SensorData: encoders, IMU, foot force/torque sensors): the floating
/// base from the two-stage FloatingBaseEstimator, and from it by forward kinematics the
/// whole-body CoM and its velocity, the DCM, the sole poses, the foot wrenches in world axes,
/// which feet are in contact and their support polygon.
///
/// Per tick, with the estimated base pose T_B and velocity (v_B, omega_B) and the encoders:
///   c = CoM(T_B, q),  c_dot = J_c(T_B, q) [v_B; omega_B; qd],  xi = c_xy + c_dot_xy / w,
///   w = sqrt(g / (c_z - z_ground)), z_ground the mean height of the soles in contact;
///   foot i in contact when the normal force of its sensor exceeds contact_force;
///   the wrench of foot i in world axes, about its sole origin: (R_i f_i, R_i tau_i);
///   the support polygon the convex hull of the sole corners (sole_length x sole_width of the
///   model's legs) of the feet in contact, or of the sole centres of point feet.
/// The foot wrenches are low-pass filtered with time constant wrench_filter (0: none) before
/// any ZMP is computed from them: a stiff position-controlled robot's ZMP responds to a command
/// within one period, and the filter separates the time scales of the loop (zmp_admittance.hpp).
///
/// Construction allocates; reset() and update() allocate nothing and never throw.

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "walk/core/contact/support_polygon.hpp"
#include "walk/core/estimation/floating_base_estimator.hpp"
#include "walk/core/robot/kinematics.hpp"
#include "walk/sim/sensors.hpp"
#include "walk/stabilizers/stabilizer.hpp"

namespace walk {

class ConfigNode;

namespace runner {

/// Settings of the StateObserver.
struct StateObserverConfig {
  /// Normal force above which a foot counts as in contact for the support polygon [N] (> 0).
  double contact_force = 20.0;
  /// Time constant of the first-order low-pass on the foot wrenches [s] (>= 0; 0: none).
  double wrench_filter = 0.02;
  /// Gravity [m/s^2] (> 0), for w.
  double gravity = 9.81;
  /// The floating-base estimator (feet and imu_frame are filled from the robot when empty).
  FloatingBaseEstimatorConfig estimator;
};

/// Strict loading: contact_force, wrench_filter, gravity and the `estimator` map, all optional.
void load(const ConfigNode& node, StateObserverConfig& config);

/// The observed state of one tick (world frame of the estimator).
struct ObservedState {
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();  ///< estimated base pose
  Eigen::Vector3d base_velocity = Eigen::Vector3d::Zero();  ///< v_B [m/s]
  Eigen::Vector3d base_angular_velocity = Eigen::Vector3d::Zero();  ///< omega_B [rad/s]
  Eigen::Vector3d com = Eigen::Vector3d::Zero();            ///< c [m]
  Eigen::Vector3d com_velocity = Eigen::Vector3d::Zero();   ///< c_dot [m/s]
  Eigen::Vector2d dcm = Eigen::Vector2d::Zero();            ///< xi [m]
  double omega = 0.0;                                       ///< w [1/s]
  double ground_height = 0.0;  ///< mean sole height of the feet in contact [m]
  int foot_count = 0;
  std::array<Eigen::Isometry3d, kStabilizerMaxFeet> soles{};  ///< sole poses (world)
  std::array<StabilizerFoot, kStabilizerMaxFeet> feet{};     ///< filtered wrenches, contact
  int contacts = 0;                                          ///< feet in contact
  Eigen::Vector2d zmp = Eigen::Vector2d::Zero();  ///< ZMP of the filtered wrenches [m]
  bool zmp_valid = false;
};

class StateObserver {
 public:
  /// `feet` are the sole links in SensorData::feet order. Throws walk::Error for an unknown
  /// foot, more than kStabilizerMaxFeet feet, or a bad config (naming the field).
  StateObserver(const RobotModel& model, const std::vector<std::string>& feet,
                const StateObserverConfig& config = {});

  /// Starts the estimator from a sample (heading 0, base above the world origin). Failed for
  /// non-finite or missing input.
  EstimatorStatus reset(const sim::SensorData& sensors);
  /// One tick after dt [s]; Failed (state left at the last good one) on bad input.
  /// `expected_acceleration` (world, m/s^2): the base acceleration the controller plans, taken
  /// out of the orientation filter's tilt correction (EstimatorInput::expected_acceleration).
  EstimatorStatus update(const sim::SensorData& sensors, double dt,
                         const Eigen::Vector3d& expected_acceleration = Eigen::Vector3d::Zero());

  /// Moves the state of this tick by d in the horizontal plane: the base, CoM, DCM, ZMP, soles,
  /// wrench points and support polygon (a controller whose frame is anchored on its stance
  /// feet removes the odometry's horizontal drift this way). The next update() starts again
  /// from the estimator's own frame. Allocates nothing.
  void translate(const Eigen::Vector2d& d);

  const ObservedState& state() const { return state_; }
  const SupportPolygon& supportPolygon() const { return polygon_; }
  const FloatingBaseEstimator& estimator() const { return estimator_; }
  const StateObserverConfig& config() const { return config_; }
  /// Fills the estimate, feet, ground height and support polygon of a stabilizer input.
  void fill(StabilizerInput& input) const;

 private:
  EstimatorStatus observe(const sim::SensorData& sensors, double dt, bool first,
                          const Eigen::Vector3d& expected_acceleration);

  const RobotModel* model_;
  StateObserverConfig config_;
  FloatingBaseEstimator estimator_;
  RobotData data_;
  std::vector<int> sole_frames_;
  std::vector<Eigen::Vector2d> sole_size_;  ///< (length, width) per foot [m]
  std::vector<Eigen::Vector3d> forces_;     ///< sensor forces (foot axes) for the estimator
  std::array<ContactWrench, kStabilizerMaxFeet> raw_{};
  Eigen::Matrix3Xd com_jacobian_;
  Eigen::VectorXd v_;
  Eigen::Matrix2Xd corners_;
  int corner_count_ = 0;  ///< corners of the feet in contact in corners_
  SupportPolygon polygon_;
  ObservedState state_;
};

}  // namespace runner
}  // namespace walk
