#include "walk/core/math/rpy.hpp"

#include <cmath>

namespace walk {

Eigen::Matrix3d rotationX(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Eigen::Matrix3d R;
  R << 1.0, 0.0, 0.0,
       0.0, c, -s,
       0.0, s, c;
  return R;
}

Eigen::Matrix3d rotationY(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Eigen::Matrix3d R;
  R << c, 0.0, s,
       0.0, 1.0, 0.0,
       -s, 0.0, c;
  return R;
}

Eigen::Matrix3d rotationZ(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Eigen::Matrix3d R;
  R << c, -s, 0.0,
       s, c, 0.0,
       0.0, 0.0, 1.0;
  return R;
}

Eigen::Matrix3d rpyToRotation(const Eigen::Vector3d& rpy) {
  return rotationZ(rpy.z()) * rotationY(rpy.y()) * rotationX(rpy.x());
}

Eigen::Vector3d rotationToRpy(const Eigen::Matrix3d& R) {
  // R(2,0) = -sin(pitch); R(0,0), R(1,0) = cos(pitch) (cos yaw, sin yaw);
  // R(2,1), R(2,2) = cos(pitch) (sin roll, cos roll)
  const double cos_pitch = std::hypot(R(0, 0), R(1, 0));
  const double pitch = std::atan2(-R(2, 0), cos_pitch);
  if (cos_pitch < 1e-10) {
    // gimbal lock: only roll -/+ yaw is defined; take roll = 0, then R = Rz(yaw) Ry(pitch)
    // and R(0,1) = -sin(yaw), R(1,1) = cos(yaw)
    return Eigen::Vector3d(0.0, pitch, std::atan2(-R(0, 1), R(1, 1)));
  }
  return Eigen::Vector3d(std::atan2(R(2, 1), R(2, 2)), pitch, std::atan2(R(1, 0), R(0, 0)));
}

Eigen::Matrix3d rpyRateToWorldAngularVelocity(const Eigen::Vector3d& rpy) {
  const double ct = std::cos(rpy.y()), st = std::sin(rpy.y());
  const double cy = std::cos(rpy.z()), sy = std::sin(rpy.z());
  Eigen::Matrix3d E;
  E << cy * ct, -sy, 0.0,
       sy * ct, cy, 0.0,
       -st, 0.0, 1.0;
  return E;
}

Eigen::Matrix3d rpyRateToBodyAngularVelocity(const Eigen::Vector3d& rpy) {
  const double cr = std::cos(rpy.x()), sr = std::sin(rpy.x());
  const double ct = std::cos(rpy.y()), st = std::sin(rpy.y());
  Eigen::Matrix3d E;
  E << 1.0, 0.0, -st,
       0.0, cr, sr * ct,
       0.0, -sr, cr * ct;
  return E;
}

std::optional<Eigen::Matrix3d> worldAngularVelocityToRpyRate(const Eigen::Vector3d& rpy,
                                                             double min_cos_pitch) {
  const double ct = std::cos(rpy.y()), st = std::sin(rpy.y());
  const double cy = std::cos(rpy.z()), sy = std::sin(rpy.z());
  if (!(std::abs(ct) >= min_cos_pitch) || !std::isfinite(rpy.z())) return std::nullopt;
  Eigen::Matrix3d Einv;
  Einv << cy / ct, sy / ct, 0.0,
          -sy, cy, 0.0,
          cy * st / ct, sy * st / ct, 1.0;
  return Einv;
}

std::optional<Eigen::Matrix3d> bodyAngularVelocityToRpyRate(const Eigen::Vector3d& rpy,
                                                            double min_cos_pitch) {
  const double cr = std::cos(rpy.x()), sr = std::sin(rpy.x());
  const double ct = std::cos(rpy.y()), st = std::sin(rpy.y());
  if (!(std::abs(ct) >= min_cos_pitch) || !std::isfinite(rpy.x())) return std::nullopt;
  Eigen::Matrix3d Einv;
  Einv << 1.0, sr * st / ct, cr * st / ct,
          0.0, cr, -sr,
          0.0, sr / ct, cr / ct;
  return Einv;
}

}  // namespace walk
