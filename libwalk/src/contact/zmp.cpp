#include "walk/core/contact/zmp.hpp"

#include <cmath>

#include <Eigen/Geometry>

namespace walk {

std::optional<Eigen::Vector3d> zmpFromForceTorqueSensor(const Eigen::Vector3d& sensor_position,
                                                        const Eigen::Vector3d& force,
                                                        const Eigen::Vector3d& torque,
                                                        double ground_height,
                                                        double min_normal_force) {
  if (!sensor_position.allFinite() || !force.allFinite() || !torque.allFinite() ||
      !std::isfinite(ground_height)) {
    return std::nullopt;
  }
  const double fz = force.z();
  if (!(fz > min_normal_force)) return std::nullopt;
  // horizontal moment about p vanishes: tau(p) = (p_s - p) x f + tau, tau_x(p) = tau_y(p) = 0
  const double dz = sensor_position.z() - ground_height;
  return Eigen::Vector3d((-torque.y() - dz * force.x() + sensor_position.x() * fz) / fz,
                         (torque.x() - dz * force.y() + sensor_position.y() * fz) / fz,
                         ground_height);
}

std::optional<Eigen::Vector3d> zmpFromForceTorqueSensor(
    const Eigen::Vector3d& sensor_position, const Eigen::Matrix3d& sensor_orientation,
    const Eigen::Vector3d& force, const Eigen::Vector3d& torque, double ground_height,
    double min_normal_force) {
  if (!sensor_orientation.allFinite()) return std::nullopt;
  return zmpFromForceTorqueSensor(sensor_position, sensor_orientation * force,
                                  sensor_orientation * torque, ground_height, min_normal_force);
}

std::optional<Eigen::Vector3d> zmp(const ContactWrench& wrench, double ground_height,
                                   double min_normal_force) {
  return zmpFromForceTorqueSensor(wrench.point, wrench.force, wrench.torque, ground_height,
                                  min_normal_force);
}

std::optional<Eigen::Vector3d> combinedZmp(std::span<const ContactWrench> wrenches,
                                           double ground_height, double min_normal_force) {
  if (wrenches.empty()) return std::nullopt;
  // common reference point: the mean of the wrench points (keeps the moments small)
  Eigen::Vector3d ref = Eigen::Vector3d::Zero();
  for (const ContactWrench& w : wrenches) ref += w.point;
  ref /= static_cast<double>(wrenches.size());
  // summed wrench about ref
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();
  for (const ContactWrench& w : wrenches) {
    force += w.force;
    torque += (w.point - ref).cross(w.force) + w.torque;
  }
  return zmpFromForceTorqueSensor(ref, force, torque, ground_height, min_normal_force);
}

std::optional<Eigen::Vector3d> weightedCop(std::span<const Eigen::Vector3d> cops,
                                           std::span<const double> normal_forces,
                                           double min_normal_force) {
  if (cops.size() != normal_forces.size()) return std::nullopt;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double total = 0.0;
  for (std::size_t i = 0; i < cops.size(); ++i) {
    const double fz = normal_forces[i];
    if (!std::isfinite(fz) || !cops[i].allFinite()) return std::nullopt;
    if (fz <= 0.0) continue;
    sum += fz * cops[i];
    total += fz;
  }
  if (!(total > min_normal_force)) return std::nullopt;
  return Eigen::Vector3d(sum / total);
}

std::optional<Eigen::Vector3d> zmpFromMomentumRates(double mass, const Eigen::Vector3d& com,
                                                    const Eigen::Vector3d& com_acceleration,
                                                    const Eigen::Vector3d& angular_momentum_rate,
                                                    double ground_height, double gravity,
                                                    double min_normal_force) {
  if (!std::isfinite(mass) || !std::isfinite(gravity) || !com.allFinite() ||
      !com_acceleration.allFinite() || !angular_momentum_rate.allFinite() ||
      !std::isfinite(ground_height)) {
    return std::nullopt;
  }
  // ground reaction F = M (cdd - g_vec), g_vec = (0, 0, -gravity); moment about the CoM = Ldot
  const Eigen::Vector3d F = mass * (com_acceleration + Eigen::Vector3d(0.0, 0.0, gravity));
  return zmpFromForceTorqueSensor(com, F, angular_momentum_rate, ground_height, min_normal_force);
}

}  // namespace walk
