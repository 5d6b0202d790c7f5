#pragma once
/// \file
/// `torque_balance`: the closed balance loop of a torque-controlled legged robot in walk-sim
/// (scenario `robot.actuation: torque`), passivity-based (Hyon 2006, Ott 2011; seed 001).
///
///   sensors -> StateObserver (estimator, CoM and its velocity, soles, contacts)
///           -> passivity (passivity.hpp): desired net wrench (F, T) on a constant stance
///              reference, distributed over the soles in contact -> ground-on-foot wrenches w_i
///           -> joint torques
///
///     tau = g_q(T_B, q) - sum_i J_i,q^T w_i  +  P (K_q (q_0 - q) - D_q qd)       (n)
///
/// with g_q the joint rows of the floating-base gravity vector g (dynamics.hpp) at the
/// estimated base pose T_B, J_i,q the joint columns of foot i's sole-frame Jacobian (6 x n,
/// rows [linear; angular], world axes, about the sole origin) and w_i = [f_i; m_i] the desired
/// wrench about the sole origin. Why: the equations of motion M vd + h = S^T tau + sum J_i^T w_i
/// at rest (vd = 0, v = 0, h = g) read on the joint rows g_q = tau + sum J_i,q^T w_i, so the
/// torques above make the ground reactions w_i the static equilibrium; the base rows then
/// balance exactly when sum w_i equals the gravity-compensating wrench, which is what the
/// passivity law's F = M g e_z - ... asks. The posture term: joint PD toward the initial posture
/// q_0, projected by P = I - J_q^T (J_q J_q^T + lambda I)^-1 J_q onto the null space of the
/// stance feet's joint Jacobian J_q (6 k x n, lambda = 1e-6), so it changes no contact force at
/// rest (it acts on swing legs and redundant joints only; in double support of a 6-joint-leg
/// biped J_q is square and P ~ 0). Every torque is saturated at its effort limit.
///
/// Joint damping: `joint_damping` D_j is sent as the actuators' kd (qd_ref = 0, kp = 0), which
/// walk-sim evaluates explicitly at every simulation step h: stable only while
/// D_j h < 2 I_eff of the lightest joint mode (tests/sim/test_torque_actuation.cpp: 300 N m s/rad
/// at 1 ms shakes the biped off its feet, 30 stands). It damps the internal motion that the
/// CoM and trunk springs do not see.
///
/// Reference: the stance at the first sample: the CoM over the centre of the support polygon at
/// its initial height, at rest; the base upright at the initial heading.
///
/// A failed estimate or stabilizer update (NaN, infeasible QP) holds the last torque command and
/// reports Failed (the run stops with the reason). No foot in contact: the last command is held.
/// update() allocates nothing and never throws.
///
/// Published references (log columns ref_*): com_x, com_y, com_z (desired CoM), com_est_x,
/// com_est_y, com_est_z (estimated CoM), force_x, force_y, force_z (F), torque_x, torque_y,
/// torque_z (T about the CoM), zmp_x, zmp_y (ZMP of the desired foot wrenches), zmp_meas_x,
/// zmp_meas_y (filtered measured ZMP).

#include <array>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Cholesky>

#include "walk/core/robot/kinematics.hpp"
#include "walk/core/robot/robot_model.hpp"
#include "walk/runner/contact_torques.hpp"
#include "walk/runner/state_observer.hpp"
#include "walk/sim/controller.hpp"
#include "walk/stabilizers/passivity.hpp"

namespace walk::runner {

/// Configuration of the `torque_balance` controller (scenario key controller.config).
struct TorqueBalanceConfig {
  /// Key `passivity`: com_stiffness, com_damping, orientation_stiffness, orientation_damping,
  /// weights {force, torque, regularization}, mu (all optional). mass, gravity, control_period
  /// and the sole size are filled at reset() from the model and the loop.
  PassivityConfig passivity;
  /// Key `observer`.
  StateObserverConfig observer;
  /// Actuator joint damping D_j [N m s/rad] (key joint_damping), >= 0.
  double joint_damping = 5.0;
  /// Null-space posture PD K_q [N m/rad], D_q [N m s/rad] (key posture: {kp, kd}), >= 0.
  double posture_kp = 50.0;
  double posture_kd = 2.0;
};

/// Strict loading of controller.config (every key optional).
void load(const ConfigNode& node, TorqueBalanceConfig& config);

class TorqueBalanceController final : public sim::Controller {
 public:
  explicit TorqueBalanceController(const TorqueBalanceConfig& config = {});
  ~TorqueBalanceController() override;
  std::string name() const override { return "torque_balance"; }
  /// Loads the URDF of the context, builds the observer and the passivity stabilizer (throws
  /// walk::Error on a bad robot, bad gains, or an unusable first sample).
  void reset(const sim::ControllerContext& context, const sim::SensorData& sensors) override;
  sim::ControlStatus update(const sim::SensorData& sensors, sim::JointCommand& command) override;
  std::vector<std::string> referenceNames() const override;
  const Eigen::VectorXd& references() const override { return references_; }
  std::string failureMessage() const override { return failure_; }

  const Passivity& stabilizer() const { return *stabilizer_; }
  const StateObserver& observer() const { return *observer_; }
  /// The last joint torques before saturation (n) [N m].
  const Eigen::VectorXd& unsaturatedTorques() const { return tau_; }

 private:
  sim::ControlStatus fail(const char* why);

  TorqueBalanceConfig config_;
  std::unique_ptr<RobotModel> model_;
  std::unique_ptr<RobotData> data_;
  std::unique_ptr<StateObserver> observer_;
  std::unique_ptr<Passivity> stabilizer_;
  double dt_ = 1e-3;
  StabilizerInput input_;
  StabilizerOutput output_;
  std::vector<int> sole_frames_;
  std::unique_ptr<ContactTorques> contact_torques_;
  std::array<int, kStabilizerMaxFeet> loaded_frames_{};
  std::array<ContactWrench, kStabilizerMaxFeet> loaded_wrenches_{};
  Matrix6X jacobian_;         ///< one sole Jacobian (6 x nv)
  Eigen::MatrixXd stance_;    ///< stance joint Jacobian rows (6 kStabilizerMaxFeet x n)
  /// J_q J_q^T + lambda I and its Cholesky factor, per number k of stance feet (6 k x 6 k).
  std::array<Eigen::MatrixXd, kStabilizerMaxFeet> gram_{};
  std::array<Eigen::LLT<Eigen::MatrixXd>, kStabilizerMaxFeet> llt_{};
  Eigen::VectorXd y_;         ///< J_q tau_0, then (J_q J_q^T + lambda I)^-1 J_q tau_0 (6 k)
  Eigen::VectorXd tau_, posture_, q0_, effort_;
  sim::JointCommand command_;
  Eigen::VectorXd references_;
  std::string failure_;
  bool failed_ = false;
};

}  // namespace walk::runner
