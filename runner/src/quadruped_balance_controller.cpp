#include "walk/runner/quadruped_balance_controller.hpp"

#include <algorithm>
#include <cmath>

#include "walk/core/config/config_node.hpp"
#include "walk/core/error.hpp"
#include "walk/core/math/rpy.hpp"
#include "walk/core/math/so3.hpp"
#include "walk/core/robot/kinematics.hpp"
#include "walk/models/single_rigid_body.hpp"
#include "walk/runner/quadruped_parts.hpp"

namespace walk::runner {

namespace {

constexpr std::array<const char*, kQuadrupedLegs> kLegNames = {"FR", "FL", "HR", "HL"};
constexpr double kGravity = 9.81;

// K e for the diagonal gains k in the heading frame Rz: Rz diag(k) Rz^T e.
Eigen::Vector3d headingGain(const Eigen::Matrix3d& Rz, const Eigen::Vector3d& k,
                            const Eigen::Vector3d& e) {
  return Rz * k.cwiseProduct(Rz.transpose() * e);
}

}  // namespace

void load(const ConfigNode& node, QuadrupedBalanceConfig& config) {
  if (node.isNull()) return;
  node.optional("observer", config.observer);
  if (const auto c = node.optionalChild("commands")) {
    load(*c, config.commands);
    // A pose schedule: the balance controller stands on its four feet.
    const auto& list = config.commands.commands();
    for (std::size_t i = 0; i < list.size(); ++i) {
      const QuadrupedCommand& q = list[i];
      if (q.gait != "stand") {
        (*c)[i].fail("gait", "quadruped_balance stands: expected gait stand, got " + q.gait);
      }
      if (q.velocity.norm() != 0.0) {
        (*c)[i].fail("velocity", "quadruped_balance stands: expected velocity [0, 0]");
      }
      if (q.yaw_rate != 0.0) {
        (*c)[i].fail("yaw_rate", "quadruped_balance stands: expected yaw_rate 0");
      }
    }
  }
  if (const auto g = node.optionalChild("gains")) {
    const NumberCheck gain = NumberCheck::between(0.0, 1e5);
    g->optional("kp", config.kp, gain);
    g->optional("kd", config.kd, gain);
    g->optional("kp_rotation", config.kp_rotation, gain);
    g->optional("kd_rotation", config.kd_rotation, gain);
  }
  if (const auto q = node.optionalChild("qp")) {
    q->optional("S", config.weights.S, NumberCheck::between(0.0, 1e8));
    q->optional("alpha", config.weights.alpha, NumberCheck::between(0.0, 1e3));
    q->optional("beta", config.weights.beta, NumberCheck::between(0.0, 1e3));
    if (!(config.weights.alpha + config.weights.beta > 0.0)) {
      q->fail("alpha", "expected alpha + beta > 0 (a strictly convex QP)");
    }
    q->optional("mu", config.mu, NumberCheck::between(1e-3, 10.0));
    q->optional("f_min", config.f_min, NumberCheck::between(0.0, 1e5));
    q->optional("f_max", config.f_max, NumberCheck::between(1e-3, 1e5));
    if (!(config.f_max > config.f_min)) q->fail("f_max", "expected f_max > f_min");
    q->optional("max_iterations", config.max_iterations, NumberCheck::between(1, 1e6));
  }
  if (const auto i = node.optionalChild("inertia")) {
    if (i->isSequence()) {
      Eigen::Vector3d d;
      i->read(d, NumberCheck::between(1e-6, 1e3));
      config.inertia = d;
    } else {
      config.inertia_source = i->readChoice({"base", "robot"}) == 0 ? BalanceInertia::Base
                                                                    : BalanceInertia::Robot;
      config.inertia.reset();
    }
  }
  if (const auto r = node.optionalChild("reference")) {
    r->optional("max_velocity", config.max_velocity, NumberCheck::between(1e-3, 100.0));
    r->optional("max_angular_velocity", config.max_angular_velocity,
                NumberCheck::between(1e-3, 100.0));
    r->optional("bandwidth", config.bandwidth, NumberCheck::between(0.1, 1e3));
  }
  node.optional("stance_damping", config.stance_damping, NumberCheck::between(0.0, 1e4));
  node.optional("joint_damping", config.joint_damping, NumberCheck::between(0.0, 100.0));
  node.optional("failure_damping", config.failure_damping, NumberCheck::between(0.0, 100.0));
  node.optional("max_tilt", config.max_tilt, NumberCheck::between(0.01, 3.2));
}

QuadrupedBalanceController::QuadrupedBalanceController(const QuadrupedBalanceConfig& config)
    : config_(config) {}

QuadrupedBalanceController::~QuadrupedBalanceController() = default;

std::vector<std::string> QuadrupedBalanceController::referenceNames() const {
  std::vector<std::string> names = {
      "com_ref_x",       "com_ref_y",       "com_ref_z",       "com_x",
      "com_y",           "com_z",           "com_vel_ref_x",   "com_vel_ref_y",
      "com_vel_ref_z",   "roll_ref",        "pitch_ref",       "yaw_ref",
      "roll",            "pitch",           "yaw",             "wrench_fx",
      "wrench_fy",       "wrench_fz",       "wrench_mx",       "wrench_my",
      "wrench_mz",       "wrench_error_fx", "wrench_error_fy", "wrench_error_fz",
      "wrench_error_mx", "wrench_error_my", "wrench_error_mz"};
  for (const char* leg : kLegNames) {
    const std::string l(leg);
    for (const char* q : {"_contact", "_fx", "_fy", "_fz"}) names.push_back(l + q);
  }
  names.push_back("qp_status");
  names.push_back("qp_iterations");
  return names;
}

QuadrupedBalanceController::Vector6 QuadrupedBalanceController::commandedPose(
    const QuadrupedCommand& c) const {
  Vector6 p;
  const double cy = std::cos(start_yaw_), sy = std::sin(start_yaw_);
  p(0) = start_com_.x() + cy * c.offset.x() - sy * c.offset.y();
  p(1) = start_com_.y() + sy * c.offset.x() + cy * c.offset.y();
  p(2) = (c.height > 0.0 ? ground_ + c.height : start_com_.z()) + c.offset.z();
  p(3) = c.rpy.x();
  p(4) = c.rpy.y();
  p(5) = start_yaw_ + c.rpy.z();
  return p;
}

void QuadrupedBalanceController::reset(const sim::ControllerContext& context,
                                       const sim::SensorData& sensors) {
  QuadrupedParts parts =
      makeQuadrupedParts(context, sensors, config_.observer, "quadruped_balance");
  model_ = std::move(parts.model);
  observer_ = std::move(parts.observer);
  legs_ = std::move(parts.legs);
  const int n = model_->nq();
  dt_ = context.control_period;
  const QuadrupedState& s = observer_->state();

  // The body: the robot's mass; the base link's own inertia about the whole-body CoM (parallel
  // axes), the composite inertia, or the configured one (base axes).
  const SingleRigidBodyConfig robot = singleRigidBodyFromRobot(*model_, sensors.q);
  mass_ = robot.mass;
  if (config_.inertia) {
    inertia_ = config_.inertia->asDiagonal();
  } else if (config_.inertia_source == BalanceInertia::Robot) {
    inertia_ = robot.inertia;
  } else {
    inertia_ = baseInertiaAboutCom(*model_, sensors.q);
  }

  // The start: CoM, heading, and the ground under the feet (their spheres' lowest points).
  foot_radius_ = config_.observer.estimator.foot_contact_height;
  start_com_ = s.com;
  start_yaw_ = s.rpy.z();
  ground_ = 0.0;
  for (int i = 0; i < kQuadrupedLegs; ++i) ground_ += s.feet(2, i) - foot_radius_;
  ground_ /= kQuadrupedLegs;
  // The reference starts at the current pose, at rest; it moves toward the first command.
  pose_ << s.com, s.rpy.x(), s.rpy.y(), start_yaw_;
  ramp_ = pose_;
  rate_.setZero();

  // The QP: sized by a first solve (carrying the weight), so update() allocates nothing.
  for (int i = 0; i < kQuadrupedLegs; ++i) {
    ContactPoint& c = contacts_[static_cast<std::size_t>(i)];
    c.position = s.feet.col(i) - Eigen::Vector3d(0.0, 0.0, foot_radius_);
    c.orientation.setIdentity();
    c.mu = config_.mu;
    c.f_min = config_.f_min;
    c.f_max = config_.f_max;
    active_[static_cast<std::size_t>(i)] = true;
    trust_[static_cast<std::size_t>(i)] = 1.0;
  }
  ContactForceDistributionSettings qp_settings;
  qp_settings.qp.max_iterations = config_.max_iterations;
  qp_ = std::make_unique<ContactForceDistribution>(kQuadrupedLegs, qp_settings);
  forces_ = ContactForces{};
  ContactSet set;
  set.points = contacts_;
  set.point_active = active_;
  set.reference = s.com;
  wrench_.setZero();
  wrench_(2) = mass_ * kGravity;
  const QpStatus status = qp_->solveBalance(set, wrench_, config_.weights, forces_);
  if (status != QpStatus::Optimal) {
    throw Error(std::string("controller.config.qp: the balance QP carrying the robot's weight "
                            "at the start is not solved (") +
                toString(status) + "): check mu, f_min, f_max and the weights");
  }
  qp_status_ = 0;
  tick_ = 0;
  tau_ = Eigen::VectorXd::Zero(n);
  output_.reset("quadruped_balance", sensors.q, context.robot.effort_limits,
                config_.joint_damping, config_.failure_damping);
  references_ = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(referenceNames().size()));
}

sim::ControlStatus QuadrupedBalanceController::update(const sim::SensorData& sensors,
                                                      sim::JointCommand& command) {
  command = output_.command();
  if (output_.failed()) return sim::ControlStatus::Failed;

  // State: a foot's measurement is trusted while its sensor saw contact at the last tick.
  if (observer_->update(sensors, dt_, trust_) != EstimatorStatus::Ok) {
    return output_.fail("state estimation failed (non-finite or missing sensor data)", command);
  }
  const QuadrupedState& s = observer_->state();
  for (int i = 0; i < kQuadrupedLegs; ++i) {
    trust_[static_cast<std::size_t>(i)] = s.touchdown[static_cast<std::size_t>(i)] ? 1.0 : 0.0;
  }
  const Eigen::Matrix3d& R = s.base.linear();
  if (std::acos(std::clamp(R(2, 2), -1.0, 1.0)) > config_.max_tilt) {
    return output_.fail("the base tilted beyond max_tilt (a fall)", command);
  }

  // The reference: the command's pose, rate-limited, then a critically damped second-order
  // filter (continuous position and rate).
  const Vector6 target = commandedPose(config_.commands.at(tick_ * dt_));
  for (int j = 0; j < 6; ++j) {
    const double step = (j < 3 ? config_.max_velocity : config_.max_angular_velocity) * dt_;
    ramp_(j) += std::clamp(target(j) - ramp_(j), -step, step);
  }
  const double wn = config_.bandwidth;
  rate_ += (wn * wn * (ramp_ - pose_) - 2.0 * wn * rate_) * dt_;
  pose_ += rate_ * dt_;
  const Eigen::Vector3d rpy_d = pose_.tail<3>();
  const Eigen::Matrix3d R_d = rpyToRotation(rpy_d);
  const Eigen::Vector3d omega_d =
      rpyRateToWorldAngularVelocity(rpy_d) * Eigen::Vector3d(rate_.tail<3>());

  // Desired accelerations by PD in the commanded heading frame, and the body wrench b_d.
  const Eigen::Matrix3d Rz = rotationZ(rpy_d.z());
  const Eigen::Vector3d pdd_d =
      headingGain(Rz, config_.kp, Eigen::Vector3d(pose_.head<3>()) - s.com) +
      headingGain(Rz, config_.kd, Eigen::Vector3d(rate_.head<3>()) - s.com_velocity);
  const Eigen::Vector3d wd_d =
      headingGain(Rz, config_.kp_rotation, rotationError(R_d, R)) +
      headingGain(Rz, config_.kd_rotation, omega_d - s.angular_velocity);
  wrench_.head<3>() = mass_ * (pdd_d + Eigen::Vector3d(0.0, 0.0, kGravity));
  wrench_.tail<3>() = R * (inertia_ * (R.transpose() * wd_d));

  // The contact forces: the four feet at their spheres' lowest points.
  for (int i = 0; i < kQuadrupedLegs; ++i) {
    contacts_[static_cast<std::size_t>(i)].position =
        s.feet.col(i) - Eigen::Vector3d(0.0, 0.0, foot_radius_);
  }
  ContactSet set;
  set.points = contacts_;
  set.point_active = active_;
  set.reference = s.com;
  const QpStatus status = qp_->solveBalance(set, wrench_, config_.weights, forces_);
  qp_status_ = static_cast<int>(status);
  if (status != QpStatus::Optimal || !forces_.point_forces.allFinite()) {
    return output_.fail("the balance QP was not solved", command);
  }

  // Leg torques: every leg in stance.
  legs_->computeBias(*observer_);
  for (int i = 0; i < kQuadrupedLegs; ++i) {
    legs_->stance(*observer_, i, Eigen::Vector3d(forces_.point_forces.col(i)),
                  config_.stance_damping, tau_);
  }
  ++tick_;
  if (output_.apply(tau_, command) != sim::ControlStatus::Ok) return sim::ControlStatus::Failed;

  // References.
  Eigen::Index r = 0;
  auto put = [&](double v) { references_(r++) = v; };
  for (int j = 0; j < 3; ++j) put(pose_(j));
  for (int j = 0; j < 3; ++j) put(s.com(j));
  for (int j = 0; j < 3; ++j) put(rate_(j));
  for (int j = 0; j < 3; ++j) put(rpy_d(j));
  for (int j = 0; j < 3; ++j) put(s.rpy(j));
  for (int j = 0; j < 6; ++j) put(wrench_(j));
  for (int j = 0; j < 6; ++j) put(forces_.wrench_error(j));
  for (int i = 0; i < kQuadrupedLegs; ++i) {
    put(s.touchdown[static_cast<std::size_t>(i)] ? 1.0 : 0.0);
    for (int j = 0; j < 3; ++j) put(forces_.point_forces(j, i));
  }
  put(qp_status_);
  put(forces_.iterations);
  return sim::ControlStatus::Ok;
}

}  // namespace walk::runner
