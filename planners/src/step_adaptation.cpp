#include "walk/planners/step_adaptation.hpp"

#include <Eigen/Geometry>
#include <cmath>

namespace walk {

const char* stepAdaptationStatusName(StepAdaptationStatus status) {
  switch (status) {
    case StepAdaptationStatus::Captured:
      return "captured";
    case StepAdaptationStatus::NotCapturable:
      return "not capturable";
    case StepAdaptationStatus::InvalidInput:
      return "invalid input";
  }
  return "unknown";
}

StepAdaptation::StepAdaptation(const CapturePointConfig& config) : capture_(config) {}

StepAdaptationResult StepAdaptation::solve(const LipmState& state, const StanceFoot& stance,
                                           int max_steps) const {
  StepAdaptationResult result;
  if (!state.position.allFinite() || !state.velocity.allFinite() || !stance.position.allFinite() ||
      !std::isfinite(stance.yaw)) {
    result.status = StepAdaptationStatus::InvalidInput;
    return result;
  }
  const CapturePointConfig& config = capture_.config();
  if (max_steps < 0 || max_steps > config.max_steps) max_steps = config.max_steps;

  // Smallest n with the ICP offset in D_n (foot frame); a little slack for rounding.
  constexpr double kTol = 1e-9;
  Eigen::Vector2d xi = capture_.footOffset(state, stance);
  int n = -1;
  for (int k = 0; k <= max_steps; ++k) {
    if (capture_.capturable(k, stance.leg).contains(xi, kTol)) {
      n = k;
      break;
    }
  }
  if (n < 0) {
    result.status = StepAdaptationStatus::NotCapturable;
    return result;
  }

  const Eigen::Matrix2d rot = Eigen::Rotation2Dd(stance.yaw).toRotationMatrix();
  const double dt = config.step_time;
  const double grow = std::exp(capture_.omega() * dt);
  Eigen::Vector2d foot = Eigen::Vector2d::Zero();  // stance foot, foot frame of the query
  StanceLeg leg = stance.leg;
  for (int k = n; k >= 1; --k) {
    const StanceLeg next = nextStanceLeg(leg);
    // ZMPs p in S whose touch-down ICP y = grow xi - (grow - 1) p lies in L + D_{k-1}.
    const CaptureRegion zmps =
        CaptureRegion::intersection(capture_.sole(), capture_.touchdownTargets(k - 1, leg)
                                                         .scaled(-1.0 / (grow - 1.0))
                                                         .translated(grow / (grow - 1.0) * xi));
    const Eigen::Vector2d p = zmps.empty() ? capture_.sole().closestPoint(xi) : zmps.centroid();
    const Eigen::Vector2d y = grow * xi - (grow - 1.0) * p;
    // Steps s in L leaving y - s in D_{k-1}.
    const CaptureRegion steps = CaptureRegion::intersection(
        capture_.reach(leg), capture_.capturable(k - 1, next).scaled(-1.0).translated(y));
    const Eigen::Vector2d s =
        steps.empty() ? capture_.reach(leg).closestPoint(y) : steps.centroid();

    AdaptedStep& out = result.step[n - k];
    out.zmp = stance.position + rot * (foot + p);
    out.touchdown_time = (n - k + 1) * dt;
    out.capture_point = stance.position + rot * (foot + y);
    foot += s;
    out.position = stance.position + rot * foot;
    out.yaw = stance.yaw;
    xi = y - s;
    leg = next;
  }
  result.status = StepAdaptationStatus::Captured;
  result.steps = n;
  result.final_zmp = stance.position + rot * (foot + xi);
  result.final_stance.position = stance.position + rot * foot;
  result.final_stance.yaw = stance.yaw;
  result.final_stance.leg = leg;
  return result;
}

}  // namespace walk
