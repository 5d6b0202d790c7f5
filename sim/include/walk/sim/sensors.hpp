#pragma once
/// \file
/// What the robot's sensors report: joint encoders, an IMU with seeded noise and bias, foot
/// force/torque sensors and the ZMP measured from them. The ground truth (base state, CoM, IMU
/// orientation) is read separately into a GroundTruth, which no controller receives.
///
/// IMU model (frame I = the IMU link frame with its offset):
///   gyro  = R_I^T omega + b_g + n_g,
///   accel = R_I^T (a - g) + b_a + n_a    (specific force; at rest it reads +9.81 along up),
/// with omega, a the IMU's angular velocity and the acceleration of its origin over the last
/// step (world), g the world gravity, b_* constant biases drawn once per run from
/// N(0, bias^2) per axis and n_* white noise drawn from N(0, noise^2) per axis and sample.
/// Draws come from std::mt19937_64 seeded by the run's seed (Box-Muller), so they are the same
/// on every platform.
///
/// The ZMP of the sensed foot wrenches placed at the TRUE sole poses is ground truth (a robot
/// knows its sole poses only through its estimate), so it is in GroundTruth::zmp, for the log:
/// from the foot wrenches f_i, tau_i at sole origins p_i (world axes):
///   F = sum f_i,  T = sum (tau_i + p_i x f_i),
///   p_x = (p_z F_x - T_y) / F_z,  p_y = (T_x + p_z F_y) / F_z,
/// on the plane z = p_z, the mean height of the loaded soles; valid when F_z > 1 N.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "walk/sim/ground_truth.hpp"
#include "walk/sim/robot.hpp"

namespace walk::sim {

/// Largest IMU noise or bias standard deviation accepted (keeps sigma * N(0, 1) far from
/// overflow).
inline constexpr double kMaxImuSigma = 1e6;

/// IMU placement and noise.
struct ImuConfig {
  /// Link carrying the IMU; empty means the base link.
  std::string link;
  /// IMU origin in the link frame [m].
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  /// IMU orientation in the link frame as roll, pitch, yaw (R = Rz(y) Ry(p) Rx(r)) [rad].
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();
  /// Standard deviation of the gyro white noise per sample [rad/s] (>= 0).
  double gyro_noise = 0.0;
  /// Standard deviation of the constant gyro bias [rad/s] (>= 0).
  double gyro_bias = 0.0;
  /// Standard deviation of the accelerometer white noise per sample [m/s^2] (>= 0).
  double accel_noise = 0.0;
  /// Standard deviation of the constant accelerometer bias [m/s^2] (>= 0).
  double accel_bias = 0.0;
};

/// One IMU sample.
struct ImuReading {
  Eigen::Vector3d gyro = Eigen::Vector3d::Zero();   ///< angular velocity, IMU frame [rad/s]
  Eigen::Vector3d accel = Eigen::Vector3d::Zero();  ///< specific force, IMU frame [m/s^2]
};

/// Everything a controller may read at one control tick: what the robot measures, no ground
/// truth (that is GroundTruth). Sized once by Sensors::resize().
struct SensorData {
  double time = 0.0;  ///< simulated time [s]
  Eigen::VectorXd q;    ///< joint positions (n) [rad or m]
  Eigen::VectorXd qd;   ///< joint velocities (n) [rad/s or m/s]
  Eigen::VectorXd tau;  ///< actuator torques of the last step (n) [N m or N]
  ImuReading imu;
  /// Foot force/torque sensors, in RobotConfig::feet order (sole frames).
  std::vector<FootWrench> feet;
};

/// Reads a robot's sensors. The noise generator is seeded once; reads allocate nothing.
/// The measured ZMP above (world) of foot wrenches `feet` (sole frames) at the sole frames
/// `soles` (same order and size): false, and zmp zero, when the soles carry F_z <= 1 N.
/// Allocates nothing, never throws.
bool measuredZmp(const std::vector<FootWrench>& feet, const std::vector<Eigen::Isometry3d>& soles,
                 Eigen::Vector3d& zmp);

class Sensors {
 public:
  /// Throws walk::Error for an unknown IMU link or negative noise figures.
  Sensors(Robot& robot, const ImuConfig& imu, std::uint64_t seed);

  /// Fills `out` (sized with resize() first) from the robot's current state at `time`.
  void read(double time, SensorData& out);
  /// Fills `out` with the robot's true state at `time` (for the log and scoring only).
  void readGroundTruth(double time, GroundTruth& out) const;
  /// Sizes a SensorData for this robot.
  void resize(SensorData& out) const;

  /// The IMU's constant biases drawn for this run (IMU frame).
  const Eigen::Vector3d& gyroBias() const { return gyro_bias_; }
  const Eigen::Vector3d& accelBias() const { return accel_bias_; }

 private:
  double gaussian();
  Eigen::Vector3d gaussian3(double sigma);

  Robot* robot_;
  ImuConfig config_;
  // Scratch of readGroundTruth(): true sole frames and foot wrenches (one per foot).
  mutable std::vector<Eigen::Isometry3d> soles_;
  mutable std::vector<FootWrench> truth_feet_;
  int imu_link_ = 0;
  Eigen::Isometry3d imu_offset_ = Eigen::Isometry3d::Identity();
  std::mt19937_64 rng_;
  bool has_spare_ = false;
  double spare_ = 0.0;
  Eigen::Vector3d gyro_bias_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_bias_ = Eigen::Vector3d::Zero();
};

/// Rotation from roll, pitch, yaw: Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Matrix3d rotationFromRpy(const Eigen::Vector3d& rpy);

}  // namespace walk::sim
