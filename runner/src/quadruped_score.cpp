#include "walk/runner/quadruped_score.hpp"

#include <algorithm>
#include <cmath>

namespace walk::runner {

namespace {
constexpr double kVelocityFloor = 0.1;  // m/s
constexpr double kYawRateFloor = 0.1;   // rad/s
constexpr double kGravity = 9.81;
}  // namespace

QuadrupedScore::QuadrupedScore(const QuadrupedCommandSchedule& commands, double duration,
                               double settle, double foot_radius, double contact_force)
    : commands_(commands), settle_(settle), foot_radius_(foot_radius),
      contact_force_(contact_force) {
  const auto& c = commands_.commands();
  for (std::size_t i = 0; i < c.size(); ++i) {
    VelocitySegment s;
    s.from = c[i].time + settle;
    s.to = i + 1 < c.size() ? c[i + 1].time : duration;
    s.commanded << c[i].velocity, c[i].yaw_rate;
    segments_.push_back(s);
  }
  sums_.assign(segments_.size(), Eigen::Vector3d::Zero());
}

void QuadrupedScore::observe(double t, double h, const sim::Robot& robot) {
  const Eigen::Isometry3d base = robot.basePose();
  const sim::Twist twist = robot.baseTwist();
  const Eigen::Vector3d com = robot.centerOfMass();
  const Eigen::Vector3d com_velocity = robot.centerOfMassVelocity();
  const Eigen::Matrix3d& R = base.linear();
  const double yaw = std::atan2(R(1, 0), R(0, 0));

  // Feet: loaded, contact points, slip.
  double ground = 0.0;
  int loaded = 0;
  const int feet = std::min<int>(4, static_cast<int>(robot.feet().size()));
  for (int i = 0; i < feet; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const int link = robot.footLink(i);
    const Eigen::Isometry3d pose = robot.linkPose(link);
    const sim::FootWrench w = robot.footWrench(i);
    const bool on = (pose.linear() * w.force).z() > contact_force_;
    const Eigen::Vector3d down(0.0, 0.0, -foot_radius_);
    if (on) {
      ground += (pose.translation() + down).z();
      ++loaded;
      const sim::Twist v = robot.linkTwist(link);
      const Eigen::Vector3d contact_velocity = v.linear + v.angular.cross(down);
      slip_[k] += contact_velocity.head<2>().norm() * h;
    } else if (loaded_[k]) {  // a stance ended
      slip_total_ += slip_[k];
      max_slip_ = std::max(max_slip_, slip_[k]);
      ++stances_;
      slip_[k] = 0.0;
    }
    loaded_[k] = on;
  }
  const double height = loaded > 0 ? com.z() - ground / loaded : -1.0;
  if (!started_) {
    started_ = true;
    start_height_ = height > 0.0 ? height : com.z();
    mass_ = robot.totalMass();
    last_com_ = com.head<2>();
  }

  // Velocity per segment.
  const std::size_t index = commands_.indexAt(t);
  VelocitySegment& seg = segments_[index];
  if (t >= seg.from && t < seg.to) {
    const double c = std::cos(yaw), s = std::sin(yaw);
    const Eigen::Vector2d v(c * com_velocity.x() + s * com_velocity.y(),
                            -s * com_velocity.x() + c * com_velocity.y());
    sums_[index] += Eigen::Vector3d(v.x(), v.y(), twist.angular.z());
    ++seg.samples;
  }

  // Height and orientation.
  if (loaded > 0) {
    const double target = commands_.commands()[index].height > 0.0
                              ? commands_.commands()[index].height
                              : start_height_;
    height_sq_ += (height - target) * (height - target);
    ++height_samples_;
  }
  const double roll = std::atan2(R(2, 1), R(2, 2));
  const double pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  roll_sq_ += roll * roll;
  pitch_sq_ += pitch * pitch;
  max_tilt_ = std::max(max_tilt_, std::acos(std::clamp(R(2, 2), -1.0, 1.0)));
  ++samples_;

  // Energy and distance.
  energy_ += std::abs(robot.jointTorques().dot(robot.jointVelocities())) * h;
  distance_ += (com.head<2>() - last_com_).norm();
  last_com_ = com.head<2>();
}

std::vector<VelocitySegment> QuadrupedScore::segments() const {
  std::vector<VelocitySegment> out;
  for (std::size_t i = 0; i < segments_.size(); ++i) {
    VelocitySegment s = segments_[i];
    if (s.samples == 0) continue;
    s.measured = sums_[i] / static_cast<double>(s.samples);
    s.velocity_error = (s.measured.head<2>() - s.commanded.head<2>()).norm() /
                       std::max(s.commanded.head<2>().norm(), kVelocityFloor);
    s.yaw_rate_error =
        std::abs(s.measured.z() - s.commanded.z()) / std::max(std::abs(s.commanded.z()), kYawRateFloor);
    out.push_back(s);
  }
  return out;
}

double QuadrupedScore::maxVelocityError() const {
  double e = 0.0;
  for (const auto& s : segments()) e = std::max(e, s.velocity_error);
  return e;
}

double QuadrupedScore::maxYawRateError() const {
  double e = 0.0;
  for (const auto& s : segments()) e = std::max(e, s.yaw_rate_error);
  return e;
}

double QuadrupedScore::heightErrorRms() const {
  return height_samples_ > 0 ? std::sqrt(height_sq_ / height_samples_) : 0.0;
}
double QuadrupedScore::rollRms() const { return samples_ > 0 ? std::sqrt(roll_sq_ / samples_) : 0.0; }
double QuadrupedScore::pitchRms() const {
  return samples_ > 0 ? std::sqrt(pitch_sq_ / samples_) : 0.0;
}
double QuadrupedScore::meanSlip() const { return stances_ > 0 ? slip_total_ / stances_ : 0.0; }
double QuadrupedScore::costOfTransport() const {
  if (distance_ < 0.01 || mass_ <= 0.0) return -1.0;
  return energy_ / (mass_ * kGravity * distance_);
}

}  // namespace walk::runner
