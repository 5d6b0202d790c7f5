#pragma once
/// \file
/// Step adaptation by the capture point: after a disturbance, from the measured CoM state and
/// the current stance foot, the next footsteps and their timing that bring the LIPM to rest
/// within the step limits of walk/planners/capture_point.hpp, or "not capturable in N steps".
///
/// Strategy, for the smallest n <= max_steps with the ICP offset xi in D_n (foot frame):
///   for k = n .. 1:
///     ZMP: any p in S with y = e^{w dt} xi - (e^{w dt} - 1) p in L + D_{k-1}; the set of such p
///          is S intersected with (e^{w dt} xi - (L + D_{k-1})) / (e^{w dt} - 1), and the
///          centroid of that polygon is taken (a margin from both constraints);
///     step: any s in L with y - s in D_{k-1}: the centroid of L intersected with y - D_{k-1};
///     the ZMP is held for dt = step_time, the foot lands at s (same heading), xi <- y - s;
///   finally the ZMP is held at the ICP (inside the sole since D_0 = S): the CoM comes to rest
///   over it, x(t) - xi = (x(0) - xi) e^{-w t}.
/// With a stance leg (StanceFoot::leg Right or Left) the regions alternate between the legs and
/// each landing foot stays on its own side (capture_point.hpp); the result's final_stance
/// carries the leg after the last step.
/// Times are measured from the query; positions are world x-y [m].

#include <Eigen/Core>
#include <array>

#include "walk/models/lipm.hpp"
#include "walk/planners/capture_point.hpp"

namespace walk {

/// Outcome of a step-adaptation query.
enum class StepAdaptationStatus {
  Captured = 0,       ///< capturable in result.steps steps (0: ankle strategy, no step)
  NotCapturable = 1,  ///< not capturable in max_steps steps (nothing planned)
  InvalidInput = 2,   ///< non-finite state or stance foot
};

/// Name of a status in output ("captured", "not capturable", "invalid input").
const char* stepAdaptationStatusName(StepAdaptationStatus status);

/// One planned step.
struct AdaptedStep {
  Eigen::Vector2d zmp = Eigen::Vector2d::Zero();  ///< ZMP held on the stance foot before it [m]
  double touchdown_time = 0.0;                    ///< from the query [s]
  Eigen::Vector2d position = Eigen::Vector2d::Zero();       ///< landing sole centre [m]
  double yaw = 0.0;                                         ///< landing heading [rad]
  Eigen::Vector2d capture_point = Eigen::Vector2d::Zero();  ///< predicted ICP at touch-down [m]
};

/// Result of a query (no heap storage).
struct StepAdaptationResult {
  StepAdaptationStatus status = StepAdaptationStatus::InvalidInput;
  int steps = 0;                                          ///< number of steps planned
  std::array<AdaptedStep, CapturePoint::kMaxSteps> step;  ///< the first `steps` are valid
  Eigen::Vector2d final_zmp = Eigen::Vector2d::Zero();    ///< ZMP (= ICP) after the last step
  StanceFoot final_stance;                                ///< stance foot after the last step
};

/// Immutable step adaptation over one capturability analysis.
class StepAdaptation {
 public:
  /// Throws walk::Error if the configuration is not valid (see CapturePoint).
  explicit StepAdaptation(const CapturePointConfig& config = {});

  const CapturePoint& capturePoint() const { return capture_; }

  /// Footsteps that capture `state` from `stance` in at most max_steps (<= config max_steps;
  /// negative: the configured maximum) steps. Never throws, allocates nothing.
  StepAdaptationResult solve(const LipmState& state, const StanceFoot& stance,
                             int max_steps = -1) const;

 private:
  CapturePoint capture_;
};

}  // namespace walk
