#pragma once
/// \file
/// The stabilizer of a position-controlled controller (`balance`, `walking`), chosen by name in
/// a scenario, and the CoM target it drives.
///
/// YAML (controller.config.stabilizer): `type` (zmp_admittance | dcm_feedback | hip_strategy)
/// and that stabilizer's gains, all optional: k_x, k_p, max_com_offset (zmp_admittance); k_p,
/// k_i, integral_limit (dcm_feedback); those and return_stiffness, return_damping, max_tilt
/// (hip_strategy). What a scenario cannot know is filled from the robot when the stabilizer is
/// built: the CoM height above the soles, gravity, the control period, and for the hip strategy
/// the mass and the trunk inertia (the base body's rotational inertia about the whole-body CoM,
/// about world x and y: its own plus m d^2).
///
/// LipmComTarget: for a stabilizer whose command is a ZMP (dcm_feedback, hip_strategy), the CoM
/// target of the whole-body IK is the LIPM driven by the desired CMP from the estimated CoM,
///   a = w^2 (c_xy - p_cmp) + a_ref,   v_d <- v_d + dt a,   x_d <- x_d + dt v_d,
/// (a_ref the reference's own acceleration beyond its LIPM part, zero for a stance), so that a
/// robot tracking x_d has its CMP at p_cmp; |x_d - c_xy| <= max_offset per axis, where x_d is
/// pulled back and v_d set to the estimated velocity (a foot tipping over its edge cannot follow,
/// and the integration would otherwise run away).

#include <memory>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "walk/core/robot/robot_model.hpp"
#include "walk/stabilizers/dcm_feedback.hpp"
#include "walk/stabilizers/hip_strategy.hpp"
#include "walk/stabilizers/zmp_admittance.hpp"

namespace walk {

class ConfigNode;

namespace runner {

struct PositionStabilizerConfig {
  std::string type = "zmp_admittance";
  ZmpAdmittanceConfig zmp_admittance;
  DcmFeedbackConfig dcm_feedback;
  HipStrategyConfig hip_strategy;
};

/// Strict loading of the stabilizer map (see the file comment).
void load(const ConfigNode& node, PositionStabilizerConfig& config);

/// Builds the stabilizer for a robot whose CoM is com_height above the soles, at the given
/// configuration (joints q, base pose) for the trunk inertia. Throws walk::Error prefixed with
/// `key` (e.g. "controller.config.stabilizer") for gains that break the stabilizer's condition.
std::unique_ptr<Stabilizer> makePositionStabilizer(const PositionStabilizerConfig& config,
                                                   const RobotModel& model,
                                                   const Eigen::VectorXd& q,
                                                   const Eigen::Isometry3d& base,
                                                   double com_height, double gravity,
                                                   double control_period, const std::string& key);

/// A ZmpAdmittance of `config` with the robot's CoM height above the soles, gravity and
/// control period filled in. Throws walk::Error prefixed with `key` for gains that break
/// Choi's condition.
std::unique_ptr<ZmpAdmittance> makeZmpAdmittance(ZmpAdmittanceConfig config, double com_height,
                                                 double gravity, double control_period,
                                                 const std::string& key);

/// The LIPM CoM target (see the file comment). Allocation-free.
class LipmComTarget {
 public:
  explicit LipmComTarget(double max_offset = 0.02) : max_offset_(max_offset) {}
  /// Starts at the CoM c (x-y) with velocity v.
  void reset(const Eigen::Vector2d& c, const Eigen::Vector2d& v) {
    position_ = c;
    velocity_ = v;
  }
  /// One period: from the estimated CoM c, c_dot, the desired CMP, w and a_ref.
  const Eigen::Vector2d& update(const Eigen::Vector2d& c, const Eigen::Vector2d& c_dot,
                                const Eigen::Vector2d& cmp, double omega,
                                const Eigen::Vector2d& reference_acceleration, double dt);
  /// The whole-body IK's CoM target of a tick: the stabilizer's CoM (output.com_position) for a
  /// ComPosition command; for a Zmp command this target driven by output.cmp (update() with no
  /// reference acceleration) at the height `height`.
  Eigen::Vector3d comTarget(StabilizerCommand command, const StabilizerOutput& output,
                            const Eigen::Vector2d& c, const Eigen::Vector2d& c_dot, double omega,
                            double height, double dt);
  const Eigen::Vector2d& position() const { return position_; }
  const Eigen::Vector2d& velocity() const { return velocity_; }

 private:
  double max_offset_;
  Eigen::Vector2d position_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d velocity_ = Eigen::Vector2d::Zero();
};

}  // namespace runner
}  // namespace walk
