#include "walk/core/estimation/floating_base_estimator.hpp"

#include <algorithm>
#include <cmath>

#include "walk/core/config/config_node.hpp"
#include "walk/core/error.hpp"
#include "walk/core/robot/kinematics.hpp"

namespace walk {

void load(const ConfigNode& node, FloatingBaseEstimatorConfig& config) {
  node.optional("imu_frame", config.imu_frame);
  node.optional("feet", config.feet);
  node.optionalChoice<ContactSource>(
      "contact_source", config.contact_source,
      {{"force", ContactSource::Force},
       {"schedule", ContactSource::Schedule},
       {"trust", ContactSource::Trust}});
  node.optional("contact_force_min", config.contact_force_min, NumberCheck::nonNegative());
  node.optional("contact_force_full", config.contact_force_full, NumberCheck::positive());
  if (!(config.contact_force_full > config.contact_force_min)) {
    node.fail("contact_force_full", "expected a force > contact_force_min (" +
                                        std::to_string(config.contact_force_min) + "), got " +
                                        std::to_string(config.contact_force_full));
  }
  node.optional("foot_contact_height", config.foot_contact_height);
  node.optional("orientation", config.orientation);
  node.optional("kalman", config.kalman);
}

namespace {

int feetOf(const RobotModel& model, const FloatingBaseEstimatorConfig& config) {
  return config.feet.empty() ? static_cast<int>(model.legs().size())
                             : static_cast<int>(config.feet.size());
}

}  // namespace

FloatingBaseEstimator::FloatingBaseEstimator(const RobotModel& model,
                                             const FloatingBaseEstimatorConfig& config)
    : model_(&model),
      config_(config),
      data_(model),
      orientation_(config.orientation),
      kalman_(std::max(1, feetOf(model, config)), config.kalman) {
  if (!model.floatingBase()) {
    throw Error("FloatingBaseEstimator: the model '" + model.name() + "' has a fixed base");
  }
  require(std::isfinite(config.contact_force_min) && config.contact_force_min >= 0.0,
          "estimator.contact_force_min", "a finite number >= 0", config.contact_force_min);
  require(std::isfinite(config.contact_force_full) &&
              config.contact_force_full > config.contact_force_min,
          "estimator.contact_force_full", "a finite number > contact_force_min",
          config.contact_force_full);
  require(std::isfinite(config.foot_contact_height), "estimator.foot_contact_height",
          "a finite number", config.foot_contact_height);
  if (!model.hasFrame(config.imu_frame)) {
    throw Error("estimator.imu_frame: no frame '" + config.imu_frame + "' in " + model.source());
  }
  const Frame& imu = model.frames()[static_cast<std::size_t>(model.frameIndex(config.imu_frame))];
  if (imu.body != 0) {
    throw Error("estimator.imu_frame: '" + config.imu_frame +
                "' is not fixed to the base link '" + model.baseLink() + "'");
  }
  // base_R_imu is the placement of the IMU frame on the base body.
  imu_to_base_ = Eigen::Quaterniond(imu.placement.linear()).conjugate().normalized();
  if (config.feet.empty()) {
    for (const Leg& leg : model.legs()) feet_.push_back(leg.foot);
  } else {
    for (const std::string& name : config.feet) {
      if (!model.hasFrame(name)) {
        throw Error("estimator.feet: no frame '" + name + "' in " + model.source());
      }
      feet_.push_back(model.frameIndex(name));
    }
  }
  if (feet_.empty()) {
    throw Error("estimator.feet: no feet (give the foot frames; the model has no legs)");
  }
  const Eigen::Index n = static_cast<Eigen::Index>(feet_.size());
  qd_full_ = Eigen::VectorXd::Zero(model.nv());
  jacobian_ = Eigen::Matrix<double, 6, Eigen::Dynamic>::Zero(6, model.nv());
  relative_ = Eigen::Matrix3Xd::Zero(3, n);
  kinematic_velocity_ = Eigen::Matrix3Xd::Zero(3, n);
  trust_ = Eigen::VectorXd::Zero(n);
  estimate_.foot_positions = Eigen::Matrix3Xd::Zero(3, n);
  estimate_.contact = Eigen::VectorXd::Zero(n);
}

bool FloatingBaseEstimator::inputValid(const EstimatorInput& in) const {
  const std::size_t nq = static_cast<std::size_t>(model_->nq());
  const std::size_t n = feet_.size();
  if (in.q.size() != nq || in.qd.size() != nq || !in.gyro.allFinite() || !in.accel.allFinite() ||
      !in.expected_acceleration.allFinite()) {
    return false;
  }
  for (std::size_t j = 0; j < nq; ++j) {
    if (!std::isfinite(in.q[j]) || !std::isfinite(in.qd[j])) return false;
  }
  if (config_.contact_source == ContactSource::Force) {
    if (in.foot_forces.size() != n) return false;
    for (const Eigen::Vector3d& f : in.foot_forces) {
      if (!f.allFinite()) return false;
    }
  } else if (config_.contact_source == ContactSource::Trust) {
    if (in.contact_trust.size() != n) return false;
    for (const double c : in.contact_trust) {
      if (!(c >= 0.0 && c <= 1.0)) return false;  // also rejects NaN
    }
  } else if (in.contact_schedule.size() != n) {
    return false;
  }
  return true;
}

void FloatingBaseEstimator::legKinematics(const EstimatorInput& in,
                                          const Eigen::Matrix3d& base_rotation,
                                          const Eigen::Vector3d& omega) {
  const Eigen::Index nq = model_->nq();
  const Eigen::Map<const Eigen::VectorXd> q(in.q.data(), nq);
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.linear() = base_rotation;
  forwardKinematics(*model_, data_, base, q);
  qd_full_.segment<3>(0).setZero();
  qd_full_.segment<3>(3) = omega;
  qd_full_.tail(nq) = Eigen::Map<const Eigen::VectorXd>(in.qd.data(), nq);
  const double ramp = config_.contact_force_full - config_.contact_force_min;
  for (std::size_t i = 0; i < feet_.size(); ++i) {
    const Eigen::Index c = static_cast<Eigen::Index>(i);
    const Eigen::Isometry3d foot = framePose(*model_, data_, feet_[i]);
    relative_.col(c) = foot.translation();
    // The velocity of the material point touching the ground (foot_contact_height below the
    // frame origin): zero in stance even while a round foot rolls, which its centre does not.
    const Eigen::Vector3d contact_point =
        foot.linear().transpose() * Eigen::Vector3d(0.0, 0.0, -config_.foot_contact_height);
    frameJacobian(*model_, data_, feet_[i], jacobian_, contact_point);
    kinematic_velocity_.col(c).noalias() = -(jacobian_.topRows<3>() * qd_full_);
    if (config_.contact_source == ContactSource::Force) {
      const double normal = (foot.linear() * in.foot_forces[i]).z();
      trust_(c) = std::clamp((normal - config_.contact_force_min) / ramp, 0.0, 1.0);
    } else if (config_.contact_source == ContactSource::Trust) {
      trust_(c) = in.contact_trust[i];
    } else {
      trust_(c) = in.contact_schedule[i] ? 1.0 : 0.0;
    }
  }
}

void FloatingBaseEstimator::publish() {
  estimate_.orientation = (orientation_.orientation() * imu_to_base_).normalized();
  estimate_.angular_velocity = orientation_.orientation() * orientation_.angularVelocity();
  estimate_.gyro_bias = orientation_.gyroBias();
  estimate_.position = kalman_.basePosition();
  estimate_.velocity = kalman_.baseVelocity();
  for (int i = 0; i < kalman_.feet(); ++i) estimate_.foot_positions.col(i) = kalman_.footPosition(i);
  estimate_.contact = trust_;
}

EstimatorStatus FloatingBaseEstimator::reset(const EstimatorInput& in, double yaw,
                                             const Eigen::Vector2d& base_xy) {
  if (!inputValid(in) || !std::isfinite(yaw) || !base_xy.allFinite()) {
    return EstimatorStatus::Failed;
  }
  // The IMU heading that gives the base the heading `yaw` (equal when the IMU is aligned with
  // the base; otherwise set after the tilt, below).
  OrientationFilter trial = orientation_;  // a copy: no allocation
  if (trial.reset(in.accel, 0.0) != EstimatorStatus::Ok) return EstimatorStatus::Failed;
  const Eigen::Matrix3d base0 = (trial.orientation() * imu_to_base_).toRotationMatrix();
  const double base_yaw0 = std::atan2(base0(1, 0), base0(0, 0));
  orientation_ = trial;
  orientation_.reset(Eigen::AngleAxisd(yaw - base_yaw0, Eigen::Vector3d::UnitZ()) *
                     trial.orientation());
  const Eigen::Matrix3d rotation = (orientation_.orientation() * imu_to_base_).toRotationMatrix();
  const Eigen::Vector3d omega = orientation_.orientation() * in.gyro;
  legKinematics(in, rotation, omega);
  // Base height from the feet in contact (all feet if none is).
  double height = 0.0, weight = 0.0;
  for (Eigen::Index i = 0; i < trust_.size(); ++i) {
    height += trust_(i) * relative_(2, i);
    weight += trust_(i);
  }
  if (weight <= 0.0) {
    height = relative_.row(2).sum();
    weight = static_cast<double>(trust_.size());
  }
  const Eigen::Vector3d base(base_xy.x(), base_xy.y(), config_.foot_contact_height - height / weight);
  estimate_.foot_positions = relative_.colwise() + base;
  if (kalman_.reset(base, Eigen::Vector3d::Zero(), estimate_.foot_positions) !=
      EstimatorStatus::Ok) {
    return EstimatorStatus::Failed;
  }
  initialized_ = true;
  publish();
  return EstimatorStatus::Ok;
}

EstimatorStatus FloatingBaseEstimator::update(const EstimatorInput& in, double dt) {
  if (!initialized_ || !inputValid(in) || !std::isfinite(dt) || !(dt > 0.0)) {
    return EstimatorStatus::Failed;
  }
  // Stage 1 (state kept to restore it if stage 2 rejects the sample).
  const OrientationFilter saved = orientation_;
  const Eigen::Vector3d tilt_accel =
      in.accel - orientation_.orientation().conjugate() * in.expected_acceleration;
  if (orientation_.update(in.gyro, tilt_accel, dt) != EstimatorStatus::Ok) {
    return EstimatorStatus::Failed;
  }
  const Eigen::Quaterniond& imu = orientation_.orientation();
  const Eigen::Matrix3d rotation = (imu * imu_to_base_).toRotationMatrix();
  const Eigen::Vector3d omega = imu * orientation_.angularVelocity();
  // Stage 2.
  legKinematics(in, rotation, omega);
  const Eigen::Vector3d acceleration =
      imu * in.accel - Eigen::Vector3d(0.0, 0.0, config_.orientation.gravity);
  if (kalman_.update(dt, acceleration, relative_, kinematic_velocity_, trust_,
                     config_.foot_contact_height) != EstimatorStatus::Ok) {
    orientation_ = saved;
    return EstimatorStatus::Failed;
  }
  publish();
  return EstimatorStatus::Ok;
}

}  // namespace walk
