#include "walk/runner/state_observer.hpp"

#include <cmath>

#include "walk/core/config/config_node.hpp"
#include "walk/core/contact/zmp.hpp"
#include "walk/core/error.hpp"

namespace walk::runner {

void load(const ConfigNode& node, StateObserverConfig& config) {
  node.optional("contact_force", config.contact_force, NumberCheck::positive());
  node.optional("wrench_filter", config.wrench_filter, NumberCheck::between(0.0, 10.0));
  node.optional("gravity", config.gravity, NumberCheck::between(1e-3, 1e3));
  node.optional("estimator", config.estimator);
}

namespace {

FloatingBaseEstimatorConfig estimatorConfig(const StateObserverConfig& config,
                                            const std::vector<std::string>& feet) {
  FloatingBaseEstimatorConfig c = config.estimator;
  if (c.feet.empty()) c.feet = feet;
  return c;
}

bool finite(const Eigen::Isometry3d& t) { return t.matrix().allFinite(); }

}  // namespace

StateObserver::StateObserver(const RobotModel& model, const std::vector<std::string>& feet,
                             const StateObserverConfig& config)
    : model_(&model),
      config_(config),
      estimator_(model, estimatorConfig(config, feet)),
      data_(model),
      com_jacobian_(3, model.nv()),
      v_(Eigen::VectorXd::Zero(model.nv())),
      corners_(2, 4 * kStabilizerMaxFeet),
      polygon_(4 * kStabilizerMaxFeet) {
  if (!(config.contact_force > 0.0) || !(config.wrench_filter >= 0.0) || !(config.gravity > 0.0)) {
    throw Error("StateObserverConfig: contact_force and gravity must be > 0, wrench_filter >= 0");
  }
  if (feet.empty() || feet.size() > static_cast<std::size_t>(kStabilizerMaxFeet)) {
    throw Error("state observer: expected 1 to " + std::to_string(kStabilizerMaxFeet) +
                " feet, got " + std::to_string(feet.size()));
  }
  for (const std::string& foot : feet) {
    if (!model.hasFrame(foot)) throw Error("state observer: no link named '" + foot + "'");
    const int frame = model.frameIndex(foot);
    sole_frames_.push_back(frame);
    Eigen::Vector2d size = Eigen::Vector2d::Zero();
    for (const Leg& leg : model.legs()) {
      if (leg.foot == frame) size = Eigen::Vector2d(leg.sole_length, leg.sole_width);
    }
    sole_size_.push_back(size);
  }
  forces_.assign(feet.size(), Eigen::Vector3d::Zero());
  state_.foot_count = static_cast<int>(feet.size());
}

EstimatorStatus StateObserver::reset(const sim::SensorData& sensors) {
  return observe(sensors, 0.0, true, Eigen::Vector3d::Zero());
}

EstimatorStatus StateObserver::update(const sim::SensorData& sensors, double dt,
                                      const Eigen::Vector3d& expected_acceleration) {
  if (!(dt > 0.0)) return EstimatorStatus::Failed;
  return observe(sensors, dt, false, expected_acceleration);
}

EstimatorStatus StateObserver::observe(const sim::SensorData& sensors, double dt, bool first,
                                       const Eigen::Vector3d& expected_acceleration) {
  const int n = state_.foot_count;
  if (static_cast<int>(sensors.feet.size()) != n || sensors.q.size() != model_->nq() ||
      sensors.qd.size() != model_->nq()) {
    return EstimatorStatus::Failed;
  }
  for (int i = 0; i < n; ++i) {
    const auto& w = sensors.feet[static_cast<std::size_t>(i)];
    if (!w.force.allFinite() || !w.torque.allFinite()) return EstimatorStatus::Failed;
    forces_[static_cast<std::size_t>(i)] = w.force;
  }
  EstimatorInput in;
  in.q = {sensors.q.data(), static_cast<std::size_t>(sensors.q.size())};
  in.qd = {sensors.qd.data(), static_cast<std::size_t>(sensors.qd.size())};
  in.gyro = sensors.imu.gyro;
  in.accel = sensors.imu.accel;
  in.foot_forces = forces_;
  in.expected_acceleration = expected_acceleration;
  const EstimatorStatus status = first ? estimator_.reset(in) : estimator_.update(in, dt);
  if (status != EstimatorStatus::Ok) return status;

  const FloatingBaseEstimate& e = estimator_.estimate();
  const Eigen::Isometry3d base = e.pose();
  forwardKinematics(*model_, data_, base, sensors.q);
  const Eigen::Vector3d com = centerOfMass(*model_, data_);
  comJacobian(*model_, data_, com_jacobian_);
  v_.head<3>() = e.velocity;
  v_.segment<3>(3) = e.angular_velocity;
  v_.tail(model_->nq()) = sensors.qd;
  const Eigen::Vector3d com_velocity = com_jacobian_ * v_;
  if (!finite(base) || !com.allFinite() || !com_velocity.allFinite()) {
    return EstimatorStatus::Failed;
  }

  // Soles, wrenches (low-pass), contacts.
  const double a = first || config_.wrench_filter <= 0.0
                       ? 1.0
                       : dt / (config_.wrench_filter + dt);
  int contacts = 0, corners = 0;
  double ground = 0.0;
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const Eigen::Isometry3d sole = framePose(*model_, data_, sole_frames_[k]);
    const Eigen::Matrix3d& R = sole.linear();
    ContactWrench& f = raw_[k];
    const Eigen::Vector3d force = R * sensors.feet[k].force;
    const Eigen::Vector3d torque = R * sensors.feet[k].torque;
    f.point = sole.translation();
    f.force += a * (force - f.force);
    f.torque += a * (torque - f.torque);
    state_.soles[k] = sole;
    StabilizerFoot& foot = state_.feet[k];
    foot.wrench = f;
    foot.in_contact = force.z() > config_.contact_force;
  }
  // The first sample may come before any contact force (no simulation step yet): then every
  // foot counts as in contact, as for the estimator's reset.
  bool any = false;
  for (int i = 0; i < n; ++i) any = any || state_.feet[static_cast<std::size_t>(i)].in_contact;
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    StabilizerFoot& foot = state_.feet[k];
    if (first && !any) foot.in_contact = true;
    if (!foot.in_contact) continue;
    const Eigen::Isometry3d& sole = state_.soles[k];
    ++contacts;
    ground += sole.translation().z();
    const double hl = 0.5 * sole_size_[k].x(), hw = 0.5 * sole_size_[k].y();
    for (int c = 0; c < 4; ++c) {
      const Eigen::Vector3d corner =
          sole * Eigen::Vector3d((c & 1) ? hl : -hl, (c & 2) ? hw : -hw, 0.0);
      corners_.col(corners++) = corner.head<2>();
    }
  }
  state_.contacts = contacts;
  corner_count_ = corners;
  state_.ground_height = contacts > 0 ? ground / contacts : state_.ground_height;
  if (contacts > 0) {
    polygon_.compute(corners_.leftCols(corners));
  } else {
    polygon_.compute(corners_.leftCols(0));
  }

  state_.base = base;
  state_.base_velocity = e.velocity;
  state_.base_angular_velocity = e.angular_velocity;
  state_.com = com;
  state_.com_velocity = com_velocity;
  const double height = com.z() - state_.ground_height;
  state_.omega = std::sqrt(config_.gravity / std::max(height, 1e-3));
  state_.dcm = com.head<2>() + com_velocity.head<2>() / state_.omega;

  // ZMP of the filtered wrenches of the feet in contact.
  std::array<ContactWrench, kStabilizerMaxFeet> loaded{};
  int m = 0;
  for (int i = 0; i < n; ++i) {
    if (state_.feet[static_cast<std::size_t>(i)].in_contact) {
      loaded[static_cast<std::size_t>(m++)] = raw_[static_cast<std::size_t>(i)];
    }
  }
  const auto zmp = combinedZmp(std::span<const ContactWrench>(loaded.data(), m),
                               state_.ground_height, 1.0);
  state_.zmp_valid = zmp.has_value();
  if (zmp) state_.zmp = zmp->head<2>();
  return EstimatorStatus::Ok;
}

void StateObserver::translate(const Eigen::Vector2d& d) {
  if (!d.allFinite()) return;
  state_.base.translation().head<2>() += d;
  state_.com.head<2>() += d;
  state_.dcm += d;
  state_.zmp += d;
  for (int i = 0; i < state_.foot_count; ++i) {
    const auto k = static_cast<std::size_t>(i);
    state_.soles[k].translation().head<2>() += d;
    state_.feet[k].wrench.point.head<2>() += d;
  }
  corners_.leftCols(corner_count_).colwise() += d;
  polygon_.compute(corners_.leftCols(corner_count_));
}

void StateObserver::fill(StabilizerInput& input) const {
  input.estimate.com_position = state_.com;
  input.estimate.com_velocity = state_.com_velocity;
  input.estimate.base_orientation = Eigen::Quaterniond(state_.base.linear());
  input.estimate.base_angular_velocity = state_.base_angular_velocity;
  input.feet = state_.feet;
  for (int i = 0; i < state_.foot_count; ++i) {
    const auto k = static_cast<std::size_t>(i);
    input.feet[k].sole = state_.soles[k];
  }
  input.foot_count = state_.foot_count;
  input.ground_height = state_.ground_height;
  input.support_polygon = &polygon_;
}

}  // namespace walk::runner
