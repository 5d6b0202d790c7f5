#include "walk/sim/terrain.hpp"

#include <cmath>

#include "walk/core/error.hpp"

namespace walk::sim {

std::string terrainTypeName(TerrainType type) {
  switch (type) {
    case TerrainType::Plane: return "plane";
    case TerrainType::Slope: return "slope";
    case TerrainType::Stairs: return "stairs";
    case TerrainType::Rough: return "rough";
  }
  return "?";
}

TerrainType terrainTypeFromName(const std::string& name) {
  for (TerrainType t : {TerrainType::Plane, TerrainType::Slope, TerrainType::Stairs,
                        TerrainType::Rough}) {
    if (terrainTypeName(t) == name) return t;
  }
  throw Error("terrain.type: expected one of plane, slope, stairs, rough; got '" + name + "'");
}

namespace {
// walk::require for a key of the terrain section.
void require(bool ok, const char* field, const char* expected, double got) {
  if (!ok) walk::require(false, std::string("terrain.") + field, expected, got);
}
}  // namespace

void validate(const TerrainConfig& c) {
  require(std::isfinite(c.height), "height", "a finite number", c.height);
  switch (c.type) {
    case TerrainType::Plane: break;
    case TerrainType::Slope:
      require(std::abs(c.slope_angle) < M_PI / 2, "slope_angle", "|angle| < pi/2", c.slope_angle);
      require(std::isfinite(c.slope_direction), "slope_direction", "a finite number",
              c.slope_direction);
      break;
    case TerrainType::Stairs:
      require(c.stair_rise > 0, "stair_rise", "a number > 0", c.stair_rise);
      require(c.stair_run > 0, "stair_run", "a number > 0", c.stair_run);
      require(c.stair_count >= 1 && c.stair_count <= kMaxStairCount, "stair_count",
              "an integer in [1, 1000]", c.stair_count);
      require(c.stair_landing > 0, "stair_landing", "a number > 0", c.stair_landing);
      require(c.stair_width > 0, "stair_width", "a number > 0", c.stair_width);
      require(std::isfinite(c.stair_start), "stair_start", "a finite number", c.stair_start);
      break;
    case TerrainType::Rough:
      require(c.rough_cell > 0, "rough_cell", "a number > 0", c.rough_cell);
      require(c.rough_extent > 0, "rough_extent", "a number > 0", c.rough_extent);
      require(c.rough_amplitude >= 0, "rough_amplitude", "a number >= 0", c.rough_amplitude);
      require(c.rough_extent / c.rough_cell <= 400, "rough_extent / rough_cell",
              "at most 400 cells per side", c.rough_extent / c.rough_cell);
      break;
  }
}

}  // namespace walk::sim
