#include "walk/core/robot/leg_ik.hpp"

#include <Eigen/Cholesky>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include "walk/core/error.hpp"
#include "walk/core/robot/kinematics.hpp"

namespace walk {
namespace {
using TaskMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6>;
using TaskVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1>;

// Rotation vector of R (axis * angle), robust at small angles.
Eigen::Vector3d rotationVector(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.axis() * aa.angle();
}

// a and b hold the same bits.
bool sameBits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

// Task rows of leg `leg` (6 with six or more joints, else position only); walk::Error naming
// the index when the robot has no such leg.
int legTaskRows(const RobotModel& model, int leg) {
  if (leg < 0 || leg >= static_cast<int>(model.legs().size())) {
    throw Error("LegIk: leg " + std::to_string(leg) + " does not exist (the robot has " +
                std::to_string(model.legs().size()) + " legs)");
  }
  return model.legs()[static_cast<std::size_t>(leg)].joints.size() >= 6 ? 6 : 3;
}
}  // namespace

LegIk::LegIk(const RobotModel& model, int leg, IkSettings settings)
    : model_(model),
      leg_(leg),
      settings_(settings),
      rows_(legTaskRows(model, leg)),
      q_(model.nq()),
      best_(model.nq()),
      lower_(model.lowerPositionLimits()),
      upper_(model.upperPositionLimits()) {
  const Leg& l = model.legs()[static_cast<std::size_t>(leg)];
  // The leg's bodies l.bodies[c], moved by l.joints[c] (a foot is moved by at least one joint,
  // so the chain is never empty).
  chain_pose_.resize(l.bodies.size());
  chain_axis_.resize(l.bodies.size());
  const auto k = static_cast<Eigen::Index>(l.joints.size());
  j_leg_.setZero(rows_, k);
  dq_.setZero(k);
  chain_q_.setZero(k);
  chain_base_linear_.setZero();
  for (Eigen::Index j = 0; j < lower_.size(); ++j) {
    if (!std::isfinite(lower_(j)) || !std::isfinite(upper_(j))) {
      lower_(j) = -M_PI;
      upper_(j) = M_PI;
    }
  }
}

void LegIk::chainKinematics(const Eigen::Isometry3d& base) {
  const auto& bodies = model_.bodies();
  const std::vector<int>& chain = model_.legs()[static_cast<std::size_t>(leg_)].bodies;
  const Eigen::Isometry3d root = model_.floatingBase() ? base : Eigen::Isometry3d::Identity();
  const Frame& foot = model_.frames()[static_cast<std::size_t>(
      model_.legs()[static_cast<std::size_t>(leg_)].foot)];
  bool same = chain_cached_;
  for (Eigen::Index i = 0; same && i < 9; ++i) {
    same = sameBits(root.linear()(i % 3, i / 3), chain_base_linear_(i % 3, i / 3));
  }
  for (std::size_t c = 0; same && c < chain.size(); ++c) {
    same = sameBits(q_(bodies[static_cast<std::size_t>(chain[c])].joint),
                    chain_q_(static_cast<Eigen::Index>(c)));
  }
  if (same) {
    // Only the base position moved: the translation part of each product below.
    for (std::size_t c = 0; c < chain.size(); ++c) {
      const Body& body = bodies[static_cast<std::size_t>(chain[c])];
      const Eigen::Isometry3d& parent = c == 0 ? root : chain_pose_[c - 1];
      Eigen::Isometry3d& pose = chain_pose_[c];
      pose.translation() = parent.linear() * body.origin.translation() + parent.translation();
      if (body.type == JointType::Prismatic) {
        pose.translation() += pose.linear() * (body.axis * q_(body.joint));
      }
    }
    foot_.translation() =
        chain_pose_.back().linear() * foot.placement.translation() + chain_pose_.back().translation();
    return;
  }
  for (std::size_t c = 0; c < chain.size(); ++c) {
    const Body& body = bodies[static_cast<std::size_t>(chain[c])];
    const double qj = q_(body.joint);
    bodyPose(body, c == 0 ? root : chain_pose_[c - 1], qj, chain_pose_[c], chain_axis_[c]);
    chain_q_(static_cast<Eigen::Index>(c)) = qj;
  }
  chain_base_linear_ = root.linear();
  chain_cached_ = true;
  foot_ = chain_pose_.back() * foot.placement;
}

void LegIk::chainJacobian() {
  const auto& bodies = model_.bodies();
  const std::vector<int>& chain = model_.legs()[static_cast<std::size_t>(leg_)].bodies;
  // The foot origin as frameJacobian() computes it (rounds differently from foot_.translation()).
  const Frame& foot = model_.frames()[static_cast<std::size_t>(
      model_.legs()[static_cast<std::size_t>(leg_)].foot)];
  const Eigen::Vector3d p = chain_pose_.back() * foot.placement.translation();
  for (std::size_t c = 0; c < chain.size(); ++c) {
    const Eigen::Vector3d& a = chain_axis_[c];
    auto column = j_leg_.col(static_cast<Eigen::Index>(c));
    // Linear rows: the axis (prismatic) or a x (p - o) (revolute); angular rows: 0 or the axis.
    if (bodies[static_cast<std::size_t>(chain[c])].type == JointType::Prismatic) {
      column.head<3>() = a;
      if (rows_ == 6) column.tail<3>().setZero();
    } else {
      column.head<3>() = a.cross(p - chain_pose_[c].translation());
      if (rows_ == 6) column.tail<3>() = a;
    }
  }
}

void LegIk::error(const Eigen::Isometry3d& target, Eigen::Matrix<double, 6, 1>& e) const {
  e.head<3>() = target.translation() - foot_.translation();
  e.tail<3>() = rows_ == 6 ? rotationVector(target.linear() * foot_.linear().transpose())
                           : Eigen::Vector3d::Zero();
}

IkResult LegIk::run(const Eigen::Isometry3d& base, const Eigen::Isometry3d& target) {
  const Leg& leg = model_.legs()[static_cast<std::size_t>(leg_)];
  const auto k = static_cast<Eigen::Index>(leg.joints.size());
  Eigen::MatrixXd& j_leg = j_leg_;
  Eigen::VectorXd& dq = dq_;
  TaskMatrix jjt(rows_, rows_);
  TaskVector rhs(rows_);
  Eigen::Matrix<double, 6, 1> e;
  IkResult result;
  for (int it = 0; it <= settings_.max_iterations; ++it) {
    chainKinematics(base);
    error(target, e);
    result.position_error = e.head<3>().norm();
    result.orientation_error = e.tail<3>().norm();
    result.iterations = it;
    if (result.position_error <= settings_.position_tolerance &&
        result.orientation_error <= settings_.orientation_tolerance) {
      result.status = IkStatus::Converged;
      return result;
    }
    if (it == settings_.max_iterations) {
      break;
    }
    chainJacobian();
    // Damping grows with the error: Gauss-Newton near the solution, gradient-like far from it.
    const double lambda = 1e-3 * e.squaredNorm() + 1e-14;
    jjt.noalias() = j_leg * j_leg.transpose();
    jjt.diagonal().array() += lambda;
    rhs = e.head(rows_);
    dq.noalias() = j_leg.transpose() * jjt.llt().solve(rhs);
    const double step = dq.cwiseAbs().maxCoeff();
    if (step > settings_.max_step) {
      dq *= settings_.max_step / step;
    }
    for (Eigen::Index c = 0; c < k; ++c) {
      q_(leg.joints[static_cast<std::size_t>(c)]) += dq(c);
    }
  }
  result.status = IkStatus::Unreachable;
  return result;
}

std::span<const Eigen::Isometry3d> LegIk::solvedChainPoses() const {
  if (!solved_chain_) return {};
  return chain_pose_;
}

std::span<const Eigen::Vector3d> LegIk::solvedChainAxes() const {
  if (!solved_chain_) return {};
  return chain_axis_;
}

bool LegIk::withinLimits(const Eigen::VectorXd& q) const {
  for (int j : model_.legs()[static_cast<std::size_t>(leg_)].joints) {
    const JointLimits& limits = model_.jointLimits()[static_cast<std::size_t>(j)];
    if (q(j) < limits.lower - 1e-9 || q(j) > limits.upper + 1e-9) {
      return false;
    }
  }
  return true;
}

IkResult LegIk::solve(const Eigen::Isometry3d& base, const Eigen::Isometry3d& foot_target,
                      Eigen::Ref<Eigen::VectorXd> q) {
  if (!q.allFinite() || !foot_target.matrix().allFinite() || !base.matrix().allFinite() ||
      q.size() != model_.nq()) {
    solved_chain_ = false;
    return IkResult{};
  }
  const Leg& leg = model_.legs()[static_cast<std::size_t>(leg_)];
  q_ = q;
  best_ = q;
  IkResult best;
  best.status = IkStatus::Unreachable;
  best.position_error = std::numeric_limits<double>::infinity();
  int iterations = 0;
  for (int start = 0; start <= settings_.restarts; ++start) {
    if (start == 1) {  // middle of the joint ranges
      for (int j : leg.joints) q_(j) = 0.5 * (lower_(j) + upper_(j));
    } else if (start > 1) {  // seeded pseudo-random configurations inside the ranges
      for (int j : leg.joints) {
        random_state_ = random_state_ * 1664525u + 1013904223u;
        const double u = static_cast<double>(random_state_ >> 8) / static_cast<double>(1u << 24);
        q_(j) = lower_(j) + u * (upper_(j) - lower_(j));
      }
    }
    IkResult result = run(base, foot_target);
    iterations += result.iterations;
    result.within_limits = withinLimits(q_);
    // Rank: converged inside the limits, then converged, then the smallest error.
    const auto rank = [](const IkResult& r) {
      return r.status == IkStatus::Converged ? (r.within_limits ? 0 : 1) : 2;
    };
    const double score = result.position_error + result.orientation_error;
    solved_chain_ = false;
    if (rank(result) < rank(best) ||
        (rank(result) == rank(best) && score < best.position_error + best.orientation_error)) {
      best = result;
      best_ = q_;
      solved_chain_ = true;  // chain_pose_ is of q_, the last run's answer
    }
    if (rank(best) == 0) {
      break;
    }
  }
  best.iterations = iterations;
  for (int j : leg.joints) {
    q(j) = best_(j);
  }
  return best;
}

}  // namespace walk
