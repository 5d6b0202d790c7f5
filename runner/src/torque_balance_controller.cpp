#include "walk/runner/torque_balance_controller.hpp"

#include <algorithm>
#include <cmath>

#include "walk/core/config/config_node.hpp"
#include "walk/core/error.hpp"
#include "walk/core/robot/dynamics.hpp"
#include "walk/core/robot/kinematics.hpp"
#include "walk/runner/controller_model.hpp"

namespace walk::runner {

namespace {
constexpr double kNullSpaceDamping = 1e-6;  // lambda of the posture projector
}  // namespace

void load(const ConfigNode& node, TorqueBalanceConfig& config) {
  if (node.isNull()) return;
  const NumberCheck non_negative = NumberCheck::between(0.0, 1e7);
  if (const auto p = node.optionalChild("passivity")) {
    PassivityConfig& c = config.passivity;
    p->optional("com_stiffness", c.com_stiffness, non_negative);
    p->optional("com_damping", c.com_damping, non_negative);
    p->optional("orientation_stiffness", c.orientation_stiffness, non_negative);
    p->optional("orientation_damping", c.orientation_damping, non_negative);
    if (const auto w = p->optionalChild("weights")) {
      w->optional("force", c.weights.force, NumberCheck::positive());
      w->optional("torque", c.weights.torque, NumberCheck::positive());
      w->optional("regularization", c.weights.regularization, NumberCheck::positive());
    }
    p->optional("mu", c.mu, NumberCheck::between(1e-3, 10.0));
  }
  node.optional("observer", config.observer);
  node.optional("joint_damping", config.joint_damping, NumberCheck::between(0.0, 1e4));
  if (const auto s = node.optionalChild("posture")) {
    s->optional("kp", config.posture_kp, NumberCheck::between(0.0, 1e6));
    s->optional("kd", config.posture_kd, NumberCheck::between(0.0, 1e4));
  }
}

TorqueBalanceController::TorqueBalanceController(const TorqueBalanceConfig& config)
    : config_(config) {}

TorqueBalanceController::~TorqueBalanceController() = default;

std::vector<std::string> TorqueBalanceController::referenceNames() const {
  return {"com_x",    "com_y",    "com_z",    "com_est_x", "com_est_y", "com_est_z",
          "force_x",  "force_y",  "force_z",  "torque_x",  "torque_y",  "torque_z",
          "zmp_x",    "zmp_y",    "zmp_meas_x", "zmp_meas_y"};
}

void TorqueBalanceController::reset(const sim::ControllerContext& context,
                                    const sim::SensorData& sensors) {
  model_ = loadControllerModel(context, "torque_balance");
  const int n = model_->nq();
  if (sensors.q.size() != n || context.robot.effort_limits.size() != n) {
    throw Error("controller torque_balance: the robot has " + std::to_string(n) +
                " joints but the sensors or limits give another count");
  }
  data_ = std::make_unique<RobotData>(*model_);
  dt_ = context.control_period;
  observer_ = std::make_unique<StateObserver>(*model_, context.robot.feet, config_.observer);
  if (observer_->reset(sensors) != EstimatorStatus::Ok) {
    throw Error("controller torque_balance: the first sensor sample is unusable (non-finite)");
  }
  const ObservedState& s = observer_->state();
  if (s.contacts == 0 || observer_->supportPolygon().empty()) {
    throw Error("controller torque_balance: no foot is in contact at the start");
  }
  sole_frames_.clear();
  double sole_length = -1.0, sole_width = -1.0;
  for (const std::string& foot : context.robot.feet) {
    const int frame = model_->frameIndex(foot);
    sole_frames_.push_back(frame);
    double l = 0.0, w = 0.0;
    for (const Leg& leg : model_->legs()) {
      if (leg.foot == frame) {
        l = leg.sole_length;
        w = leg.sole_width;
      }
    }
    if (sole_length >= 0.0 && (l != sole_length || w != sole_width)) {
      throw Error("controller torque_balance: the feet have different sole sizes");
    }
    sole_length = l;
    sole_width = w;
  }
  PassivityConfig pc = config_.passivity;
  pc.mass = model_->totalMass();
  pc.gravity = config_.observer.gravity;
  pc.control_period = dt_;
  pc.sole_length = sole_length > 0.0 && sole_width > 0.0 ? sole_length : 0.0;
  pc.sole_width = sole_length > 0.0 && sole_width > 0.0 ? sole_width : 0.0;
  try {
    stabilizer_ = std::make_unique<Passivity>(pc);
  } catch (const Error& e) {
    throw Error(std::string("controller.config.passivity: ") + e.what());
  }

  // The stance reference.
  const Eigen::Vector2d centre = observer_->supportPolygon().centroid();
  StabilizerReference& ref = input_.reference;
  ref.com_position = Eigen::Vector3d(centre.x(), centre.y(), s.com.z());
  ref.com_velocity.setZero();
  ref.zmp = centre;
  ref.dcm = centre;
  const Eigen::Matrix3d& rb = s.base.linear();
  const double yaw = std::atan2(rb(1, 0), rb(0, 0));
  ref.base_orientation = Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  ref.base_angular_velocity.setZero();
  stabilizer_->reset();

  const int nv = model_->nv();
  const int feet = static_cast<int>(sole_frames_.size());
  contact_torques_ = std::make_unique<ContactTorques>(*model_);
  jacobian_ = Matrix6X::Zero(6, nv);
  stance_ = Eigen::MatrixXd::Zero(6 * feet, n);
  y_ = Eigen::VectorXd::Zero(6 * feet);
  for (int k = 1; k <= kStabilizerMaxFeet; ++k) {
    const auto i = static_cast<std::size_t>(k - 1);
    const int m = k <= feet ? 6 * k : 0;
    gram_[i] = Eigen::MatrixXd::Identity(m, m);
    // compute() sizes the factor (and sets its info; Eigen's LLT(size) leaves the info
    // uninitialised, so it is never copied).
    if (m > 0) llt_[i].compute(gram_[i]);
  }
  tau_ = Eigen::VectorXd::Zero(n);
  posture_ = Eigen::VectorXd::Zero(n);
  q0_ = sensors.q;
  effort_ = context.robot.effort_limits;

  command_ = sim::JointCommand::zero(sensors.q);
  command_.kd.setConstant(config_.joint_damping);
  references_ = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(referenceNames().size()));
  failed_ = false;
  failure_.clear();
}

sim::ControlStatus TorqueBalanceController::fail(const char* why) {
  if (!failed_) {
    failed_ = true;
    failure_ = std::string("controller torque_balance: ") + why;  // once: allocation accepted
  }
  return sim::ControlStatus::Failed;
}

sim::ControlStatus TorqueBalanceController::update(const sim::SensorData& sensors,
                                                   sim::JointCommand& command) {
  command = command_;  // the last good command unless this tick succeeds
  if (failed_) return sim::ControlStatus::Failed;
  if (observer_->update(sensors, dt_) != EstimatorStatus::Ok) {
    return fail("state estimation failed (non-finite or missing sensor data)");
  }
  const ObservedState& s = observer_->state();
  if (s.contacts == 0) return sim::ControlStatus::Ok;  // in the air: hold the last command
  observer_->fill(input_);
  if (stabilizer_->update(input_, output_) != StabilizerStatus::Ok) {
    return fail(describe(output_.failure));
  }

  // tau = g_q - sum J_i,q^T w_i at the estimated base pose (contact_torques.hpp), over the
  // feet in contact; their joint Jacobians stacked for the posture's null space.
  const int n = model_->nq();
  forwardKinematics(*model_, *data_, s.base, sensors.q);
  int stance = 0;
  for (std::size_t i = 0; i < sole_frames_.size(); ++i) {
    if (!input_.feet[i].in_contact) continue;
    loaded_frames_[static_cast<std::size_t>(stance)] = sole_frames_[i];
    loaded_wrenches_[static_cast<std::size_t>(stance)] = output_.foot_wrenches[i];
    frameJacobian(*model_, *data_, sole_frames_[i], jacobian_);
    stance_.middleRows(6 * stance, 6) = jacobian_.rightCols(n);
    ++stance;
  }
  const auto count = static_cast<std::size_t>(stance);
  contact_torques_->compute(*data_, std::span<const int>(loaded_frames_.data(), count),
                            std::span<const ContactWrench>(loaded_wrenches_.data(), count), tau_);

  // Posture PD projected onto the null space of the stance joint Jacobian.
  posture_ = config_.posture_kp * (q0_ - sensors.q) - config_.posture_kd * sensors.qd;
  if (stance > 0) {
    const auto k = static_cast<std::size_t>(stance - 1);
    const int m = 6 * stance;
    const auto J = stance_.topRows(m);
    Eigen::MatrixXd& gram = gram_[k];
    gram.noalias() = J * J.transpose();
    gram.diagonal().array() += kNullSpaceDamping;
    llt_[k].compute(gram);
    auto y = y_.head(m);
    y.noalias() = J * posture_;
    llt_[k].solveInPlace(y);
    posture_.noalias() -= J.transpose() * y;
  }
  tau_ += posture_;
  if (!tau_.allFinite()) return fail("non-finite joint torques");
  command_.tau = tau_.cwiseMax(-effort_).cwiseMin(effort_);
  command = command_;

  const Eigen::Vector3d& F = stabilizer_->force();
  const Eigen::Vector3d& T = stabilizer_->torque();
  references_ << input_.reference.com_position, s.com, F, T, output_.zmp, s.zmp;
  return sim::ControlStatus::Ok;
}

}  // namespace walk::runner
