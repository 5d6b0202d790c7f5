#include "walk/stabilizers/passivity.hpp"

#include <cmath>
#include <span>

#include "walk/core/config/config_node.hpp"
#include "walk/core/config/number_check.hpp"
#include "walk/core/error.hpp"
#include "walk/core/math/so3.hpp"

namespace walk {

namespace {

// Sole corners per foot (a rectangle) or 1 (a point foot).
constexpr int kCorners = 4;

void requireNonNegative(const Eigen::Vector3d& v, const char* field) {
  for (int i = 0; i < 3; ++i) {
    require(std::isfinite(v[i]) && v[i] >= 0.0, field, "finite numbers >= 0", v[i]);
  }
}

bool finitePose(const Eigen::Isometry3d& t) { return t.matrix().allFinite(); }

}  // namespace

void load(const ConfigNode& node, PassivityConfig& config) {
  const NumberCheck positive = NumberCheck::positive();
  const NumberCheck non_negative = NumberCheck::nonNegative();
  node.required("mass", config.mass, positive);
  node.required("gravity", config.gravity, positive);
  node.required("control_period", config.control_period, positive);
  node.required("com_stiffness", config.com_stiffness, non_negative);
  node.required("com_damping", config.com_damping, non_negative);
  node.required("orientation_stiffness", config.orientation_stiffness, non_negative);
  node.required("orientation_damping", config.orientation_damping, non_negative);
  const ConfigNode w = node.child("weights");
  w.required("force", config.weights.force, positive);
  w.required("torque", config.weights.torque, positive);
  w.required("regularization", config.weights.regularization, positive);
  node.required("mu", config.mu, positive);
  node.required("sole_length", config.sole_length, non_negative);
  node.required("sole_width", config.sole_width, non_negative);
}

Passivity::Passivity(const PassivityConfig& config) { configure(config); }

Passivity::Passivity(const Passivity& other)
    : config_(other.config_),
      surfaces_(other.surfaces_),
      points_(other.points_),
      active_(other.active_),
      forces_(other.forces_),
      force_(other.force_),
      torque_(other.torque_),
      has_last_(other.has_last_),
      last_(other.last_) {
  // The QP has no copy; a fresh one (no warm start) gives the same solution.
  qp_ = std::make_unique<ContactForceDistribution>(kCorners * kStabilizerMaxFeet);
}

Passivity::~Passivity() = default;

std::unique_ptr<Stabilizer> Passivity::clone() const { return std::make_unique<Passivity>(*this); }

void Passivity::configure(const PassivityConfig& config) {
  requirePositive(config.mass, "PassivityConfig.mass");
  requirePositive(config.gravity, "PassivityConfig.gravity");
  requirePositive(config.control_period, "PassivityConfig.control_period");
  requireNonNegative(config.com_stiffness, "PassivityConfig.com_stiffness");
  requireNonNegative(config.com_damping, "PassivityConfig.com_damping");
  requireNonNegative(config.orientation_stiffness, "PassivityConfig.orientation_stiffness");
  requireNonNegative(config.orientation_damping, "PassivityConfig.orientation_damping");
  const PassivityWeights& w = config.weights;
  requirePositive(w.regularization, "PassivityConfig.weights.regularization");
  require(std::isfinite(w.torque) && w.torque >= w.regularization,
          "PassivityConfig.weights.torque", "a finite number >= weights.regularization (a2 >= a3)",
          w.torque);
  require(std::isfinite(w.force) && w.force >= w.torque, "PassivityConfig.weights.force",
          "a finite number >= weights.torque (a1 >= a2)", w.force);
  requirePositive(config.mu, "PassivityConfig.mu");
  require(std::isfinite(config.sole_length) && config.sole_length >= 0.0,
          "PassivityConfig.sole_length", "a finite number >= 0", config.sole_length);
  require(std::isfinite(config.sole_width) && config.sole_width >= 0.0,
          "PassivityConfig.sole_width", "a finite number >= 0", config.sole_width);
  require((config.sole_length > 0.0) == (config.sole_width > 0.0), "PassivityConfig.sole_width",
          "> 0 together with sole_length (a sole) or 0 with it (point feet)", config.sole_width);
  config_ = config;
  if (!qp_) qp_ = std::make_unique<ContactForceDistribution>(kCorners * kStabilizerMaxFeet);
  const Eigen::Matrix2Xd sole = SurfaceContact::rectangle(config.sole_length, config.sole_width);
  for (std::size_t i = 0; i < surfaces_.size(); ++i) {
    surfaces_[i] = SurfaceContact{};
    surfaces_[i].mu = config.mu;
    surfaces_[i].vertices = sole;
    points_[i] = ContactPoint{};
    points_[i].mu = config.mu;
  }
  // Size the QP result for kStabilizerMaxFeet feet (update always passes that many).
  forces_ = ContactForces{};
  forces_.point_forces = Eigen::Matrix3Xd::Zero(3, kStabilizerMaxFeet);
  forces_.vertex_forces = Eigen::Matrix3Xd::Zero(3, kCorners * kStabilizerMaxFeet);
  forces_.surface_wrenches = Eigen::Matrix<double, 6, Eigen::Dynamic>::Zero(6, kStabilizerMaxFeet);
  reset();
}

void Passivity::reset() {
  qp_->reset();
  has_last_ = false;
  force_.setZero();
  torque_.setZero();
}

StabilizerStatus Passivity::fail(const StabilizerInput& input, StabilizerFailure failure,
                                 StabilizerOutput& output) {
  holdStabilizerOutput(has_last_ ? &last_ : nullptr, input, failure, output);
  if (has_last_) {
    output.foot_wrenches = last_.foot_wrenches;
    output.has_foot_wrenches = true;
  }
  return output.status;
}

StabilizerStatus Passivity::update(const StabilizerInput& input, StabilizerOutput& output) {
  StabilizerFailure failure = checkStabilizerInput(input);
  if (failure != StabilizerFailure::None) return fail(input, failure, output);
  int contacts = 0;
  for (int i = 0; i < input.foot_count; ++i) {
    const StabilizerFoot& f = input.feet[static_cast<std::size_t>(i)];
    if (!f.in_contact) continue;
    if (!finitePose(f.sole)) return fail(input, StabilizerFailure::NonFiniteEstimate, output);
    ++contacts;
  }
  if (contacts == 0) return fail(input, StabilizerFailure::NoContact, output);

  const StabilizerReference& r = input.reference;
  const StabilizerEstimate& e = input.estimate;
  const Eigen::Vector3d gravity_force(0.0, 0.0, config_.mass * config_.gravity);
  const Eigen::Vector3d force =
      gravity_force - config_.com_stiffness.cwiseProduct(e.com_position - r.com_position) -
      config_.com_damping.cwiseProduct(e.com_velocity - r.com_velocity);
  const Eigen::Matrix3d R = e.base_orientation.normalized().toRotationMatrix();
  const Eigen::Matrix3d R_d = r.base_orientation.normalized().toRotationMatrix();
  const Eigen::Vector3d torque =
      config_.orientation_stiffness.cwiseProduct(rotationError(R_d, R)) -
      config_.orientation_damping.cwiseProduct(e.base_angular_velocity - r.base_angular_velocity);
  if (!force.allFinite() || !torque.allFinite()) {
    return fail(input, StabilizerFailure::NonFiniteEstimate, output);
  }

  // Contacts: every slot up to kStabilizerMaxFeet, inactive beyond foot_count, so the QP
  // result keeps its size.
  const bool point_feet = !(config_.sole_length > 0.0);
  for (int i = 0; i < kStabilizerMaxFeet; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const bool on = i < input.foot_count && input.feet[k].in_contact;
    active_[k] = on;
    if (!on) continue;
    const Eigen::Isometry3d& sole = input.feet[k].sole;
    if (point_feet) {
      points_[k].position = sole.translation();
      points_[k].orientation = sole.linear();
    } else {
      surfaces_[k].position = sole.translation();
      surfaces_[k].orientation = sole.linear();
    }
  }
  ContactSet set;
  if (point_feet) {
    set.points = std::span<const ContactPoint>(points_.data(), points_.size());
    set.point_active = std::span<const bool>(active_.data(), active_.size());
  } else {
    set.surfaces = std::span<const SurfaceContact>(surfaces_.data(), surfaces_.size());
    set.surface_active = std::span<const bool>(active_.data(), active_.size());
  }
  set.reference = e.com_position;
  const QpStatus status = qp_->solvePassivity(set, force, torque, config_.weights, forces_);
  const bool solved = status == QpStatus::Optimal && forces_.wrench.allFinite() &&
                      forces_.point_forces.allFinite() && forces_.surface_wrenches.allFinite();
  if (!solved) return fail(input, StabilizerFailure::ForceDistributionFailed, output);
  force_ = force;
  torque_ = torque;

  std::array<ContactWrench, kStabilizerMaxFeet> loaded{};
  int n_loaded = 0;
  for (int i = 0; i < kStabilizerMaxFeet; ++i) {
    const auto k = static_cast<std::size_t>(i);
    ContactWrench& w = output.foot_wrenches[k];
    w = ContactWrench{};
    if (!active_[k]) continue;
    w.point = input.feet[k].sole.translation();
    if (point_feet) {
      w.force = forces_.point_forces.col(i);
    } else {
      w.force = forces_.surface_wrenches.col(i).head<3>();
      w.torque = forces_.surface_wrenches.col(i).tail<3>();
    }
    loaded[static_cast<std::size_t>(n_loaded++)] = w;
  }
  const auto zmp = combinedZmp(std::span<const ContactWrench>(loaded.data(),
                                                              static_cast<std::size_t>(n_loaded)),
                               input.ground_height);
  output.status = StabilizerStatus::Ok;
  output.failure = StabilizerFailure::None;
  output.com_position = r.com_position;
  output.com_velocity = r.com_velocity;
  // No normal force demanded (F_z <= 0: the CoM law asks to fall faster than gravity): the ZMP
  // does not exist; the CoM's ground point stands for it.
  output.zmp = zmp ? Eigen::Vector2d(zmp->head<2>()) : Eigen::Vector2d(e.com_position.head<2>());
  Eigen::Vector2d measured;
  output.measured_zmp = measuredZmp(input, measured) ? measured : output.zmp;
  output.has_foot_wrenches = true;
  output.zmp_clamped = false;
  last_ = output;
  has_last_ = true;
  return output.status;
}

}  // namespace walk
