#include "walk/runner/sole_compliance.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "walk/core/config/config_node.hpp"
#include "walk/core/contact/zmp.hpp"
#include "walk/core/error.hpp"

namespace walk::runner {

void load(const ConfigNode& node, SoleComplianceConfig& config) {
  node.optional("enabled", config.enabled);
  node.optional("gain", config.gain, NumberCheck::between(0.0, 1e4));
  node.optional("dead_band", config.dead_band, NumberCheck::between(0.0, 1.0));
  node.optional("follow_time", config.follow_time, NumberCheck::between(1e-3, 1e3));
  node.optional("follow_dead_band", config.follow_dead_band, NumberCheck::between(0.0, 1.0));
  node.optional("max_rotation", config.max_rotation, NumberCheck::between(1e-6, 1.0));
  node.optional("min_force", config.min_force, NumberCheck::between(1e-3, 1e5));
}

Eigen::Vector2d soleCop(const StabilizerFoot& foot, const Eigen::Isometry3d& sole) {
  // The ZMP of the wrench in sole axes on the sole plane (z = 0 in the sole frame).
  const Eigen::Matrix3d Rt = sole.linear().transpose();
  const ContactWrench& w = foot.wrench;
  const std::optional<Eigen::Vector3d> p = zmpFromForceTorqueSensor(
      Rt * (w.point - sole.translation()), Rt * w.force, Rt * w.torque, 0.0, 0.0);
  return p ? Eigen::Vector2d(p->head<2>()) : Eigen::Vector2d::Constant(std::nan(""));
}

SoleCompliance::SoleCompliance(const SoleComplianceConfig& config) : config_(config) {
  if (!(config.gain >= 0.0) || !(config.dead_band >= 0.0 && config.dead_band <= 1.0) ||
      !(config.follow_time > 0.0) || !(config.follow_dead_band >= 0.0) ||
      !(config.max_rotation > 0.0) || !(config.min_force > 0.0)) {
    throw Error("SoleComplianceConfig: gain, follow_dead_band >= 0, dead_band in [0, 1], "
                "follow_time, max_rotation, min_force > 0");
  }
  reset();
}

void SoleCompliance::reset() {
  for (auto& o : offset_) o.setZero();
  for (auto& o : liftoff_) o.setZero();
}

void SoleCompliance::liftOff(int foot) {
  liftoff_[static_cast<std::size_t>(foot)] = offset_[static_cast<std::size_t>(foot)];
}

void SoleCompliance::swing(int foot, double fade) {
  const auto k = static_cast<std::size_t>(foot);
  offset_[k] = std::clamp(fade, 0.0, 1.0) * liftoff_[k];
}

void SoleCompliance::settle(int foot, const StabilizerFoot& state, const Eigen::Isometry3d& sole,
                            const Eigen::Vector2d& sole_size, const Eigen::Isometry3d& target,
                            double dt) {
  Eigen::Vector3d& o = offset_[static_cast<std::size_t>(foot)];
  if (!state.in_contact || !(state.wrench.force.z() > config_.min_force)) return;
  const Eigen::Vector2d cop = soleCop(state, sole);
  if (!cop.allFinite() || !sole.linear().allFinite() || !target.linear().allFinite()) return;
  const Eigen::Vector2d band = 0.5 * config_.dead_band * sole_size;
  const Eigen::Vector2d e = cop - cop.cwiseMax(-band).cwiseMin(band);
  double d_pitch = 0.0, d_roll = 0.0;
  if (!e.isZero()) {  // on a rim: turn towards the side that hangs
    d_pitch = -dt * config_.gain * e.x();
    d_roll = dt * config_.gain * e.y();
  } else {  // on its face: follow the sole's measured tilt (the ground's)
    const Eigen::Matrix3d tilt = target.linear().transpose() * sole.linear();
    const double pitch = std::atan2(-tilt(2, 0), tilt(0, 0));
    const double roll = std::atan2(tilt(2, 1), tilt(2, 2));
    // A tilt within the dead band is the estimator's error on level ground: turn back to 0.
    const double band = config_.follow_dead_band;
    auto goal = [band](double v) { return std::abs(v) > band ? v : 0.0; };
    d_pitch = dt / config_.follow_time * (goal(pitch) - o.y());
    d_roll = dt / config_.follow_time * (goal(roll) - o.x());
  }
  const double pitch = std::clamp(o.y() + d_pitch, -config_.max_rotation, config_.max_rotation);
  const double roll = std::clamp(o.x() + d_roll, -config_.max_rotation, config_.max_rotation);
  // The increments actually taken, about the CoP.
  o.z() += cop.x() * (pitch - o.y()) - cop.y() * (roll - o.x());
  o.x() = roll;
  o.y() = pitch;
}

Eigen::Isometry3d SoleCompliance::apply(int foot, const Eigen::Isometry3d& target) const {
  const Eigen::Vector3d& o = offset_[static_cast<std::size_t>(foot)];
  Eigen::Isometry3d t = target;
  t.linear() = target.linear() * (Eigen::AngleAxisd(o.y(), Eigen::Vector3d::UnitY()) *
                                  Eigen::AngleAxisd(o.x(), Eigen::Vector3d::UnitX()))
                                     .toRotationMatrix();
  t.translation().z() += o.z();
  return t;
}

}  // namespace walk::runner
