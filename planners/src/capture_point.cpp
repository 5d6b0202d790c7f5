#include "walk/planners/capture_point.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <string>

#include "walk/core/config/config_node.hpp"
#include "walk/core/config/number_check.hpp"
#include "walk/core/error.hpp"

namespace walk {

void load(const ConfigNode& node, CapturePointConfig& config) {
  const NumberCheck positive = NumberCheck::positive();
  node.required("com_height", config.com_height, positive);
  node.required("gravity", config.gravity, positive);
  node.required("sole_length", config.sole_length, positive);
  node.required("sole_width", config.sole_width, positive);
  node.required("max_step_length", config.max_step_length, positive);
  node.required("step_time", config.step_time, positive);
  node.required("min_step_width", config.min_step_width);
  node.required("max_steps", config.max_steps,
                NumberCheck::between(0.0, static_cast<double>(CapturePoint::kMaxSteps)));
  node.required("reach_vertices", config.reach_vertices, NumberCheck::between(8.0, 64.0));
  if (config.reach_vertices % 4 != 0) {
    node.child("reach_vertices")
        .fail("expected a multiple of 4, got " + std::to_string(config.reach_vertices));
  }
}

CapturePoint::CapturePoint(const CapturePointConfig& config)
    : config_(config), lipm_({config.com_height, config.gravity}) {
  requirePositive(config.sole_length, "CapturePointConfig.sole_length");
  requirePositive(config.sole_width, "CapturePointConfig.sole_width");
  requirePositive(config.max_step_length, "CapturePointConfig.max_step_length");
  requirePositive(config.step_time, "CapturePointConfig.step_time");
  if (config.max_steps < 0 || config.max_steps > kMaxSteps) {
    throw Error("CapturePointConfig.max_steps: expected 0.." + std::to_string(kMaxSteps) +
                ", got " + std::to_string(config.max_steps));
  }
  if (config.reach_vertices < 8 || config.reach_vertices > 64 || config.reach_vertices % 4 != 0) {
    throw Error("CapturePointConfig.reach_vertices: expected a multiple of 4 in 8..64, got " +
                std::to_string(config.reach_vertices));
  }
  if (!std::isfinite(config.min_step_width) ||
      std::abs(config.min_step_width) >= config.max_step_length) {
    throw Error("CapturePointConfig.min_step_width: expected |value| < max_step_length = " +
                std::to_string(config.max_step_length) + ", got " +
                std::to_string(config.min_step_width));
  }
  const Eigen::Vector2d half(0.5 * config.sole_length, 0.5 * config.sole_width);
  sole_ = CaptureRegion::rectangle(-half, half);
  const double l = config.max_step_length;
  const double wmin = config.min_step_width;
  const CaptureRegion disk =
      CaptureRegion::regularPolygon(Eigen::Vector2d::Zero(), l, config.reach_vertices);
  reach_[0] = disk;
  // Right stance: the left foot lands to the left (y >= wmin); left stance: to the right.
  reach_[1] = CaptureRegion::intersection(
      disk, CaptureRegion::rectangle(Eigen::Vector2d(-2 * l, wmin), Eigen::Vector2d(2 * l, 2 * l)));
  reach_[2] = CaptureRegion::intersection(
      disk,
      CaptureRegion::rectangle(Eigen::Vector2d(-2 * l, -2 * l), Eigen::Vector2d(2 * l, -wmin)));
  const double decay = std::exp(-lipm_.omega() * config.step_time);
  const CaptureRegion sole_part = sole_.scaled(1.0 - decay);
  const int next[3] = {0, 2, 1};
  for (int leg = 0; leg < 3; ++leg) regions_[leg][0] = sole_;
  for (int n = 0; n <= config.max_steps; ++n) {
    for (int leg = 0; leg < 3; ++leg) {
      targets_[leg][n] = CaptureRegion::minkowskiSum(reach_[leg], regions_[next[leg]][n]);
      if (targets_[leg][n].overflow() || regions_[leg][n].overflow()) {
        throw Error("CapturePointConfig.reach_vertices: capture regions exceed " +
                    std::to_string(CaptureRegion::kMaxVertices) + " vertices");
      }
    }
    if (n == config.max_steps) break;
    for (int leg = 0; leg < 3; ++leg) {
      regions_[leg][n + 1] = CaptureRegion::minkowskiSum(targets_[leg][n].scaled(decay), sole_part);
    }
  }
}

Eigen::Vector2d CapturePoint::afterTime(const Eigen::Vector2d& capture_point,
                                        const Eigen::Vector2d& zmp, double t) const {
  return zmp + (capture_point - zmp) * std::exp(lipm_.omega() * t);
}

Eigen::Vector2d CapturePoint::footOffset(const LipmState& state, const StanceFoot& stance) const {
  return Eigen::Rotation2Dd(-stance.yaw) * (instantaneous(state) - stance.position);
}

bool CapturePoint::isCapturable(const LipmState& state, const StanceFoot& stance, int n,
                                double tol) const {
  if (n < 0) return false;
  if (n > config_.max_steps) n = config_.max_steps;
  return capturable(n, stance.leg).contains(footOffset(state, stance), tol);
}

int CapturePoint::stepsToCapture(const LipmState& state, const StanceFoot& stance,
                                 double tol) const {
  const Eigen::Vector2d offset = footOffset(state, stance);
  if (!offset.allFinite()) return -1;
  for (int n = 0; n <= config_.max_steps; ++n) {
    if (capturable(n, stance.leg).contains(offset, tol)) return n;
  }
  return -1;
}

CaptureRegion CapturePoint::captureRegion(const LipmState& state, const StanceFoot& stance,
                                          int n) const {
  if (n < 1 || n > config_.max_steps) return CaptureRegion();
  const double grow = std::exp(lipm_.omega() * config_.step_time);
  const Eigen::Vector2d offset = footOffset(state, stance);
  // ICPs at touch-down (foot frame): grow xi + (1 - grow) S, then the step s must leave
  // y - s in D_{n-1}, i.e. s in y + (-D_{n-1}), and be reachable.
  const CaptureRegion touchdown = sole_.scaled(1.0 - grow).translated(grow * offset);
  const CaptureRegion steps = CaptureRegion::minkowskiSum(
      touchdown, capturable(n - 1, nextStanceLeg(stance.leg)).scaled(-1.0));
  return CaptureRegion::intersection(steps, reach(stance.leg))
      .transformed(stance.yaw, stance.position);
}

}  // namespace walk
