#include "walk/core/data_path.hpp"

#include <cstdlib>
#include <filesystem>
#include <vector>

#include "walk/core/error.hpp"

namespace walk {

std::string dataPath(const std::string& relative) {
  std::vector<std::filesystem::path> roots;
  if (const char* env = std::getenv("WALK_DATA_DIR"); env != nullptr && *env != '\0') {
    roots.emplace_back(env);
  }
  roots.emplace_back(WALK_SOURCE_DATA_DIR);
  roots.emplace_back(WALK_INSTALL_DATA_DIR);
  std::string looked;
  for (const auto& root : roots) {
    const auto candidate = root / relative;
    if (std::filesystem::exists(candidate)) {
      return candidate.string();
    }
    looked += " " + candidate.string();
  }
  throw Error("data file '" + relative + "' not found; looked at:" + looked);
}

}  // namespace walk
