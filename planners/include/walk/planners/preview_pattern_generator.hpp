#pragma once
/// \file
/// ZMP preview control (WalkingPatternGenerator, walking_pattern.hpp) behind the
/// PatternGenerator interface; adds the DCM xi = x + xd / w of the generated CoM motion.

#include <Eigen/Core>

#include "walk/planners/pattern_generator.hpp"
#include "walk/planners/walking_pattern.hpp"

namespace walk {

class PreviewPatternGenerator final : public PatternGenerator {
 public:
  /// Validates the plan and builds the preview controller (walk::Error naming the key).
  explicit PreviewPatternGenerator(const FootstepPlan& plan);

  const char* name() const override { return "preview"; }
  void generate() override;
  const WalkingPattern& pattern() const override { return generator_.pattern(); }
  const Eigen::Matrix2Xd& dcm() const override { return dcm_; }
  const FootstepPlan& plan() const override { return generator_.plan(); }
  /// The wrapped generator.
  const WalkingPatternGenerator& generator() const { return generator_; }

 private:
  WalkingPatternGenerator generator_;
  double omega_;
  Eigen::Matrix2Xd dcm_;  ///< (2 x n)
};

}  // namespace walk
