#pragma once
/// \file
/// The common interface of the humanoid walking-pattern generators: a footstep plan in
/// (footstep_plan.hpp), a time-indexed pattern out: CoM position / velocity / acceleration, the
/// reference ZMP and the ZMP of the generated CoM motion, the DCM, both feet and the support
/// phase, at t_k = k T, k = 0..n-1 (WalkingPattern of walking_pattern.hpp, world frame, SI).
///
/// Generators (by name, for makePatternGenerator and walk-pattern --generator):
///   "preview"  ZMP preview control of the cart-table model (PreviewPatternGenerator),
///   "dcm"      DCM planner with continuous double support (DcmPlanner).
/// A generator is built once for a plan (validates it, allocates everything); generate()
/// then allocates nothing and never throws. Property tests run over patternGeneratorNames(),
/// so a generator added to the factory is tested with all the others.

#include <Eigen/Core>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "walk/planners/footstep_plan.hpp"
#include "walk/planners/walking_pattern.hpp"

namespace walk {

/// A walking-pattern generator for one footstep plan.
class PatternGenerator {
 public:
  virtual ~PatternGenerator() = default;

  /// Name in the factory ("preview", "dcm").
  virtual const char* name() const = 0;
  /// Computes the whole pattern (CoM, ZMP, DCM, feet, support). Never throws.
  virtual void generate() = 0;
  /// The pattern of the last generate() (sized for the plan at construction).
  virtual const WalkingPattern& pattern() const = 0;
  /// DCM xi = x + xd / w of the CoM motion (2 x n) [m], w = sqrt(g / z_c).
  virtual const Eigen::Matrix2Xd& dcm() const = 0;
  /// The plan the generator was built for.
  virtual const FootstepPlan& plan() const = 0;
};

/// Names of all generators, in the order the tests and the CLI list them.
const std::vector<std::string>& patternGeneratorNames();

/// Builds the generator `name` for `plan`. Throws walk::Error for an unknown name (listing the
/// known ones) or an invalid plan (naming the key).
std::unique_ptr<PatternGenerator> makePatternGenerator(std::string_view name,
                                                       const FootstepPlan& plan);

}  // namespace walk
