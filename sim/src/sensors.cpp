#include "walk/sim/sensors.hpp"

#include <cmath>

#include "walk/core/error.hpp"

namespace walk::sim {

Eigen::Matrix3d rotationFromRpy(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

// The measured ZMP of the header from foot wrenches (sole frames) at the given sole frames:
// F = sum f_i, T = sum (tau_i + p_i x f_i) in world axes, on the plane z = p_z (the f_z-weighted
// mean height of the soles carrying more than 1 N); false (zmp zero) when F_z <= 1 N.
bool measuredZmp(const std::vector<FootWrench>& feet, const std::vector<Eigen::Isometry3d>& soles,
                 Eigen::Vector3d& zmp) {
  Eigen::Vector3d force = Eigen::Vector3d::Zero(), torque = Eigen::Vector3d::Zero();
  double height = 0.0, weight = 0.0;
  for (std::size_t i = 0; i < feet.size(); ++i) {
    const Eigen::Vector3d f = soles[i].linear() * feet[i].force;
    force += f;
    torque += soles[i].linear() * feet[i].torque + soles[i].translation().cross(f);
    if (f.z() > 1.0) {
      height += f.z() * soles[i].translation().z();
      weight += f.z();
    }
  }
  if (!(force.z() > 1.0 && weight > 0.0)) {
    zmp.setZero();
    return false;
  }
  const double pz = height / weight;
  zmp = Eigen::Vector3d((pz * force.x() - torque.y()) / force.z(),
                        (torque.x() + pz * force.y()) / force.z(), pz);
  return true;
}

Sensors::Sensors(Robot& robot, const ImuConfig& imu, std::uint64_t seed)
    : robot_(&robot), config_(imu), soles_(robot.feet().size()), truth_feet_(robot.feet().size()), rng_(seed) {
  for (const auto& [name, v] : {std::pair{"gyro_noise", imu.gyro_noise},
                                std::pair{"gyro_bias", imu.gyro_bias},
                                std::pair{"accel_noise", imu.accel_noise},
                                std::pair{"accel_bias", imu.accel_bias}}) {
    require(v >= 0.0 && v <= kMaxImuSigma, std::string("sensors.imu.") + name,
            "a number in [0, 1e6]", v);
  }
  try {
    imu_link_ = imu.link.empty() ? 0 : robot.linkIndex(imu.link);
  } catch (const Error& e) {
    throw Error(std::string("sensors.imu.link: ") + e.what());
  }
  imu_offset_.translation() = imu.position;
  imu_offset_.linear() = rotationFromRpy(imu.rpy);
  robot.trackAcceleration(imu_link_);
  // Biases first, so a run's noise sequence does not depend on how often it is read.
  gyro_bias_ = gaussian3(imu.gyro_bias);
  accel_bias_ = gaussian3(imu.accel_bias);
}

double Sensors::gaussian() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  // Box-Muller on two uniforms in (0, 1] and [0, 1) built from 53 random bits each.
  const double u1 = (static_cast<double>(rng_() >> 11) + 1.0) * 0x1.0p-53;
  const double u2 = static_cast<double>(rng_() >> 11) * 0x1.0p-53;
  const double r = std::sqrt(-2.0 * std::log(u1));
  spare_ = r * std::sin(2.0 * M_PI * u2);
  has_spare_ = true;
  return r * std::cos(2.0 * M_PI * u2);
}

Eigen::Vector3d Sensors::gaussian3(double sigma) {
  if (sigma == 0.0) return Eigen::Vector3d::Zero();
  const double x = gaussian(), y = gaussian(), z = gaussian();
  return sigma * Eigen::Vector3d(x, y, z);
}

void Sensors::resize(SensorData& out) const {
  const Eigen::Index n = robot_->nq();
  out.q.resize(n);
  out.qd.resize(n);
  out.tau.resize(n);
  out.feet.resize(robot_->feet().size());
}

void Sensors::read(double time, SensorData& out) {
  Robot& r = *robot_;
  out.time = time;
  out.q = r.jointPositions();
  out.qd = r.jointVelocities();
  out.tau = r.jointTorques();

  // IMU.
  const Eigen::Isometry3d link_pose = r.linkPose(imu_link_);
  const Eigen::Isometry3d imu_pose = link_pose * imu_offset_;
  const Twist link_twist = r.linkTwist(imu_link_);
  const Eigen::Matrix3d rt = imu_pose.linear().transpose();
  const Eigen::Vector3d omega = link_twist.angular;
  // Acceleration of the IMU point: link-origin acceleration plus the rigid-body terms
  // omega x (omega x r) (the omega-dot x r term over one step is neglected: tiny offsets).
  const Eigen::Vector3d r_w = link_pose.linear() * imu_offset_.translation();
  const Eigen::Vector3d a = r.linkAcceleration(imu_link_) + omega.cross(omega.cross(r_w));
  const Eigen::Vector3d& g = r.world().config().gravity;
  out.imu.gyro = rt * omega + gyro_bias_ + gaussian3(config_.gyro_noise);
  out.imu.accel = rt * (a - g) + accel_bias_ + gaussian3(config_.accel_noise);

  // Feet.
  for (std::size_t i = 0; i < out.feet.size(); ++i) out.feet[i] = r.footWrench(static_cast<int>(i));

}

void Sensors::readGroundTruth(double time, GroundTruth& out) const {
  const Robot& r = *robot_;
  out.time = time;
  out.base_pose = r.basePose();
  out.base_twist = r.baseTwist();
  out.com = r.centerOfMass();
  out.com_velocity = r.centerOfMassVelocity();
  out.imu_orientation = Eigen::Quaterniond((r.linkPose(imu_link_) * imu_offset_).linear());
  for (std::size_t i = 0; i < truth_feet_.size(); ++i) {
    truth_feet_[i] = r.footWrench(static_cast<int>(i));
    soles_[i] = r.linkPose(r.footLink(static_cast<int>(i)));
  }
  out.zmp_valid = measuredZmp(truth_feet_, soles_, out.zmp);
}

}  // namespace walk::sim
