#include "walk/runner/foot_admittance.hpp"

#include <algorithm>
#include <cmath>

#include "walk/core/config/config_node.hpp"
#include "walk/core/error.hpp"

namespace walk::runner {

void load(const ConfigNode& node, FootAdmittanceConfig& config) {
  node.optional("cop_gain", config.cop_gain, NumberCheck::between(0.0, 1e3));
  node.optional("force_gain", config.force_gain, NumberCheck::between(0.0, 1.0));
  node.optional("leak_time", config.leak_time, NumberCheck::between(1e-3, 1e3));
  node.optional("max_rotation", config.max_rotation, NumberCheck::between(1e-6, 1.0));
  node.optional("max_height", config.max_height, NumberCheck::between(1e-6, 0.2));
  if (node.has("distribution")) {
    config.qp_distribution = node.choice("distribution", {"qp", "projection"}) == "qp";
  }
  node.optional("friction", config.friction, NumberCheck::between(1e-3, 10.0));
}

FootAdmittance::FootAdmittance(const FootAdmittanceConfig& config) : config_(config) {
  if (!(config.leak_time > 0.0) || !(config.max_rotation > 0.0) || !(config.max_height > 0.0) ||
      !(config.cop_gain >= 0.0) || !(config.force_gain >= 0.0)) {
    throw Error("FootAdmittanceConfig: gains >= 0, leak_time, max_rotation, max_height > 0");
  }
  if (config.qp_distribution) {
    qp_ = std::make_unique<ContactForceDistribution>(4 * kStabilizerMaxFeet);
    for (SurfaceContact& c : surfaces_) {
      c.mu = config.friction;
      c.vertices = Eigen::Matrix2Xd::Zero(2, 4);
    }
  }
  reset();
}

void FootAdmittance::reset() {
  for (auto& r : rotation_) r.setZero();
  for (auto& c : cop_d_) c.setZero();
  force_d_.fill(0.0);
  height_ = 0.0;
  if (qp_) qp_->reset();
}

namespace {

Eigen::Vector2d clampToSole(const Eigen::Vector2d& c, const Eigen::Vector2d& size) {
  return Eigen::Vector2d(std::clamp(c.x(), -0.5 * size.x(), 0.5 * size.x()),
                         std::clamp(c.y(), -0.5 * size.y(), 0.5 * size.y()));
}

// p (world x-y) in the sole frame's x-y, on the sole plane.
Eigen::Vector2d inSole(const Eigen::Isometry3d& sole, const Eigen::Vector2d& p) {
  const Eigen::Vector3d local =
      sole.linear().transpose() * (Eigen::Vector3d(p.x(), p.y(), sole.translation().z()) -
                                   sole.translation());
  return local.head<2>();
}

}  // namespace

void FootAdmittance::update(const Eigen::Vector2d& zmp,
                            const std::array<StabilizerFoot, kStabilizerMaxFeet>& feet,
                            const std::array<Eigen::Isometry3d, kStabilizerMaxFeet>& soles,
                            const std::array<Eigen::Vector2d, kStabilizerMaxFeet>& sole_size,
                            int foot_count, double dt) {
  const double leak = std::exp(-dt / config_.leak_time);
  double total = 0.0;
  int contacts = 0;
  for (int i = 0; i < foot_count; ++i) {
    const auto& f = feet[static_cast<std::size_t>(i)];
    if (f.in_contact) {
      total += f.wrench.force.z();
      ++contacts;
    }
  }
  // Distribution of the desired ZMP.
  std::array<Eigen::Vector2d, kStabilizerMaxFeet> target{};
  double alpha = 0.5;
  const bool two = foot_count == 2 && contacts == 2;
  double ground = 0.0;
  for (int i = 0; i < foot_count; ++i) {
    if (feet[static_cast<std::size_t>(i)].in_contact) {
      ground += soles[static_cast<std::size_t>(i)].translation().z() / contacts;
    }
  }
  const bool by_qp =
      qp_ && contacts > 0 && distributeByQp(zmp, total, feet, soles, sole_size, foot_count, ground);
  if (by_qp) {
    // cop_d_ and force_d_ are set; targets unused.
  } else if (two) {
    const Eigen::Vector2d r_r = soles[0].translation().head<2>();
    const Eigen::Vector2d r_l = soles[1].translation().head<2>();
    const Eigen::Vector2d d = r_l - r_r;
    const double dd = d.squaredNorm();
    alpha = dd > 1e-12 ? std::clamp((zmp - r_r).dot(d) / dd, 0.0, 1.0) : 0.5;
    const Eigen::Vector2d offset = zmp - (r_r + alpha * d);
    target[0] = r_r + offset;
    target[1] = r_l + offset;
    force_d_[0] = (1.0 - alpha) * total;
    force_d_[1] = alpha * total;
  } else {
    for (int i = 0; i < foot_count; ++i) {
      target[static_cast<std::size_t>(i)] = zmp;
      force_d_[static_cast<std::size_t>(i)] = feet[static_cast<std::size_t>(i)].in_contact ? total : 0.0;
    }
  }
  for (int i = 0; i < foot_count; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const auto& f = feet[k];
    Eigen::Vector2d& r = rotation_[k];
    if (!f.in_contact || !(f.wrench.force.z() > 1.0)) {
      r *= leak;
      continue;
    }
    if (!by_qp) cop_d_[k] = clampToSole(inSole(soles[k], target[k]), sole_size[k]);
    // Measured CoP in the sole frame: moment about the sole origin in sole axes.
    const Eigen::Matrix3d& R = soles[k].linear();
    const Eigen::Vector3d force = R.transpose() * f.wrench.force;
    const Eigen::Vector3d torque = R.transpose() * f.wrench.torque;
    const Eigen::Vector2d cop(-torque.y() / force.z(), torque.x() / force.z());
    const Eigen::Vector2d e = cop_d_[k] - cop;
    r.x() = leak * r.x() - dt * config_.cop_gain * e.y();
    r.y() = leak * r.y() + dt * config_.cop_gain * e.x();
    r = r.cwiseMax(-config_.max_rotation).cwiseMin(config_.max_rotation);
  }
  height_ *= leak;
  if (two) {
    const double df = feet[1].wrench.force.z() - feet[0].wrench.force.z();
    const double df_d = force_d_[1] - force_d_[0];
    height_ -= dt * config_.force_gain * (df_d - df);
    height_ = std::clamp(height_, -config_.max_height, config_.max_height);
  }
}

bool FootAdmittance::distributeByQp(const Eigen::Vector2d& zmp, double total,
                                    const std::array<StabilizerFoot, kStabilizerMaxFeet>& feet,
                                    const std::array<Eigen::Isometry3d, kStabilizerMaxFeet>& soles,
                                    const std::array<Eigen::Vector2d, kStabilizerMaxFeet>& sole_size,
                                    int foot_count, double ground) {
  for (int i = 0; i < foot_count; ++i) {
    const auto k = static_cast<std::size_t>(i);
    SurfaceContact& c = surfaces_[k];
    c.position = soles[k].translation();
    c.orientation = soles[k].linear();
    const double hl = 0.5 * sole_size[k].x(), hw = 0.5 * sole_size[k].y();
    c.vertices << hl, -hl, -hl, hl, hw, hw, -hw, -hw;
    active_[k] = feet[k].in_contact;
  }
  ContactSet set;
  set.surfaces = std::span<const SurfaceContact>(surfaces_.data(), static_cast<std::size_t>(foot_count));
  set.surface_active = std::span<const bool>(active_.data(), static_cast<std::size_t>(foot_count));
  set.reference = Eigen::Vector3d(zmp.x(), zmp.y(), ground);
  const QpStatus status = qp_->solvePassivity(set, Eigen::Vector3d(0.0, 0.0, total),
                                              Eigen::Vector3d::Zero(), PassivityWeights{}, forces_);
  if (status != QpStatus::Optimal) return false;
  for (int i = 0; i < foot_count; ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (!active_[k]) {
      force_d_[k] = 0.0;
      continue;
    }
    const Eigen::Matrix3d& R = soles[k].linear();
    const Eigen::Vector3d f = R.transpose() * forces_.surface_wrenches.col(i).head<3>();
    const Eigen::Vector3d t = R.transpose() * forces_.surface_wrenches.col(i).tail<3>();
    force_d_[k] = f.z();
    cop_d_[k] = f.z() > 1e-6 ? Eigen::Vector2d(-t.y() / f.z(), t.x() / f.z())
                             : Eigen::Vector2d::Zero();
    if (!cop_d_[k].allFinite()) return false;
  }
  return true;
}

Eigen::Isometry3d FootAdmittance::apply(int foot, const Eigen::Isometry3d& target) const {
  const auto k = static_cast<std::size_t>(foot);
  Eigen::Isometry3d t = target;
  t.linear() = target.linear() *
               (Eigen::AngleAxisd(rotation_[k].y(), Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(rotation_[k].x(), Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  if (foot == 0) t.translation().z() -= 0.5 * height_;
  if (foot == 1) t.translation().z() += 0.5 * height_;
  return t;
}

}  // namespace walk::runner
