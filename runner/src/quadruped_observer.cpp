#include "walk/runner/quadruped_observer.hpp"

#include "walk/core/config/config_node.hpp"
#include "walk/core/error.hpp"
#include "walk/core/math/rpy.hpp"
#include "walk/models/robots.hpp"

namespace walk::runner {

FloatingBaseEstimatorConfig QuadrupedObserverConfig::defaultEstimator() {
  FloatingBaseEstimatorConfig c;
  c.contact_source = ContactSource::Trust;
  c.foot_contact_height = robots::kQuadrupedFootRadius;
  // A trotting body bounces and pitches at the gait's frequency: the accelerometer's specific
  // force is vertical only on average. A slow correction without the gate (which admits a
  // biased subset of samples) and without bias integration (which absorbs the periodic error)
  // keeps the tilt within 0.005 rad in a 0.5 m/s trot (it was 0.03 with the biped's settings,
  // and each 0.01 rad of tilt error leaks g * 0.01 = 0.1 m/s^2 into the velocity estimate).
  // The price: a constant gyro bias b tilts the estimate by b / correction_gain (0.01 rad for
  // the 0.001 rad/s of the shipped IMU).
  c.orientation.correction_gain = 0.1;
  c.orientation.bias_gain = 0.0;
  c.orientation.acceleration_gate = 10.0;
  return c;
}

void load(const ConfigNode& node, QuadrupedObserverConfig& config) {
  if (node.isNull()) return;
  node.optional("contact_force", config.contact_force, NumberCheck::between(1e-3, 1e5));
  node.optional("estimator", config.estimator);
}

QuadrupedObserver::QuadrupedObserver(const RobotModel& model,
                                     const std::vector<std::string>& feet,
                                     const QuadrupedObserverConfig& config)
    : model_(&model),
      config_(config),
      estimator_(model,
                 [&] {
                   FloatingBaseEstimatorConfig c = config.estimator;
                   if (c.feet.empty()) c.feet = feet;
                   return c;
                 }()),
      data_(model) {
  if (feet.size() != static_cast<std::size_t>(kQuadrupedLegs)) {
    throw Error("quadruped observer: expected 4 feet (FR, FL, HR, HL), got " +
                std::to_string(feet.size()));
  }
  if (!(config.contact_force > 0.0)) {
    throw Error("quadruped observer: contact_force must be > 0");
  }
  for (int i = 0; i < kQuadrupedLegs; ++i) {
    const int frame = model.frameIndex(feet[static_cast<std::size_t>(i)]);
    foot_frames_[static_cast<std::size_t>(i)] = frame;
    bool found = false;
    for (const Leg& leg : model.legs()) {
      if (leg.foot != frame) continue;
      if (leg.joints.size() != 3) {
        throw Error("quadruped observer: leg of foot '" + leg.foot_frame + "' has " +
                    std::to_string(leg.joints.size()) + " joints, expected 3");
      }
      for (int j = 0; j < 3; ++j) leg_joints_[i][j] = leg.joints[static_cast<std::size_t>(j)];
      found = true;
    }
    if (!found) {
      throw Error("quadruped observer: foot '" + feet[static_cast<std::size_t>(i)] +
                  "' ends none of the model's legs");
    }
    leg_jacobian_[static_cast<std::size_t>(i)].setZero();
  }
  forces_.assign(feet.size(), Eigen::Vector3d::Zero());
  jacobian_ = Matrix6X::Zero(6, model.nv());
  com_jacobian_ = Eigen::Matrix3Xd::Zero(3, model.nv());
  v_ = Eigen::VectorXd::Zero(model.nv());
}

bool QuadrupedObserver::fillInput(const sim::SensorData& sensors, EstimatorInput& in) {
  if (sensors.feet.size() != forces_.size()) return false;
  for (std::size_t i = 0; i < forces_.size(); ++i) {
    // The touch-down detection reads every foot sensor, whatever the estimator's trust source.
    if (!sensors.feet[i].force.allFinite()) return false;
    forces_[i] = sensors.feet[i].force;
  }
  in.q = {sensors.q.data(), static_cast<std::size_t>(sensors.q.size())};
  in.qd = {sensors.qd.data(), static_cast<std::size_t>(sensors.qd.size())};
  in.gyro = sensors.imu.gyro;
  in.accel = sensors.imu.accel;
  in.foot_forces = forces_;
  return true;
}

EstimatorStatus QuadrupedObserver::reset(const sim::SensorData& sensors) {
  EstimatorInput in;
  if (!fillInput(sensors, in)) return EstimatorStatus::Failed;
  const std::array<bool, kQuadrupedLegs> all = {true, true, true, true};
  in.contact_schedule = all;
  in.contact_trust = all_trusted_;
  if (estimator_.reset(in) != EstimatorStatus::Ok) return EstimatorStatus::Failed;
  return observe(sensors);
}

EstimatorStatus QuadrupedObserver::update(const sim::SensorData& sensors, double dt,
                                          std::span<const double> trust) {
  EstimatorInput in;
  if (!fillInput(sensors, in)) return EstimatorStatus::Failed;
  in.contact_trust = trust;
  // A schedule for ContactSource::Schedule: the trust's support (or all feet without one).
  std::array<bool, kQuadrupedLegs> schedule = {true, true, true, true};
  if (trust.size() == schedule.size()) {
    for (std::size_t i = 0; i < schedule.size(); ++i) schedule[i] = trust[i] > 0.0;
  }
  in.contact_schedule = schedule;
  if (estimator_.update(in, dt) != EstimatorStatus::Ok) return EstimatorStatus::Failed;
  return observe(sensors);
}

EstimatorStatus QuadrupedObserver::observe(const sim::SensorData& sensors) {
  const FloatingBaseEstimate& e = estimator_.estimate();
  QuadrupedState& s = state_;
  s.base = e.pose();
  s.base_velocity = e.velocity;
  s.angular_velocity = e.angular_velocity;
  s.rpy = rotationToRpy(s.base.linear());
  forwardKinematics(*model_, data_, s.base, sensors.q);
  const int nq = model_->nq();
  v_.head<3>() = e.velocity;
  v_.segment<3>(3) = e.angular_velocity;
  v_.tail(nq) = sensors.qd;
  s.com = centerOfMass(*model_, data_);
  comJacobian(*model_, data_, com_jacobian_);
  s.com_velocity.noalias() = com_jacobian_ * v_;
  for (int i = 0; i < kQuadrupedLegs; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const Eigen::Isometry3d foot = framePose(*model_, data_, foot_frames_[k]);
    s.feet.col(i) = foot.translation();
    frameJacobian(*model_, data_, foot_frames_[k], jacobian_);
    s.foot_velocities.col(i).noalias() = jacobian_.topRows<3>() * v_;
    for (int j = 0; j < 3; ++j) {
      leg_jacobian_[k].col(j) = jacobian_.block<3, 1>(0, model_->baseDofs() + leg_joints_[k][j]);
    }
    s.normal_forces[k] = (foot.linear() * sensors.feet[k].force).z();
    s.touchdown[k] = s.normal_forces[k] > config_.contact_force;
  }
  if (!s.com.allFinite() || !s.com_velocity.allFinite() || !s.feet.allFinite()) {
    return EstimatorStatus::Failed;
  }
  return EstimatorStatus::Ok;
}

}  // namespace walk::runner
