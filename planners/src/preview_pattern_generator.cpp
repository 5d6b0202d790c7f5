#include "walk/planners/preview_pattern_generator.hpp"

#include <cmath>

namespace walk {

PreviewPatternGenerator::PreviewPatternGenerator(const FootstepPlan& plan)
    : generator_(plan),
      omega_(std::sqrt(generator_.plan().gravity / generator_.plan().com_height)),
      dcm_(2, generator_.samples()) {}

void PreviewPatternGenerator::generate() {
  generator_.generate();
  const WalkingPattern& p = generator_.pattern();
  dcm_ = p.com_position.topRows<2>() + p.com_velocity.topRows<2>() / omega_;
}

}  // namespace walk
