#include "walk/runner/position_balance_controller.hpp"

#include <cmath>

#include "walk/core/config/config_node.hpp"
#include "walk/core/error.hpp"
#include "walk/core/robot/kinematics.hpp"
#include "walk/runner/controller_model.hpp"

namespace walk::runner {

void load(const ConfigNode& node, PositionBalanceConfig& config) {
  if (node.isNull()) return;
  node.optional("stabilizer", config.stabilizer);
  node.optional("observer", config.observer);
  loadPositionLayer(node, config.layer);
}

PositionBalanceController::PositionBalanceController(const PositionBalanceConfig& config)
    : config_(config) {}

PositionBalanceController::~PositionBalanceController() = default;

std::vector<std::string> PositionBalanceController::referenceNames() const {
  return {"com_x",      "com_y",      "zmp_x",     "zmp_y",     "zmp_meas_x",
          "zmp_meas_y", "com_est_x",  "com_est_y", "dcm_est_x", "dcm_est_y",
          "cmp_x",      "cmp_y",      "trunk_roll", "trunk_pitch"};
}

void PositionBalanceController::reset(const sim::ControllerContext& context,
                                      const sim::SensorData& sensors) {
  model_ = loadControllerModel(context, "balance");
  dt_ = context.control_period;
  observer_ = std::make_unique<StateObserver>(*model_, context.robot.feet, config_.observer);
  if (observer_->reset(sensors) != EstimatorStatus::Ok) {
    throw Error("controller balance: the first sensor sample is unusable (non-finite)");
  }
  const ObservedState& s = observer_->state();
  if (s.contacts == 0 || observer_->supportPolygon().empty()) {
    throw Error("controller balance: no foot is in contact at the start");
  }
  const double com_height = s.com.z() - s.ground_height;
  stabilizer_ = makePositionStabilizer(config_.stabilizer, *model_, sensors.q, s.base, com_height,
                                       config_.observer.gravity, dt_,
                                       "controller.config.stabilizer");
  const bool zmp_command = stabilizer_->command() == StabilizerCommand::Zmp;
  if (config_.layer.foot_admittance_enabled.value_or(zmp_command)) {
    feet_admittance_.emplace(config_.layer.foot_admittance);
  } else {
    feet_admittance_.reset();
  }

  IkSettings ik;
  ik.restarts = 0;
  ik.max_iterations = 20;
  ik.position_tolerance = 1e-9;
  ik.orientation_tolerance = 1e-9;
  ik_ = std::make_unique<WholeBodyIk>(*model_, ik);

  // The stance reference.
  const Eigen::Vector2d centre = observer_->supportPolygon().centroid();
  StabilizerReference& ref = input_.reference;
  ref.com_position = Eigen::Vector3d(centre.x(), centre.y(), s.com.z());
  ref.com_velocity.setZero();
  ref.zmp = centre;
  ref.dcm = centre;
  const int feet = s.foot_count;
  sole_targets_.resize(static_cast<std::size_t>(feet));
  feet_.resize(static_cast<std::size_t>(feet));
  for (int i = 0; i < feet; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const Eigen::Isometry3d& sole = s.soles[k];
    const double yaw = std::atan2(sole.linear()(1, 0), sole.linear()(0, 0));
    Eigen::Isometry3d level = Eigen::Isometry3d::Identity();
    level.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    level.translation() = sole.translation();
    sole_targets_[k] = level;
    sole_size_[k] = Eigen::Vector2d(model_->legs()[k].sole_length, model_->legs()[k].sole_width);
  }
  const Eigen::Matrix3d& rb = s.base.linear();
  const double base_yaw = std::atan2(rb(1, 0), rb(0, 0));
  base_target_ = s.base;
  base_upright_ = Eigen::AngleAxisd(base_yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  base_target_.linear() = base_upright_;
  com_target_ = LipmComTarget(config_.layer.max_com_offset);
  com_target_.reset(s.com.head<2>(), Eigen::Vector2d::Zero());
  q_ = sensors.q;
  stabilizer_->reset();
  if (feet_admittance_) feet_admittance_->reset();

  command_ = sim::JointCommand::zero(sensors.q);
  command_.kp.setConstant(config_.layer.servo_kp);
  command_.kd.setConstant(config_.layer.servo_kd);
  references_ = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(referenceNames().size()));
  failed_ = false;
  failure_.clear();
}

sim::ControlStatus PositionBalanceController::fail(const char* why) {
  if (!failed_) {
    failed_ = true;
    failure_ = std::string("controller balance: ") + why;  // once: allocation accepted here
  }
  return sim::ControlStatus::Failed;
}

sim::ControlStatus PositionBalanceController::update(const sim::SensorData& sensors,
                                                     sim::JointCommand& command) {
  command = command_;  // the last good command unless this tick succeeds
  if (failed_) return sim::ControlStatus::Failed;
  if (observer_->update(sensors, dt_) != EstimatorStatus::Ok) {
    return fail("state estimation failed (non-finite or missing sensor data)");
  }
  // No foot loaded (before the first contact forces, or in the air): nothing to balance on;
  // the last posture is held.
  if (observer_->state().contacts == 0) return sim::ControlStatus::Ok;
  observer_->fill(input_);
  if (stabilizer_->update(input_, output_) != StabilizerStatus::Ok) {
    return fail(describe(output_.failure));
  }
  const ObservedState& s = observer_->state();
  const Eigen::Vector3d com =
      com_target_.comTarget(stabilizer_->command(), output_, s.com.head<2>(),
                            s.com_velocity.head<2>(), s.omega, input_.reference.com_position.z(), dt_);
  if (feet_admittance_) {
    feet_admittance_->update(output_.zmp, s.feet, s.soles, sole_size_, s.foot_count, dt_);
    for (std::size_t k = 0; k < feet_.size(); ++k) {
      feet_[k] = feet_admittance_->apply(static_cast<int>(k), sole_targets_[k]);
    }
  } else {
    for (std::size_t k = 0; k < feet_.size(); ++k) feet_[k] = sole_targets_[k];
  }
  if (output_.has_trunk_tilt) {
    base_target_.linear() = (Eigen::AngleAxisd(output_.trunk_tilt.x(), Eigen::Vector3d::UnitX()) *
                             Eigen::AngleAxisd(output_.trunk_tilt.y(), Eigen::Vector3d::UnitY()))
                                .toRotationMatrix() *
                            base_upright_;
  }
  const IkResult ik = ik_->solveCom(com, base_target_, feet_, q_, 1e-7, 8);
  if (ik.status == IkStatus::InvalidInput || !q_.allFinite()) {
    return fail("whole-body IK got a non-finite target");
  }
  command_.q = q_;
  command = command_;

  references_ << com.x(), com.y(), output_.zmp.x(), output_.zmp.y(), s.zmp.x(), s.zmp.y(),
      s.com.x(), s.com.y(), s.dcm.x(), s.dcm.y(), output_.cmp.x(), output_.cmp.y(),
      output_.has_trunk_tilt ? output_.trunk_tilt.x() : 0.0,
      output_.has_trunk_tilt ? output_.trunk_tilt.y() : 0.0;
  return sim::ControlStatus::Ok;
}

}  // namespace walk::runner
