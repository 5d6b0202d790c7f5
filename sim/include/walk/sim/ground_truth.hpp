#pragma once
/// \file
/// The simulator's ground truth of one tick: what no robot measures. The simulation gives it to
/// the log and to scoring (tests, run summaries), never to a controller: Controller::update()
/// receives only SensorData (encoders, IMU readings, foot force/torque sensors).

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "walk/sim/robot.hpp"

namespace walk::sim {

/// True state of the robot at one tick (world frame).
struct GroundTruth {
  double time = 0.0;  ///< simulated time [s]
  Eigen::Isometry3d base_pose = Eigen::Isometry3d::Identity();  ///< base link frame
  Twist base_twist;                                            ///< base link origin
  Eigen::Vector3d com = Eigen::Vector3d::Zero();               ///< whole-body CoM [m]
  Eigen::Vector3d com_velocity = Eigen::Vector3d::Zero();      ///< [m/s]
  /// Orientation of the IMU frame (IMU -> world).
  Eigen::Quaterniond imu_orientation = Eigen::Quaterniond::Identity();
  /// ZMP of the foot sensors' wrenches at the true sole poses, world [m] (x, y, z = plane
  /// height; sensors.hpp); valid when the soles carry F_z > 1 N.
  Eigen::Vector3d zmp = Eigen::Vector3d::Zero();
  bool zmp_valid = false;
};

}  // namespace walk::sim
