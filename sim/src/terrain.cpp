#include "walk/sim/terrain.hpp"

#include <algorithm>
#include <cmath>

#include "walk/core/error.hpp"

namespace walk::sim {

std::string terrainTypeName(TerrainType type) {
  switch (type) {
    case TerrainType::Plane: return "plane";
    case TerrainType::Slope: return "slope";
    case TerrainType::Stairs: return "stairs";
    case TerrainType::Rough: return "rough";
    case TerrainType::Ramp: return "ramp";
    case TerrainType::Platforms: return "platforms";
    case TerrainType::Tilting: return "tilting";
  }
  return "?";
}

TerrainType terrainTypeFromName(const std::string& name) {
  for (TerrainType t : {TerrainType::Plane, TerrainType::Slope, TerrainType::Stairs,
                        TerrainType::Rough, TerrainType::Ramp, TerrainType::Platforms,
                        TerrainType::Tilting}) {
    if (terrainTypeName(t) == name) return t;
  }
  throw Error(
      "terrain.type: expected one of plane, slope, stairs, rough, ramp, platforms, tilting; got '" +
      name + "'");
}

std::vector<PlatformConfig> defaultPlatforms() {
  PlatformConfig right, left;
  right.position = Eigen::Vector2d(0.0, -0.1);
  left.position = Eigen::Vector2d(0.0, 0.1);
  return {right, left};
}

double platformOffset(const PlatformConfig& p, double t) {
  return p.amplitude * std::sin(2.0 * M_PI * p.frequency * t + p.phase);
}

double tiltAngleAt(double tilt_angle, double tilt_start, double tilt_duration, double t) {
  const double u = std::clamp((t - tilt_start) / tilt_duration, 0.0, 1.0);
  return tilt_angle * u * u * u * (10.0 + u * (-15.0 + 6.0 * u));
}

double rampTopHeight(const TerrainConfig& c) {
  return c.height + c.ramp_length * std::tan(c.ramp_angle);
}

namespace {
// walk::require for a key of the terrain section.
void require(bool ok, const char* field, const char* expected, double got) {
  if (!ok) walk::require(false, std::string("terrain.") + field, expected, got);
}
}  // namespace

void validate(const TerrainConfig& c) {
  // Lengths in (0, kMaxTerrainSize] and coordinates within +-kMaxTerrainSize [m].
  auto length = [](double v) { return v > 0 && v <= kMaxTerrainSize; };
  auto coordinate = [](double v) { return std::abs(v) <= kMaxTerrainSize; };
  require(coordinate(c.height), "height", "a number within +-1e4 m", c.height);
  switch (c.type) {
    case TerrainType::Plane: break;
    case TerrainType::Slope:
      require(std::abs(c.slope_angle) < M_PI / 2, "slope_angle", "|angle| < pi/2", c.slope_angle);
      require(std::abs(c.slope_direction) <= 1e3, "slope_direction", "a number within +-1e3 rad",
              c.slope_direction);
      break;
    case TerrainType::Stairs:
      require(length(c.stair_rise), "stair_rise", "a number in (0, 1e4] m", c.stair_rise);
      require(length(c.stair_run), "stair_run", "a number in (0, 1e4] m", c.stair_run);
      require(c.stair_count >= 1 && c.stair_count <= kMaxStairCount, "stair_count",
              "an integer in [1, 1000]", c.stair_count);
      require(length(c.stair_landing), "stair_landing", "a number in (0, 1e4] m",
              c.stair_landing);
      require(length(c.stair_width), "stair_width", "a number in (0, 1e4] m", c.stair_width);
      require(coordinate(c.stair_start), "stair_start", "a number within +-1e4 m",
              c.stair_start);
      require(coordinate(c.height + c.stair_count * c.stair_rise), "stair_rise",
              "a top step (height + stair_count stair_rise) within 1e4 m, got the top at",
              c.height + c.stair_count * c.stair_rise);
      require(coordinate(c.stair_start + c.stair_count * c.stair_run + c.stair_landing),
              "stair_run", "stairs ending (stair_start + stair_count stair_run + stair_landing) "
              "within 1e4 m, got the end at",
              c.stair_start + c.stair_count * c.stair_run + c.stair_landing);
      break;
    case TerrainType::Rough:
      require(c.rough_cell >= kMinRoughCell && c.rough_cell <= kMaxTerrainSize, "rough_cell",
              "a number in [1e-3, 1e4] m", c.rough_cell);
      require(length(c.rough_extent), "rough_extent", "a number in (0, 1e4] m", c.rough_extent);
      require(c.rough_amplitude >= 0 && c.rough_amplitude <= kMaxTerrainSize, "rough_amplitude",
              "a number in [0, 1e4] m", c.rough_amplitude);
      require(c.rough_extent / c.rough_cell <= 400, "rough_extent / rough_cell",
              "at most 400 cells per side", c.rough_extent / c.rough_cell);
      require(coordinate(c.rough_offset.x()), "rough_offset[0]", "a number within +-1e4 m",
              c.rough_offset.x());
      require(coordinate(c.rough_offset.y()), "rough_offset[1]", "a number within +-1e4 m",
              c.rough_offset.y());
      require(c.rough_flat_start >= 0 && c.rough_flat_start <= kMaxTerrainSize,
              "rough_flat_start", "a number in [0, 1e4] m", c.rough_flat_start);
      break;
    case TerrainType::Ramp:
      require(coordinate(c.ramp_start), "ramp_start", "a number within +-1e4 m", c.ramp_start);
      require(length(c.ramp_length), "ramp_length", "a number in (0, 1e4] m", c.ramp_length);
      require(std::abs(c.ramp_angle) <= kMaxRampAngle, "ramp_angle", "|angle| <= 0.5 rad",
              c.ramp_angle);
      require(length(c.ramp_width), "ramp_width", "a number in (0, 1e4] m", c.ramp_width);
      require(length(c.ramp_landing), "ramp_landing", "a number in (0, 1e4] m", c.ramp_landing);
      require(coordinate(rampTopHeight(c)), "ramp_length",
              "a top height (height + ramp_length tan(ramp_angle)) within +-1e4 m",
              rampTopHeight(c));
      require(coordinate(c.ramp_start + c.ramp_length + c.ramp_landing), "ramp_length",
              "a ramp end (ramp_start + ramp_length + ramp_landing) within +-1e4 m",
              c.ramp_start + c.ramp_length + c.ramp_landing);
      require(coordinate(c.ramp_start - c.ramp_landing), "ramp_landing",
              "a ramp beginning (ramp_start - ramp_landing) within +-1e4 m",
              c.ramp_start - c.ramp_landing);
      break;
    case TerrainType::Platforms: {
      const int n = static_cast<int>(c.platforms.size());
      require(n >= 1 && n <= kMaxPlatforms, "platforms", "a list of 1..64 platforms", n);
      for (int i = 0; i < n; ++i) {
        const PlatformConfig& p = c.platforms[static_cast<std::size_t>(i)];
        const std::string key = "terrain.platforms[" + std::to_string(i) + "].";
        for (int k = 0; k < 2; ++k) {
          walk::require(coordinate(p.position[k]), key + "position",
                        "coordinates within +-1e4 m", p.position[k]);
        }
        for (int k = 0; k < 3; ++k) {
          walk::require(length(p.size[k]), key + "size", "edge lengths in (0, 1e4] m",
                        p.size[k]);
        }
        walk::require(p.amplitude >= 0 && p.amplitude <= kMaxPlatformAmplitude,
                      key + "amplitude", "a number in [0, 1] m", p.amplitude);
        walk::require(p.frequency >= 0 && p.frequency <= kMaxPlatformFrequency,
                      key + "frequency", "a number in [0, 100] Hz", p.frequency);
        walk::require(std::abs(p.phase) <= 1e3, key + "phase", "a number within +-1e3 rad",
                      p.phase);
      }
      break;
    }
    case TerrainType::Tilting:
      require(std::abs(c.tilt_axis) <= 1e3, "tilt_axis", "a number within +-1e3 rad",
              c.tilt_axis);
      require(std::abs(c.tilt_angle) < M_PI / 2, "tilt_angle", "|angle| < pi/2", c.tilt_angle);
      require(c.tilt_start >= 0 && c.tilt_start <= 1e9, "tilt_start", "a time in [0, 1e9] s",
              c.tilt_start);
      require(c.tilt_duration > 0 && c.tilt_duration <= 1e9, "tilt_duration",
              "a duration in (0, 1e9] s", c.tilt_duration);
      require(length(c.tilt_extent), "tilt_extent", "a number in (0, 1e4] m", c.tilt_extent);
      break;
  }
}

}  // namespace walk::sim
