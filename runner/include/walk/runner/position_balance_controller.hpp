#pragma once
/// \file
/// `balance`: the closed balance loop of a position-controlled legged robot in walk-sim.
///
///   sensors -> StateObserver (estimator, CoM, DCM, foot wrenches, support polygon)
///           -> stabilizer (zmp_admittance | dcm_feedback | hip_strategy) on a constant stance
///              reference -> CoM target -> whole-body IK (feet at their stance poses, base upright)
///           -> joint position servos (kp, kd at every simulation step).
///
/// Reference: the stance at the first sample: the CoM over the centre of the support polygon
/// at its initial height, zero velocity, ZMP and DCM at the polygon centre; the sole targets are
/// the initial sole poses levelled (roll and pitch removed); the base target is upright at the
/// initial heading.
///
/// CoM target by the stabilizer's command:
///  - ComPosition (zmp_admittance): x_d of the stabilizer.
///  - Zmp (dcm_feedback, hip_strategy): the LipmComTarget (position_stabilizer.hpp) driven by
///    the desired CMP (the desired ZMP, beyond the support polygon when the hip strategy tilts
///    the trunk), within max_com_offset of the estimated CoM; and the feet realise p_d by foot
///    admittance (foot_admittance.hpp; on by default for this command, off for ComPosition).
/// The CoM height target is the reference's. The base target is upright, tilted by the
/// stabilizer's trunk tilt when it gives one (hip strategy).
///
/// A failed estimate or stabilizer update holds the last joint command and reports Failed
/// (the run stops with the reason); an IK target out of reach keeps the closest configuration.
/// update() allocates nothing and never throws.
///
/// Published references (log columns ref_*): com_x, com_y (desired CoM), zmp_x, zmp_y (desired
/// ZMP), zmp_meas_x, zmp_meas_y (filtered measured ZMP), com_est_x, com_est_y, dcm_est_x,
/// dcm_est_y (estimated CoM and DCM), cmp_x, cmp_y (desired CMP), trunk_roll, trunk_pitch
/// (desired trunk tilt, 0 without the hip strategy).

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "walk/core/robot/robot_model.hpp"
#include "walk/core/robot/whole_body_ik.hpp"
#include "walk/runner/foot_admittance.hpp"
#include "walk/runner/position_layer.hpp"
#include "walk/runner/state_observer.hpp"
#include "walk/sim/controller.hpp"
#include "walk/runner/position_stabilizer.hpp"

namespace walk::runner {

/// Configuration of the `balance` controller (scenario key controller.config).
struct PositionBalanceConfig {
  /// Key `stabilizer` (position_stabilizer.hpp).
  PositionStabilizerConfig stabilizer;
  /// Key `observer`.
  StateObserverConfig observer;
  /// The joint layer's keys (position_layer.hpp): foot_admittance, max_com_offset, servo.
  PositionLayerConfig layer;
};

/// Strict loading of controller.config (every key optional).
void load(const ConfigNode& node, PositionBalanceConfig& config);

class PositionBalanceController final : public sim::Controller {
 public:
  explicit PositionBalanceController(const PositionBalanceConfig& config = {});
  ~PositionBalanceController() override;
  std::string name() const override { return "balance"; }
  /// Loads the URDF of the context, builds the observer, stabilizer and IK (throws walk::Error
  /// on a bad robot, a gain that breaks the stabilizer's condition, or an unusable first sample).
  void reset(const sim::ControllerContext& context, const sim::SensorData& sensors) override;
  sim::ControlStatus update(const sim::SensorData& sensors, sim::JointCommand& command) override;
  std::vector<std::string> referenceNames() const override;
  const Eigen::VectorXd& references() const override { return references_; }
  std::string failureMessage() const override { return failure_; }

  const Stabilizer& stabilizer() const { return *stabilizer_; }
  const StateObserver& observer() const { return *observer_; }

 private:
  sim::ControlStatus fail(const char* why);

  PositionBalanceConfig config_;
  std::unique_ptr<RobotModel> model_;
  std::unique_ptr<StateObserver> observer_;
  std::unique_ptr<Stabilizer> stabilizer_;
  std::unique_ptr<WholeBodyIk> ik_;
  std::optional<FootAdmittance> feet_admittance_;
  double dt_ = 1e-3;
  StabilizerInput input_;
  StabilizerOutput output_;
  std::array<Eigen::Vector2d, kStabilizerMaxFeet> sole_size_{};
  std::vector<Eigen::Isometry3d> sole_targets_, feet_;
  Eigen::Isometry3d base_target_ = Eigen::Isometry3d::Identity();
  Eigen::Matrix3d base_upright_ = Eigen::Matrix3d::Identity();
  LipmComTarget com_target_;
  Eigen::VectorXd q_;
  sim::JointCommand command_;
  Eigen::VectorXd references_;
  std::string failure_;
  bool failed_ = false;
};

}  // namespace walk::runner
