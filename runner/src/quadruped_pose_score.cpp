#include "walk/runner/quadruped_pose_score.hpp"

#include <algorithm>
#include <cmath>

#include "walk/core/math/rpy.hpp"

namespace walk::runner {

QuadrupedPoseScore::QuadrupedPoseScore(const QuadrupedCommandSchedule& commands, double duration,
                                       double window, double foot_radius)
    : commands_(commands), window_(window), foot_radius_(foot_radius) {
  const auto& c = commands_.commands();
  for (std::size_t i = 0; i < c.size(); ++i) {
    PoseSegment s;
    s.to = i + 1 < c.size() ? c[i + 1].time : duration;
    s.from = std::max(c[i].time, s.to - window);
    segments_.push_back(s);
  }
}

void QuadrupedPoseScore::observe(double t, const sim::Robot& robot) {
  const Eigen::Vector3d rpy = rotationToRpy(robot.basePose().linear());
  const Eigen::Vector3d com = robot.centerOfMass();
  if (!started_) {
    started_ = true;
    double ground = 0.0;
    const int feet = static_cast<int>(robot.feet().size());
    for (int i = 0; i < feet; ++i) ground += robot.linkPose(robot.footLink(i)).translation().z();
    ground = feet > 0 ? ground / feet - foot_radius_ : 0.0;
    const auto& c = commands_.commands();
    for (std::size_t i = 0; i < c.size(); ++i) {
      segments_[i].commanded_rpy = Eigen::Vector3d(c[i].rpy.x(), c[i].rpy.y(), rpy.z() + c[i].rpy.z());
      segments_[i].commanded_height =
          (c[i].height > 0.0 ? ground + c[i].height : com.z()) + c[i].offset.z();
    }
  }
  PoseSegment& s = segments_[commands_.indexAt(t)];
  if (t < s.from || t >= s.to) return;
  Eigen::Vector3d e = rpy - s.commanded_rpy;
  for (int k = 0; k < 3; ++k) e(k) = std::abs(std::atan2(std::sin(e(k)), std::cos(e(k))));
  s.max_rpy_error = s.max_rpy_error.cwiseMax(e);
  s.max_height_error = std::max(s.max_height_error, std::abs(com.z() - s.commanded_height));
  ++s.samples;
}

std::vector<PoseSegment> QuadrupedPoseScore::segments() const {
  std::vector<PoseSegment> out;
  for (const PoseSegment& s : segments_) {
    if (s.samples > 0) out.push_back(s);
  }
  return out;
}

double QuadrupedPoseScore::maxRollPitchError() const {
  double e = 0.0;
  for (const PoseSegment& s : segments()) e = std::max({e, s.max_rpy_error.x(), s.max_rpy_error.y()});
  return e;
}

double QuadrupedPoseScore::maxYawError() const {
  double e = 0.0;
  for (const PoseSegment& s : segments()) e = std::max(e, s.max_rpy_error.z());
  return e;
}

double QuadrupedPoseScore::maxHeightError() const {
  double e = 0.0;
  for (const PoseSegment& s : segments()) e = std::max(e, s.max_height_error);
  return e;
}

}  // namespace walk::runner
