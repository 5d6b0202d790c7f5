#pragma once
/// \file
/// Kajita's cart-table model of a walking biped, one horizontal axis.
///
/// A cart of mass M runs on a massless table of height z_c: the cart position x is the CoM,
/// the foot of the table the ZMP p. Taking the CoM jerk u = dddx as the input, the
/// continuous-time model is
///
///   d/dt [x; xd; xdd] = [0 1 0; 0 0 1; 0 0 0] [x; xd; xdd] + [0; 0; 1] u,
///   p = x - (z_c / g) xdd,
///
/// and its exact zero-order-hold discretisation with sample period T reads
///
///   s(k+1) = A s(k) + B u(k),   A = [1 T T^2/2; 0 1 T; 0 0 1],   B = [T^3/6; T^2/2; T],
///   p(k)   = C s(k),            C = [1 0 -z_c/g],
///
/// with s = [x; xd; xdd] (3 x 1) in [m, m/s, m/s^2], u in [m/s^3], p in [m]. The same model
/// holds for each horizontal axis (x forward, y left, world frame) independently.

#include <Eigen/Core>

namespace walk {

/// Parameters of the cart-table model.
struct CartTableConfig {
  /// Constant height z_c of the CoM above the ground [m], > 0.
  double com_height = 0.8;
  /// Sample period T of the discrete model [s], > 0.
  double sample_period = 0.005;
  /// Magnitude of gravity g [m/s^2], > 0.
  double gravity = 9.81;
};

/// Discrete cart-table model (immutable after construction).
class CartTableModel {
 public:
  using State = Eigen::Vector3d;            ///< [x; xd; xdd] (3 x 1) [m, m/s, m/s^2]
  using StateMatrix = Eigen::Matrix3d;      ///< A (3 x 3)
  using InputMatrix = Eigen::Vector3d;      ///< B (3 x 1)
  using OutputMatrix = Eigen::RowVector3d;  ///< C (1 x 3)

  /// Builds A, B, C; throws walk::Error naming the parameter when one is not finite and > 0.
  explicit CartTableModel(const CartTableConfig& config = {});

  const CartTableConfig& config() const { return config_; }
  /// State matrix A (3 x 3).
  const StateMatrix& A() const { return a_; }
  /// Input matrix B (3 x 1), input the CoM jerk [m/s^3].
  const InputMatrix& B() const { return b_; }
  /// Output matrix C (1 x 3): the ZMP p = x - (z_c/g) xdd.
  const OutputMatrix& C() const { return c_; }
  /// Sample period T [s].
  double samplePeriod() const { return config_.sample_period; }
  /// z_c / g [s^2].
  double heightOverGravity() const { return config_.com_height / config_.gravity; }
  /// Natural frequency of the linear inverted pendulum w = sqrt(g / z_c) [1/s].
  double naturalFrequency() const;

  /// One sample: s(k+1) = A s(k) + B u(k).
  State next(const State& s, double jerk) const { return a_ * s + b_ * jerk; }
  /// ZMP of a state: p = C s [m].
  double zmp(const State& s) const { return c_.dot(s); }

 private:
  CartTableConfig config_;
  StateMatrix a_;
  InputMatrix b_;
  OutputMatrix c_;
};

}  // namespace walk
