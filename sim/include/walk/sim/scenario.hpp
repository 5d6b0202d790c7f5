#pragma once
/// \file
/// Scenario files: everything a walk-sim run is made of, loaded strictly from YAML.
///
/// \code{.yaml}
///   name: biped_stand_hold            # optional, names the run in the summary
///   duration: 3.0                     # required [s] (> 0)
///   seed: 1                           # optional, sensor noise (overridden by --seed)
///   robot:
///     urdf: models/robots/biped.urdf  # required; see "Robot files" below
///     base: floating                  # floating | fixed
///     posture: nominal                # optional named posture (joints and base height)
///     base_position: [0, 0, 0.93]     # optional [m]; default (0, 0, posture base height)
///     base_rpy: [0, 0, 0]             # optional [rad]
///     base_linear_velocity: [0, 0, 0] # optional [m/s], world
///     base_angular_velocity: [0, 0, 0]
///     joints: {r_knee: 0.8}           # optional: map by name (over the posture) or a full list
///     feet: [r_sole, l_sole]          # foot force/torque sensors (link names); their bodies
///                                     # (with the links fixed to them) are the feet
///     actuation: servo                # servo | torque
///     mass_scale: {pelvis: 1.2}       # optional model error: link -> factor in (0, 100] on
///                                     # its mass and rotational inertia, simulated robot only
///                                     # (the controller's URDF is unchanged)
///   world: {time_step: 0.001, gravity: [0, 0, -9.81], method: dantzig, iterations: 8,
///           sor: 1.3, warm_start: 0, joint_erp: 0.2, joint_cfm: 1e-10,
///           contact: {stiffness: 5e5, damping: 2e3, friction: 0.8, max_contacts: 4}}
///   terrain: {type: plane, height: 0}  # + slope_angle, slope_direction | stair_* | rough_*
///     # type: ramp (flat at `height` before ramp_start, an incline along +x, flat beyond;
///     #   terrain.hpp): ramp_start: 0.375 [m], ramp_length: 2.0 [m, > 0, horizontal],
///     #   ramp_angle: 0.0873 [rad, |.| <= 0.5; > 0 rises, < 0 descends], ramp_width: 2.0
///     #   [m, > 0, centred on y = 0], ramp_landing: 3.0 [m, > 0, the raised flat part: the top
///     #   landing of an up-ramp, the start platform of a down-ramp]
///     # type: platforms (kinematic boxes moving as z = amplitude sin(2 pi frequency t + phase),
///     #   tops at `height` for phase 0 or pi, floor at height - max lz; default: one 0.3 x 0.15
///     #   x 0.1 m platform under each sole of the nominal biped, at y = -0.1 and +0.1, still):
///     #   platforms: [{position: [0, -0.1], size: [0.3, 0.15, 0.1], amplitude: 0.002,
///     #                frequency: 2, phase: 0}, {position: [0, 0.1], ..., phase: 3.14159}]
///     #   (position [m] required; size [m] > 0; amplitude [m] in [0, 1]; frequency [Hz] in
///     #   [0, 100]; phase [rad]; 1..64 platforms)
///     # type: tilting (kinematic plate, the plane z = height turned about the horizontal axis
///     #   of heading tilt_axis through (0, 0, height) by a quintic ramp to tilt_angle):
///     #   tilt_axis: 0 [rad], tilt_angle: 0 [rad, |.| < pi/2], tilt_start: 0 [s],
///     #   tilt_duration: 1 [s, > 0], tilt_extent: 20 [m, side of the plate]
///   sensors: {imu: {link: imu, position: [0, 0, 0], rpy: [0, 0, 0], gyro_noise: 0,
///                   gyro_bias: 0, accel_noise: 0, accel_bias: 0}}
///   controller: {type: hold, rate: 1000, config: {kp: 300, kd: 10}}
///   log: {rate: 1000, digits: 9,  # digits: significant digits of the CSV numbers, 0 = exact
///         links: false}       # true: every link's world pose (csv_log.hpp), or a list of
///                             # link names; false or []: none
///   fall: {height_ratio: 0.5, tilt: 1.0, stop: true,
///          non_foot_contact: true}   # a body other than the feet touching the ground falls
///   scoring: {settle_tolerance: 0.005}  # [m] CoM settled after a push (RunResult)
///   divergence: {max_position: 1000, max_velocity: 100, max_angular_velocity: 1000}
///   disturbances:
///     - {type: push, link: pelvis, point: [0, 0, 0], direction: [1, 0, 0], magnitude: 60,
///        start: 1.0, duration: 0.1}
/// \endcode
///
/// Robot files: an absolute `robot.urdf` is used as given. A relative one is looked for, in
/// this order, (1) beside the scenario file, (2) in $WALK_DATA_DIR, (3) in the data of this walk:
/// the source tree for the build tree's programs, <prefix>/share/walk for an installed walk
/// (walk/core/data_path.hpp). The first file found is used (Scenario::setup.robot.urdf, its
/// origin in Scenario::robot_found_in; both in the run summary); none found is an error listing
/// every place looked at.
///
/// Every key is checked: unknown keys, missing required keys, wrong types and out-of-range
/// values throw walk::Error naming the file, line and key path (e.g. "robot.urdf").

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "walk/core/config/config_file.hpp"
#include "walk/sim/controller.hpp"
#include "walk/sim/simulation.hpp"

namespace walk::sim {

/// A named posture of a robot: joint positions and the base height that puts it on z = 0.
struct Posture {
  Eigen::VectorXd q;         ///< joint positions (n x 1) [rad or m]
  double base_height = 0.0;  ///< base link origin height above the ground [m]
};

/// Finds a posture by name ("nominal") for the URDF at the given absolute path; returns
/// std::nullopt when it does not know it. Programs supply one (walk-sim uses walk::models).
using PostureResolver =
    std::function<std::optional<Posture>(const std::string& name, const std::string& urdf)>;

/// A loaded scenario: the run setup and its controller, ready for Simulation.
struct Scenario {
  std::string path;              ///< scenario file
  std::string name;              ///< scenario name (file stem if not given)
  SimulationSetup setup;         ///< world, robot, sensors, disturbances, run settings, seed
  /// Where the robot file setup.robot.urdf was found: "absolute path", "scenario folder",
  /// "WALK_DATA_DIR", "source tree" or "installed data" (see "Robot files" above).
  std::string robot_found_in;
  std::string controller_type;   ///< controller.type
  std::unique_ptr<Controller> controller;  ///< built from controller.config
  std::optional<ConfigNode> controller_config;  ///< controller.config as given (if any)
  std::string source_yaml;       ///< the document as read, with overrides applied
};

/// Loads a scenario file strictly. `overrides` ("key.path=value") are applied first;
/// controllers are built from `registry`; `postures` resolves robot.posture.
Scenario loadScenario(const std::string& path, const ControllerRegistry& registry,
                      const PostureResolver& postures = {},
                      const std::vector<std::string>& overrides = {});

/// Scenario text (not a file) for tests; `source` names it in errors and relative robot paths
/// are resolved against `directory`.
Scenario parseScenario(const std::string& yaml, const std::string& source,
                       const std::string& directory, const ControllerRegistry& registry,
                       const PostureResolver& postures = {},
                       const std::vector<std::string>& overrides = {});

/// The scenario actually used (every default filled in, resolved paths and joints) as YAML.
std::string dumpScenario(const Scenario& scenario);

}  // namespace walk::sim
