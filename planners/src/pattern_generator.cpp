#include "walk/planners/pattern_generator.hpp"

#include "walk/core/error.hpp"
#include "walk/planners/dcm_planner.hpp"
#include "walk/planners/preview_pattern_generator.hpp"

namespace walk {

const std::vector<std::string>& patternGeneratorNames() {
  static const std::vector<std::string> names = {"preview", "dcm"};
  return names;
}

std::unique_ptr<PatternGenerator> makePatternGenerator(std::string_view name,
                                                       const FootstepPlan& plan) {
  if (name == "preview") return std::make_unique<PreviewPatternGenerator>(plan);
  if (name == "dcm") return std::make_unique<DcmPlanner>(plan);
  std::string known;
  for (const auto& n : patternGeneratorNames()) known += (known.empty() ? "" : ", ") + n;
  throw Error("pattern generator: expected one of " + known + ", got '" + std::string(name) + "'");
}

}  // namespace walk
