#pragma once
/// \file
/// Zero moment point (ZMP) / centre of pressure (CoP) on a horizontal ground plane z = p_z.
///
/// The ZMP of a wrench (force f, moment tau about a point p_s, both in world axes, exerted by the
/// ground on the robot) is the point p of the ground plane about which the moment's horizontal
/// components vanish: tau(p) = (p_s - p) x f + tau, tau_x(p) = tau_y(p) = 0, which gives (seed 001)
///   p_x = (-tau_y - (p_sz - p_z) f_x + p_sx f_z) / f_z,
///   p_y = ( tau_x - (p_sz - p_z) f_y + p_sy f_z) / f_z.
/// It exists only for f_z > 0 (ground pushing up); every function returns std::nullopt when
/// f_z <= min_normal_force [N] or an input is not finite, never NaN. Results are 3-vectors
/// (p_x, p_y, p_z) [m] in world coordinates.

#include <optional>
#include <span>

#include <Eigen/Core>

namespace walk {

/// A wrench at a point: force [N] and moment [N m] about `point`, world axes and coordinates.
struct ContactWrench {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();   ///< reference point of the moment [m]
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   ///< ground-on-robot force [N]
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();  ///< moment about `point` [N m]
};

/// Default threshold on the normal force below which no ZMP exists [N].
inline constexpr double kMinZmpNormalForce = 1e-6;

/// ZMP from a six-axis force/torque sensor at sensor_position [m] measuring force [N] and
/// torque [N m] (ground on robot, world axes, torque about the sensor origin), on the ground
/// plane z = ground_height [m].
std::optional<Eigen::Vector3d> zmpFromForceTorqueSensor(
    const Eigen::Vector3d& sensor_position, const Eigen::Vector3d& force,
    const Eigen::Vector3d& torque, double ground_height,
    double min_normal_force = kMinZmpNormalForce);

/// As above with the reading in sensor axes: world force = sensor_orientation * force, world
/// torque = sensor_orientation * torque (sensor_orientation = world_R_sensor).
std::optional<Eigen::Vector3d> zmpFromForceTorqueSensor(
    const Eigen::Vector3d& sensor_position, const Eigen::Matrix3d& sensor_orientation,
    const Eigen::Vector3d& force, const Eigen::Vector3d& torque, double ground_height,
    double min_normal_force = kMinZmpNormalForce);

/// ZMP of one wrench (same as the sensor form with the sensor at wrench.point).
std::optional<Eigen::Vector3d> zmp(const ContactWrench& wrench, double ground_height,
                                   double min_normal_force = kMinZmpNormalForce);

/// Combined ZMP of several feet: the ZMP of the summed wrench (each foot's wrench moved to a
/// common point and added) on z = ground_height. nullopt for no wrenches, non-finite input or
/// total f_z <= min_normal_force. Feet with f_z <= 0 still contribute their wrench.
std::optional<Eigen::Vector3d> combinedZmp(std::span<const ContactWrench> wrenches,
                                           double ground_height,
                                           double min_normal_force = kMinZmpNormalForce);

/// Force-weighted mean of per-foot CoPs: p = sum f_z,i p_i / sum f_z,i. Equals combinedZmp()
/// when every p_i is the ZMP of foot i on the same plane. Feet with f_z,i <= 0 are skipped.
/// nullopt if sizes differ, input is not finite or sum f_z,i <= min_normal_force.
std::optional<Eigen::Vector3d> weightedCop(std::span<const Eigen::Vector3d> cops,
                                           std::span<const double> normal_forces,
                                           double min_normal_force = kMinZmpNormalForce);

/// ZMP from the centroidal momentum rates of a robot of mass M [kg] with CoM c [m], CoM
/// acceleration cdd [m/s^2] and rate of angular momentum about the CoM Ldot [N m], under gravity
/// (0, 0, -gravity). The ground reaction is F = M (cdd + gravity e_z) with moment about the CoM
/// Ldot, so on z = p_z:
///   p_x = c_x - (c_z - p_z) F_x / F_z - Ldot_y / F_z,
///   p_y = c_y - (c_z - p_z) F_y / F_z + Ldot_x / F_z.
/// (With Ldot = 0: p = c - (c_z - p_z) cdd_xy / (g + cdd_z), the point-mass ZMP.)
std::optional<Eigen::Vector3d> zmpFromMomentumRates(
    double mass, const Eigen::Vector3d& com, const Eigen::Vector3d& com_acceleration,
    const Eigen::Vector3d& angular_momentum_rate, double ground_height, double gravity = 9.81,
    double min_normal_force = kMinZmpNormalForce);

}  // namespace walk
