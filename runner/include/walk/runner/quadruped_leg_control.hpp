#pragma once
/// \file
/// Leg control of a torque-controlled quadruped at the control rate (MIT Cheetah 3; seeds 000
/// and 002), per leg i with its 3 x 3 joint Jacobian J_i (world axes, at the estimated pose):
///
///   stance  tau_i = h_i - J_i^T (f_i + d v),
///   swing   tau_i = h_i + J_i^T [K_p (p_d - p) + K_d (v_d - v) + Lambda_i a_d],
///
/// f_i the ground-reaction force on foot i wanted by the MPC or the balance QP (world), d a
/// light damping of the stance foot's world velocity v (zero when it stays put, so it does not
/// resist the body's motion over the foot, as joint damping would), p, v
/// the foot's position and velocity and p_d, v_d, a_d its swing reference (world), Lambda_i the
/// leg's operational-space inertia (J_i M_i^-1 J_i^T)^-1 (dynamics.hpp) and h_i the leg's rows
/// of the nonlinear effects h(q, v) = C(q, v) v + g(q) (rnea.hpp): the leg's own weight and
/// its Coriolis and centrifugal torques. Why: a leg's joint rows of M vd + h = tau + J^T f read
/// tau = h_i - J_i^T f_i in stance once the leg's own acceleration is neglected, and
/// M_i qdd = tau - h_i for a swing leg, whose foot then accelerates by
/// J_i M_i^-1 J_i^T F = Lambda_i^-1 F for tau = h_i + J_i^T F (the J_dot qd term of the foot
/// acceleration is left out). Position errors use the world frame: the seed's body-frame
/// errors R^T (p_d - p) rotated back are the same vectors.
///
/// Construction allocates; every other call allocates nothing and never throws.

#include <array>

#include <Eigen/Core>

#include "walk/core/robot/robot_data.hpp"
#include "walk/core/robot/robot_model.hpp"
#include "walk/runner/quadruped_observer.hpp"

namespace walk::runner {

/// Swing gains (world axes).
struct SwingGains {
  Eigen::Vector3d kp = Eigen::Vector3d(1000.0, 1000.0, 1000.0);  ///< K_p [N/m]
  Eigen::Vector3d kd = Eigen::Vector3d(12.0, 12.0, 12.0);     ///< K_d [N s/m]
  bool feedforward = true;  ///< add Lambda a_d
};

class QuadrupedLegControl {
 public:
  /// Throws walk::Error if the observer's legs are not legs of `model`.
  QuadrupedLegControl(const RobotModel& model, const QuadrupedObserver& observer);

  /// The nonlinear effects at the observer's last state; call once per tick before the legs.
  void computeBias(QuadrupedObserver& observer);

  /// Stance torques of leg i into tau (n, the leg's rows only) for the ground force f (world).
  void stance(const QuadrupedObserver& observer, int leg, const Eigen::Vector3d& force,
              double damping, Eigen::Ref<Eigen::VectorXd> tau) const;
  /// Swing torques of leg i into tau for the reference (p_d, v_d, a_d), world.
  void swing(QuadrupedObserver& observer, int leg, const Eigen::Vector3d& p_d,
             const Eigen::Vector3d& v_d, const Eigen::Vector3d& a_d, const SwingGains& gains,
             Eigen::Ref<Eigen::VectorXd> tau);

  /// The Cartesian swing force of the last swing() of leg i [N] (for logs).
  const Eigen::Vector3d& swingForce(int leg) const { return swing_force_[leg]; }

 private:
  const RobotModel* model_;
  std::array<int, kQuadrupedLegs> model_leg_{};  ///< index into model.legs() per foot
  Eigen::VectorXd h_;                            ///< (nv)
  Eigen::MatrixXd lambda_;                       ///< (3 x 3)
  std::array<Eigen::Vector3d, kQuadrupedLegs> swing_force_{};
};

}  // namespace walk::runner
