#pragma once
/// \file
/// Passivity-based balancing of a torque-controlled legged robot (Hyon and Cheng 2006; Ott, Roa
/// and Hirzinger, Humanoids 2011; seed 001): a compliant CoM and trunk-orientation law gives a
/// desired net wrench on the robot, which is distributed over the feet in contact.
///
/// World frame, z up, SI units; forces are those of the ground on the robot.
///
///   F = M g e_z - K_P (c - c_d) - K_D (c_dot - c_dot_d)                     (3) [N]
///   T = K_R log(R_d R^T) - D_R (omega - omega_d)                            (3) [N m]
///
/// c, c_dot the estimated CoM and its velocity, c_d, c_dot_d the reference's; R the estimated
/// base orientation (world_R_base) and omega its angular velocity (world axes), R_d, omega_d the
/// reference's (StabilizerReference::base_orientation, base_angular_velocity); K_P, K_D, K_R, D_R
/// diagonal in world axes (per axis x, y, z). F is the net ground-reaction force, T its moment
/// about the CoM. With the ground reaction equal to (F, T) the centroidal dynamics are
///   M c_ddot = F + M g0 = -K_P (c - c_d) - K_D (c_dot - c_dot_d),   L_dot = T,
/// a spring-damper on the CoM (gravity compensated) and a rotational spring-damper on the
/// orientation with the storage function V = 1/2 e' K_R e, e = log(R_d R^T) (passive).
///
/// Distribution (walk::ContactForceDistribution::solvePassivity, contact_force_distribution.hpp):
///
///   f = argmin a1 |F - G_F f|^2 + a2 |T - G_T f|^2 + a3 |f|^2,   a1 >> a2 >> a3,
///
/// one force per corner of each sole in contact (the sole rectangle sole_length x sole_width
/// centred on the foot's sole frame, StabilizerFoot::sole), each in the friction pyramid of
/// coefficient mu with a non-negative normal component (unilateral contact). Forces at the
/// corners keep each foot's centre of pressure inside its sole. With sole_length = sole_width = 0
/// the feet are point contacts (one force each, the quadruped). Feet not in contact carry zero.
/// A demand the contacts can produce is reproduced up to the bias of the regularisation, which
/// with no constraint active is that of the regularised least squares,
/// G f - w_d = -a3 (S G G' + a3 I)^-1 w_d: of order (a3/a2) |w_d| / (K l^2) in moment for K
/// forces with lever arms l, below 1e-6 N and 1e-5 N m for the biped with the default weights
/// (tested); the split of the load between the feet is resolved to eps (a1/a3) M g ~ 1e-3 N.
/// A demand they cannot produce (CoP out of the soles, traction beyond friction) is met in
/// force first (a1), then in moment (a2): under a push beyond the ankle's reach the CoM force
/// is kept and the trunk orientation gives (a hip strategy without a bound on the lean).
///
/// Output: foot_wrenches[i] = the net wrench of foot i's corner forces (world axes, moment about
/// its sole origin, point = sole origin), has_foot_wrenches = true; zmp = the ZMP of those
/// wrenches on the plane z = ground_height; com_position / com_velocity = the reference's;
/// measured_zmp = the sole sensors' ZMP (or zmp when none). force() and torque() give (F, T),
/// distribution() the QP result (achieved wrench, vertex forces).
///
/// Failure (status Failed, the run's controller stops): a non-finite input (also a non-finite
/// sole pose of a foot in contact, as NonFiniteEstimate), no foot in contact (NoContact), a QP
/// that returns no finite optimum (ForceDistributionFailed). The output then holds the last
/// good CoM and ZMP targets and the last good foot wrenches (zero wrenches, has_foot_wrenches
/// false, when nothing good was produced since reset()); every field is finite.
///
/// update() allocates nothing (every buffer is sized in the constructor for kStabilizerMaxFeet
/// feet) and never throws.

#include <array>

#include "walk/core/wrench/contact_force_distribution.hpp"
#include "walk/stabilizers/stabilizer.hpp"

namespace walk {

class ConfigNode;

/// Parameters of Passivity. Every field is a required YAML key of the same name (vectors as
/// [x, y, z] sequences, `weights` a map {force, torque, regularization}).
struct PassivityConfig {
  /// Total mass M [kg], > 0.
  double mass = 41.21;
  /// Gravity g [m/s^2], > 0.
  double gravity = 9.81;
  /// Control period dt [s], > 0 (the law is static; reported by controlPeriod()).
  double control_period = 0.001;
  /// K_P: CoM stiffness per world axis [N/m], >= 0.
  Eigen::Vector3d com_stiffness = Eigen::Vector3d(1500.0, 1500.0, 6000.0);
  /// K_D: CoM damping per world axis [N s/m], >= 0.
  Eigen::Vector3d com_damping = Eigen::Vector3d(300.0, 300.0, 600.0);
  /// K_R: orientation stiffness per world axis [N m/rad], >= 0.
  Eigen::Vector3d orientation_stiffness = Eigen::Vector3d(300.0, 300.0, 150.0);
  /// D_R: orientation damping per world axis [N m s/rad], >= 0.
  Eigen::Vector3d orientation_damping = Eigen::Vector3d(30.0, 30.0, 15.0);
  /// a1 >= a2 >= a3 > 0 (a1 >> a2 >> a3 intended).
  PassivityWeights weights;
  /// Friction coefficient of the QP's pyramids, > 0 (keep it below the ground's: the pyramid
  /// circumscribes the cone, innerPyramidMu(mu) = mu / sqrt(2) inscribes it).
  double mu = 0.5;
  /// Sole rectangle of every foot, centred on its sole frame [m]: both > 0 (surface contacts)
  /// or both 0 (point feet).
  double sole_length = 0.19;
  double sole_width = 0.095;
};

/// Strict YAML loading (errors name the key).
void load(const ConfigNode& node, PassivityConfig& config);

class Passivity final : public Stabilizer {
 public:
  /// Throws walk::Error naming the field (PassivityConfig.mass, ...) on a bad config.
  explicit Passivity(const PassivityConfig& config = {});
  Passivity(const Passivity& other);
  Passivity& operator=(const Passivity&) = delete;
  ~Passivity() override;

  /// Replaces the config (same checks as the constructor) and resets.
  void configure(const PassivityConfig& config);
  const PassivityConfig& config() const { return config_; }

  /// Desired net force F and moment about the CoM T of the last successful update.
  const Eigen::Vector3d& force() const { return force_; }
  const Eigen::Vector3d& torque() const { return torque_; }
  /// The QP result of the last update (achieved wrench G f, vertex forces, status).
  const ContactForces& distribution() const { return forces_; }

  const char* name() const override { return "passivity"; }
  StabilizerCommand command() const override { return StabilizerCommand::FootWrenches; }
  double controlPeriod() const override { return config_.control_period; }
  std::unique_ptr<Stabilizer> clone() const override;
  void reset() override;
  StabilizerStatus update(const StabilizerInput& input, StabilizerOutput& output) override;

 private:
  StabilizerStatus fail(const StabilizerInput& input, StabilizerFailure failure,
                        StabilizerOutput& output);

  PassivityConfig config_;
  std::unique_ptr<ContactForceDistribution> qp_;
  std::array<SurfaceContact, kStabilizerMaxFeet> surfaces_{};
  std::array<ContactPoint, kStabilizerMaxFeet> points_{};
  std::array<bool, kStabilizerMaxFeet> active_{};
  ContactForces forces_;
  Eigen::Vector3d force_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque_ = Eigen::Vector3d::Zero();
  bool has_last_ = false;
  StabilizerOutput last_;
};

}  // namespace walk
