#pragma once
/// \file
/// Ground geometry of a simulated world: flat plane, slope, stairs, ramp, seeded rough ground,
/// and the moving grounds: vertically oscillating platforms and a tilting plane.
///
/// World frame z up. Plane, slope, stairs, ramp and rough ground are static (no ODE body).
/// Platforms and the tilting plane are ODE kinematic bodies (dBodySetKinematic: infinite mass,
/// moved by the World along a prescribed law, not by forces). Their collision geometry belongs to the
/// World that builds it. World::terrainHeight() gives the analytic ground height under a point
/// at the world's current time, the same surface the collision geometry represents.
///
/// Ramp (TerrainType::Ramp): with x_s = ramp_start, x_e = x_s + ramp_length and the top
/// height h_1 = height + ramp_length tan(ramp_angle), the surface over |y| <= ramp_width / 2 is
///     z = height                                 for x < x_s,
///     z = height + (x - x_s) tan(ramp_angle)     for x_s <= x <= x_e,
///     z = h_1                                    for x > x_e,
/// the raised flat part ending ramp_landing from the incline (an up-ramp's top landing, x <=
/// x_e + ramp_landing; a down-ramp's start platform, x >= x_s - ramp_landing). Everywhere else
/// (beyond the width, beyond the raised flat part) the floor is the plane z = min(height, h_1).
/// Geometry: that floor plane, a box for the raised flat part and the incline as a box of
/// thickness kRampThickness turned about y, its top face running exactly from (x_s, height) to
/// (x_e, h_1). A robot placed at x < ramp_start stands on flat ground at `height`.
///
/// Platforms (TerrainType::Platforms): box i, centred at (x_i, y_i) with edges (lx, ly, lz),
/// has its top face at
///     z_top,i(t) = height + a_i sin(2 pi f_i t + phi_i)
/// (amplitude a_i [m], frequency f_i [Hz], phase phi_i [rad]; phi = 0 for both platforms is
/// "in phase", 0 and pi "out of phase"). With phi_i = 0 or pi the tops start at `height`,
/// where the robot's initial placement puts the soles. Outside the platforms the floor is the
/// plane z = height - max_i lz (the bottom of the deepest platform).
///
/// Tilting plane (TerrainType::Tilting): the plane z = height rotated by theta(t) about the
/// horizontal axis a = (cos psi, sin psi, 0) through (0, 0, height) (psi = tilt_axis), with
/// the quintic ramp (zero rate and acceleration at both ends)
///     u = clamp((t - tilt_start) / tilt_duration, 0, 1),
///     theta(t) = tilt_angle (10 u^3 - 15 u^4 + 6 u^5).
/// A point at distance d to the left of the axis (along e_z x a) rises by d sin theta. The
/// surface is the top face of a square plate (side tilt_extent, thickness kTiltThickness).
///
/// The kinematic bodies are placed at the law's pose at the start of every step and given
/// the mean velocity over the step, v_k = (p(t_{k+1}) - p(t_k)) / h (omega_k = a (theta_{k+1} -
/// theta_k) / h), so that the contacts see the ground's velocity and the integrated pose is
/// that of t_{k+1}.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace walk::sim {

/// Kind of ground.
enum class TerrainType {
  Plane,   ///< horizontal plane z = height
  Slope,   ///< inclined plane through (0, 0, height), rising along `slope_direction`
  Stairs,  ///< plane z = height plus `stair_count` steps climbing along +x from `stair_start`
  Rough,   ///< plane z = height plus a grid of boxes with seeded random top heights
  Ramp,    ///< flat at height, an incline of `ramp_angle` along +x from `ramp_start`, flat on top
  Platforms,  ///< boxes moving vertically as z = a sin(2 pi f t + phi), over a lower floor
  Tilting,    ///< plane z = height tilting about a horizontal axis through the origin
};

/// One platform of TerrainType::Platforms (see the file comment).
struct PlatformConfig {
  /// Centre of the box in world x-y [m].
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  /// Edge lengths lx, ly, lz [m] (each in (0, kMaxTerrainSize]); the top is at the terrain
  /// height (plus the motion).
  Eigen::Vector3d size = Eigen::Vector3d(0.3, 0.15, 0.1);
  /// Vertical motion z = amplitude sin(2 pi frequency t + phase): amplitude [m] (in [0, 1]),
  /// frequency [Hz] (in [0, kMaxPlatformFrequency]), phase [rad] (within +-1e3).
  double amplitude = 0.0;
  double frequency = 0.0;
  double phase = 0.0;
};

/// Most platforms a terrain may have.
inline constexpr int kMaxPlatforms = 64;
/// Largest platform frequency [Hz] and amplitude [m].
inline constexpr double kMaxPlatformFrequency = 100.0;
inline constexpr double kMaxPlatformAmplitude = 1.0;
/// Thickness of the tilting plate [m].
inline constexpr double kTiltThickness = 0.5;

/// The default platforms: one under each sole of the shipped biped in its nominal stance
/// (soles 0.19 x 0.095 m centred at y = -0.1 and +0.1), 0.3 x 0.15 x 0.1 m each, still.
std::vector<PlatformConfig> defaultPlatforms();

/// Top of platform `p` relative to the terrain height at time t [m]: a sin(2 pi f t + phi).
double platformOffset(const PlatformConfig& p, double t);
/// Tilt angle theta(t) of TerrainType::Tilting [rad] (file comment).
double tiltAngleAt(double tilt_angle, double tilt_start, double tilt_duration, double t);

/// Most stairs a terrain may have (each is one ODE box).
inline constexpr int kMaxStairCount = 1000;
/// Largest |ramp_angle| [rad].
inline constexpr double kMaxRampAngle = 0.5;
/// Thickness of the ramp's incline box, normal to its top face [m].
inline constexpr double kRampThickness = 0.1;
/// Largest terrain coordinate or dimension [m] (heights, stair sizes, rough extent): a box of
/// 1e300 m makes ODE's collision arithmetic overflow.
inline constexpr double kMaxTerrainSize = 1e4;
/// Smallest rough-terrain cell [m].
inline constexpr double kMinRoughCell = 1e-3;

/// Terrain parameters; only the fields of the chosen type are used.
struct TerrainConfig {
  /// Kind of ground.
  TerrainType type = TerrainType::Plane;
  /// Height of the base plane (and of the slope at the world origin) [m].
  double height = 0.0;

  /// Slope: inclination angle from horizontal, |angle| < pi/2 [rad].
  double slope_angle = 0.0;
  /// Slope: heading of the uphill direction, measured from world +x about +z [rad].
  double slope_direction = 0.0;

  /// Stairs: x coordinate of the first riser [m].
  double stair_start = 0.5;
  /// Stairs: height of each step [m] (> 0).
  double stair_rise = 0.1;
  /// Stairs: depth of each step along x [m] (> 0).
  double stair_run = 0.3;
  /// Stairs: number of steps (>= 1); the top step extends `stair_landing` beyond the last riser.
  int stair_count = 3;  ///< 1..kMaxStairCount
  /// Stairs: depth of the top landing [m] (> 0).
  double stair_landing = 1.0;
  /// Stairs: width along y, centred on y = 0 [m] (> 0).
  double stair_width = 2.0;

  /// Ramp: x coordinate where the incline starts [m]; flat ground at `height` before it.
  double ramp_start = 0.375;
  /// Ramp: horizontal length of the incline along x [m] (> 0).
  double ramp_length = 2.0;
  /// Ramp: inclination from horizontal, |angle| <= kMaxRampAngle [rad]; positive rises along
  /// +x (up-ramp), negative descends (down-ramp). The default is 5 degrees.
  double ramp_angle = 0.0873;
  /// Ramp: width along y of the incline and the raised flat part, centred on y = 0 [m] (> 0).
  double ramp_width = 2.0;
  /// Ramp: length along x of the raised flat part [m] (> 0): an up-ramp's top landing beyond
  /// the incline, a down-ramp's start platform before ramp_start. The incline box's high end
  /// reaches kRampThickness |sin(ramp_angle)| (< 5 cm) under it; a shorter one leaves that end
  /// standing above the floor past the raised flat part.
  double ramp_landing = 3.0;

  /// Rough: side of each square cell [m] (> 0).
  double rough_cell = 0.2;
  /// Rough: side of the square rough patch centred on the origin [m] (> 0).
  double rough_extent = 4.0;
  /// Rough: the cell grid moved by (x, y) [m] (|.| <= 1e4; the patch moves with it). By
  /// default the cell edges lie on multiples of rough_cell when the cell count is even.
  Eigen::Vector2d rough_offset = Eigen::Vector2d::Zero();
  /// Rough: cell tops are uniform in [height, height + rough_amplitude] [m] (>= 0).
  double rough_amplitude = 0.02;
  /// Rough: seed of the cell heights (std::mt19937_64).
  std::uint64_t rough_seed = 1;
  /// Rough: half side r [m] (>= 0) of a flat start: every cell that overlaps the square
  /// |x|, |y| < r about the origin has its top at the mean height + rough_amplitude / 2, so that
  /// a robot placed at the origin stands level; 0: none. The other cells keep their heights
  /// (the seed's draws are unchanged).
  double rough_flat_start = 0.0;

  /// Platforms: the boxes (1..kMaxPlatforms), by default defaultPlatforms().
  std::vector<PlatformConfig> platforms = defaultPlatforms();

  /// Tilting: heading psi of the horizontal tilt axis, from world +x about +z [rad].
  double tilt_axis = 0.0;
  /// Tilting: final tilt angle, |angle| < pi/2 [rad] (right-handed about the axis).
  double tilt_angle = 0.0;
  /// Tilting: time the ramp starts [s] (>= 0) and its duration [s] (> 0).
  double tilt_start = 0.0;
  double tilt_duration = 1.0;
  /// Tilting: side of the square plate, centred on the axis point [m] (> 0).
  double tilt_extent = 20.0;
};

/// Name of a terrain type as written in scenario files ("plane", "slope", "stairs", "rough",
/// "ramp", "platforms", "tilting").
std::string terrainTypeName(TerrainType type);
/// Inverse of terrainTypeName(); throws walk::Error naming the valid names.
TerrainType terrainTypeFromName(const std::string& name);

/// Top height of the ramp, height + ramp_length tan(ramp_angle) [m].
double rampTopHeight(const TerrainConfig& config);

/// Throws walk::Error naming the field when a parameter of the chosen type is out of range.
void validate(const TerrainConfig& config);

}  // namespace walk::sim
