#include "walk/planners/dynamic_filter.hpp"

#include <algorithm>
#include <cmath>
#include <span>

#include "walk/core/error.hpp"
#include "walk/core/robot/kinematics.hpp"

namespace walk {

namespace {

/// Central difference of column k of a 3 x n matrix (one-sided at the ends) / T.
Eigen::Vector3d derivative(const Eigen::Matrix3Xd& m, Eigen::Index k, double t) {
  const Eigen::Index n = m.cols();
  if (n < 2) return Eigen::Vector3d::Zero();
  const Eigen::Index a = std::max<Eigen::Index>(k - 1, 0);
  const Eigen::Index b = std::min<Eigen::Index>(k + 1, n - 1);
  return (m.col(b) - m.col(a)) / (static_cast<double>(b - a) * t);
}

Eigen::Isometry3d footPose(const Eigen::Matrix<double, 4, Eigen::Dynamic>& pose, Eigen::Index k) {
  Eigen::Isometry3d f = Eigen::Isometry3d::Identity();
  f.linear() = Eigen::AngleAxisd(pose(3, k), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  f.translation() = pose.col(k).head<3>();
  return f;
}

}  // namespace

MultibodyZmp::MultibodyZmp(const RobotModel& model, double sample_period)
    : model_(model), sample_period_(sample_period), data_(model) {}

void MultibodyZmp::compute(const std::vector<Eigen::Isometry3d>& base, const Eigen::MatrixXd& q,
                           Eigen::Ref<Eigen::Matrix2Xd> zmp) {
  const Eigen::Index n = q.cols();
  const std::size_t bodies = model_.bodies().size();
  const double t = sample_period_;
  body_com_.assign(bodies, Eigen::Matrix3Xd(3, n));
  body_rotation_.assign(bodies, std::vector<Eigen::Matrix3d>(static_cast<std::size_t>(n)));
  linear_.resize(3, n);
  angular_.resize(3, n);
  com_.resize(3, n);
  // Body CoMs and orientations along the motion.
  for (Eigen::Index k = 0; k < n; ++k) {
    forwardKinematics(model_, data_, base[static_cast<std::size_t>(k)], q.col(k));
    for (std::size_t b = 0; b < bodies; ++b) {
      body_com_[b].col(k) = data_.body_com[b];
      body_rotation_[b][static_cast<std::size_t>(k)] = data_.body_pose[b].linear();
    }
  }
  // Momenta: P = sum m_i cd_i, L = sum m_i c_i x cd_i + R_i I_i R_i' w_i (about the origin).
  const double total = model_.totalMass();
  for (Eigen::Index k = 0; k < n; ++k) {
    Eigen::Vector3d p = Eigen::Vector3d::Zero(), l = Eigen::Vector3d::Zero();
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    const Eigen::Index a = std::max<Eigen::Index>(k - 1, 0);
    const Eigen::Index e = std::min<Eigen::Index>(k + 1, n - 1);
    for (std::size_t b = 0; b < bodies; ++b) {
      const Body& body = model_.bodies()[b];
      const Eigen::Vector3d ci = body_com_[b].col(k);
      const Eigen::Vector3d vi = derivative(body_com_[b], k, t);
      Eigen::Vector3d wi = Eigen::Vector3d::Zero();
      if (e > a) {
        const Eigen::Matrix3d dr = body_rotation_[b][static_cast<std::size_t>(e)] *
                                   body_rotation_[b][static_cast<std::size_t>(a)].transpose();
        const Eigen::AngleAxisd aa(dr);
        wi = aa.angle() * aa.axis() / (static_cast<double>(e - a) * t);
      }
      const Eigen::Matrix3d& r = body_rotation_[b][static_cast<std::size_t>(k)];
      p += body.mass * vi;
      l += body.mass * ci.cross(vi) + r * body.inertia * r.transpose() * wi;
      c += body.mass * ci;
    }
    linear_.col(k) = p;
    angular_.col(k) = l;
    com_.col(k) = c / total;
  }
  // ZMP on z = 0 from F = Pd - M g0 and N = Ld - M c x g0.
  const Eigen::Vector3d g0(0.0, 0.0, -9.81);
  for (Eigen::Index k = 0; k < n; ++k) {
    const Eigen::Vector3d f = derivative(linear_, k, t) - total * g0;
    const Eigen::Vector3d m = derivative(angular_, k, t) - total * com_.col(k).cross(g0);
    zmp(0, k) = -m.y() / f.z();
    zmp(1, k) = m.x() / f.z();
  }
}

DynamicFilter::DynamicFilter(const RobotModel& model, const Eigen::VectorXd& initial_joints,
                             double sample_period, const DynamicFilterConfig& config)
    : model_(model),
      config_(config),
      ik_(model),
      initial_joints_(initial_joints),
      zmp_(model, sample_period) {
  if (initial_joints.size() != model.nq()) {
    throw Error("dynamic filter: initial joints: expected " + std::to_string(model.nq()) +
                " values, got " + std::to_string(initial_joints.size()));
  }
  if (config.passes < 1) {
    throw Error("dynamic filter: passes: expected >= 1, got " + std::to_string(config.passes));
  }
  const std::string* names[2] = {&config.right_sole_frame, &config.left_sole_frame};
  for (int foot = 0; foot < 2; ++foot) {
    int found = -1;
    for (std::size_t leg = 0; leg < model.legs().size(); ++leg) {
      if (model.legs()[leg].foot_frame == *names[foot]) found = static_cast<int>(leg);
    }
    if (found < 0) {
      throw Error("dynamic filter: sole frame '" + *names[foot] + "' is not the foot of a leg of " +
                  model.source());
    }
    leg_of_foot_[foot] = found;
  }
}

MultibodyZmpStatus DynamicFilter::solveMotion(const WalkingPattern& pattern,
                                              std::vector<Eigen::Isometry3d>& base,
                                              Eigen::MatrixXd& q) {
  const Eigen::Index n = pattern.size();
  base.resize(static_cast<std::size_t>(n));
  q.resize(model_.nq(), n);
  MultibodyZmpStatus status;
  status.ok = true;
  Eigen::VectorXd joints = initial_joints_;
  Eigen::Isometry3d pelvis = Eigen::Isometry3d::Identity();
  pelvis.translation() = pattern.com_position.col(0) + Eigen::Vector3d(0.0, 0.0, 0.1);
  Eigen::Isometry3d feet[2];
  for (Eigen::Index k = 0; k < n; ++k) {
    const double yr = pattern.foot_pose[0](3, k), yl = pattern.foot_pose[1](3, k);
    const double heading = std::atan2(std::sin(yr) + std::sin(yl), std::cos(yr) + std::cos(yl));
    pelvis.linear() = Eigen::AngleAxisd(heading, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    for (int foot = 0; foot < 2; ++foot) {
      feet[leg_of_foot_[foot]] = footPose(pattern.foot_pose[foot], k);
    }
    const IkResult r = ik_.solveCom(pattern.com_position.col(k), pelvis,
                                    std::span<const Eigen::Isometry3d>(feet, 2), joints);
    status.max_com_error = std::max(status.max_com_error, ik_.comError());
    if (r.status != IkStatus::Converged && status.ok) {
      status.ok = false;
      status.failed_sample = static_cast<int>(k);
    }
    base[static_cast<std::size_t>(k)] = pelvis;
    q.col(k) = joints;
  }
  return status;
}

MultibodyZmpStatus DynamicFilter::multibodyZmp(const WalkingPattern& pattern,
                                               Eigen::Matrix2Xd& zmp) {
  const MultibodyZmpStatus status = solveMotion(pattern, base_, q_);
  zmp.resize(2, pattern.size());
  zmp_.compute(base_, q_, zmp);
  return status;
}

MultibodyZmpStatus DynamicFilter::filter(const WalkingPatternGenerator& generator,
                                         WalkingPattern& pattern, Eigen::Matrix2Xd& before,
                                         Eigen::Matrix2Xd& after) {
  MultibodyZmpStatus status = multibodyZmp(pattern, before);
  if (!status.ok) return status;
  const Eigen::Index n = pattern.size();
  const PreviewController& controller = generator.controller();
  Eigen::Matrix2Xd error(2, n), sums(2, n), zmp(2, n), jerk(2, n);
  Eigen::Matrix3Xd dx(3, n), dy(3, n);
  Eigen::Matrix2Xd current = before;
  for (int pass = 0; pass < config_.passes; ++pass) {
    // Second preview stage on the multibody ZMP error, from rest at zero.
    error = pattern.zmp_reference - current;
    controller.previewSumsXY(error, sums);
    controller.trackXY(error, sums, Eigen::Matrix<double, 3, 2>::Zero(), dx, dy, zmp, jerk);
    pattern.com_position.topRows<2>().row(0) += dx.row(0);
    pattern.com_position.topRows<2>().row(1) += dy.row(0);
    pattern.com_velocity.row(0) += dx.row(1);
    pattern.com_velocity.row(1) += dy.row(1);
    pattern.com_acceleration.row(0) += dx.row(2);
    pattern.com_acceleration.row(1) += dy.row(2);
    pattern.zmp += zmp;
    pattern.jerk_x += jerk.row(0).transpose();
    pattern.jerk_y += jerk.row(1).transpose();
    status = multibodyZmp(pattern, current);
    if (!status.ok) break;
  }
  after = current;
  return status;
}

double peakZmpError(const Eigen::Matrix2Xd& zmp, const Eigen::Matrix2Xd& reference) {
  return (zmp - reference).colwise().norm().maxCoeff();
}

}  // namespace walk
