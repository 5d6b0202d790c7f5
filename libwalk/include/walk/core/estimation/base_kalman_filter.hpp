#pragma once
/// \file
/// Second stage of the floating-base estimator (MIT Cheetah 3, seed 000): a linear Kalman
/// filter on the base position and velocity and the foot positions, driven by the IMU
/// acceleration and corrected by the leg kinematics.
///
/// State (N = 6 + 3 n, n feet), world frame:  x = [p_b; v_b; p_1; ...; p_n]  [m, m/s, m].
/// Input: the base acceleration u = R a + g (world, gravity (0, 0, -g) added back) [m/s^2].
/// Process model over dt:
///   p_b <- p_b + v_b dt + u dt^2 / 2,   v_b <- v_b + u dt,   p_i <- p_i,
///   Q = dt diag(q_p I3, q_v I3, q_f s_1 I3, ..., q_f s_n I3),   s_i = 1 + (1 - c_i) F,
/// with c_i in [0, 1] the trust in the contact of foot i (1: stance, 0: swing) and F the
/// swing noise factor, so a swing foot may move while a stance foot stays put.
/// Measurements (M = 7 n), per foot i:
///   r_i = p_i - p_b           (3; foot relative to the base, world axes, from the forward
///                              kinematics of the encoders with the estimated orientation)
///   v_b                       (3; -(J_i qd + omega x r_i), the base velocity that keeps foot
///                              i at rest)
///   h_i = e_z' p_i            (1; the foot's height, the ground's in contact)
/// with variances R = diag(r_p s_i I3, r_v s_i I3, r_h s_i): measurements of swing feet are
/// given little weight. Prediction  x- = A x + B u,  P- = A P A' + Q;  update
///   K = P- C' (C P- C' + R)^{-1},  x+ = x- + K (y - C x-),
///   P+ = (I - K C) P- (I - K C)' + K R K'   (Joseph form, kept symmetric positive definite).
///
/// Absolute horizontal position and yaw are not observable from these measurements: the
/// horizontal variance of p_b and of the stance feet grows like q_f t.

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <array>
#include <vector>

#include "walk/core/estimation/estimator_status.hpp"

namespace walk {

class ConfigNode;

/// Noise figures of the Kalman filter (defaults from the MIT Cheetah 3 software: imu process
/// 0.02, foot process 0.002, foot position 0.001, velocity 0.1, height 0.001, trust factor 100;
/// there the base blocks of Q are scaled by dt/20 and 9.81 dt/20, folded in here).
struct BaseKalmanFilterConfig {
  /// q_p, process noise of the base position per second [m^2/s] (> 0).
  double base_position_process = 0.02 / 20.0;
  /// q_v, process noise of the base velocity per second [m^2/s^3] (> 0).
  double base_velocity_process = 0.02 * 9.81 / 20.0;
  /// q_f, process noise of a stance foot's position per second [m^2/s] (> 0).
  double foot_position_process = 0.002;
  /// r_p, variance of the kinematic foot position r_i [m^2] (> 0).
  double foot_position_measurement = 0.001;
  /// r_v, variance of the kinematic base velocity [m^2/s^2] (> 0).
  double foot_velocity_measurement = 0.1;
  /// r_h, variance of the height of a foot in contact [m^2] (> 0).
  double foot_height_measurement = 0.001;
  /// F, growth of the foot noise (process and measurement) of a swing foot [-] (>= 0).
  double swing_noise_factor = 100.0;
  /// Initial standard deviation of the base position, base velocity and foot positions
  /// [m, m/s, m] (> 0).
  double initial_position_sigma = 0.01;
  double initial_velocity_sigma = 0.1;
  double initial_foot_sigma = 0.01;
};

/// Reads the fields above as optional keys of the same name (positive numbers, the swing noise
/// factor >= 0); unknown keys are rejected by ConfigNode::finish().
void load(const ConfigNode& node, BaseKalmanFilterConfig& config);
/// Throws walk::Error naming the field of an out-of-range value ("kalman.foot_height_measurement").
void validate(const BaseKalmanFilterConfig& config, const char* prefix = "kalman");

/// The linear Kalman filter of the file comment for a fixed number of feet. Every matrix is
/// allocated in the constructor; reset() and update() allocate nothing and never throw.
///
/// A, Q, C and R never couple the x, y and z axes, so neither do P, S and K: their entries
/// between two axes stay exactly 0. The matrix products of update() are taken axis by axis
/// over the axis' own indices only (gathered into compact blocks), in the order and so with the
/// rounding of the dense products, the other entries left at their 0.
class BaseKalmanFilter {
 public:
  /// Throws walk::Error for feet < 1 or a config out of range.
  BaseKalmanFilter(int feet, const BaseKalmanFilterConfig& config = {});

  /// Sets the state to [p_b; v_b; p_1..p_n] (foot_positions 3 x n, world) and the covariance to
  /// the initial sigmas. Failed (state unchanged) for wrong sizes or non-finite values.
  EstimatorStatus reset(const Eigen::Vector3d& base_position, const Eigen::Vector3d& base_velocity,
                        const Eigen::Ref<const Eigen::Matrix3Xd>& foot_positions);

  /// One prediction with the base acceleration `acceleration` (world, gravity included:
  /// R a + g) [m/s^2] over dt [s], then one update with, per foot i (columns, 3 x n):
  /// `foot_relative` r_i = p_i - p_b (world axes) [m], `base_velocity` the kinematic v_b
  /// [m/s], the contact height `ground_height` [m], and the contact trust c_i in [0, 1]
  /// (`contact`, n x 1). The height measured for a foot with c_i < 1 is
  /// c_i ground_height + (1 - c_i) e_z' p_i-, so a swing foot is not pulled to the ground.
  /// Failed (state and covariance unchanged) for wrong sizes, non-finite input, dt <= 0,
  /// c_i outside [0, 1], or a numerically singular innovation covariance.
  EstimatorStatus update(double dt, const Eigen::Vector3d& acceleration,
                         const Eigen::Ref<const Eigen::Matrix3Xd>& foot_relative,
                         const Eigen::Ref<const Eigen::Matrix3Xd>& base_velocity,
                         const Eigen::Ref<const Eigen::VectorXd>& contact,
                         double ground_height = 0.0);

  int feet() const { return feet_; }
  /// State x (N x 1) and covariance P (N x N).
  const Eigen::VectorXd& state() const { return x_; }
  const Eigen::MatrixXd& covariance() const { return P_; }
  Eigen::Vector3d basePosition() const { return x_.segment<3>(0); }
  Eigen::Vector3d baseVelocity() const { return x_.segment<3>(3); }
  Eigen::Vector3d footPosition(int i) const { return x_.segment<3>(6 + 3 * i); }
  /// Innovation y - C x- of the last update (M x 1).
  const Eigen::VectorXd& innovation() const { return innovation_; }
  const BaseKalmanFilterConfig& config() const { return config_; }

 private:
  BaseKalmanFilterConfig config_;
  int feet_ = 0;
  Eigen::VectorXd x_, x_saved_;           // N
  Eigen::MatrixXd P_, P_saved_;           // N x N
  Eigen::MatrixXd A_, Q_, C_, AP_;        // N x N, N x N, M x N, N x N
  Eigen::VectorXd y_, innovation_, r_;    // M (r_: diagonal of R)
  Eigen::MatrixXd S_;                     // M x M
  Eigen::MatrixXd PCt_, K_, Kt_;          // N x M, N x M, M x N
  Eigen::LLT<Eigen::MatrixXd> llt_;       // of S (M x M)
  std::array<std::vector<int>, 3> state_axis_;        // per axis: its state indices, ascending
  std::array<std::vector<int>, 3> measurement_axis_;  // per axis: its measurement indices
  std::vector<double> work_storage_;                  // the blocks of one axis (M x M each)
  std::array<double*, 7> work_{};
};

}  // namespace walk
