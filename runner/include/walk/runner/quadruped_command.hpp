#pragma once
/// \file
/// What a quadruped is told to do over time: a schedule of commands read from the scenario
/// (controller.config.commands), each holding from its time until the next one's.
///
/// \code
///   commands:
///     - {time: 0.0, gait: stand}
///     - {time: 0.5, gait: trot, velocity: [0.5, 0.0]}
///     - {time: 3.0, velocity: [0.0, 0.3], yaw_rate: 0.5}   # gait carried over: trot
///     - {time: 5.0, gait: stand, velocity: [0, 0], yaw_rate: 0}
/// \endcode
///
/// An entry's keys, all optional but `time`: velocity [vx, vy] (m/s, yaw frame: x forward,
/// y left), yaw_rate (rad/s), gait (a name of walk::namedGaitNames()), height (CoM height above
/// the ground, m; unset: the height at the start), rpy [roll, pitch, yaw] (body orientation
/// offset commanded to the balance controller, rad; yaw relative to the starting heading),
/// offset [x, y, z] (body position offset of the balance controller, m). A key an entry does
/// not give keeps the previous entry's value (the first entry's defaults: stand, at rest,
/// level). Times must start at 0 and increase strictly. Unknown keys are rejected.

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace walk {
class ConfigNode;
}

namespace walk::runner {

/// One command (see the file comment).
struct QuadrupedCommand {
  double time = 0.0;                                    ///< from when it holds [s]
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();   ///< [vx, vy], yaw frame [m/s]
  double yaw_rate = 0.0;                                ///< [rad/s]
  std::string gait = "stand";                           ///< gait name
  double height = -1.0;                                 ///< CoM height [m]; < 0: at the start
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();        ///< orientation offset [rad]
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();     ///< position offset [m]
};

/// The piecewise-constant schedule. at() allocates nothing and never throws.
class QuadrupedCommandSchedule {
 public:
  /// A schedule of one command: stand still from t = 0.
  QuadrupedCommandSchedule();
  /// Throws walk::Error when empty, when the first time is not 0, times do not increase
  /// strictly, a gait is unknown or a value is not finite.
  explicit QuadrupedCommandSchedule(std::vector<QuadrupedCommand> commands);

  /// The command holding at time t [s] (the first for t < 0).
  const QuadrupedCommand& at(double t) const;
  /// Index of the command holding at time t.
  std::size_t indexAt(double t) const;
  const std::vector<QuadrupedCommand>& commands() const { return commands_; }

 private:
  std::vector<QuadrupedCommand> commands_;
};

/// Strict loading of the list of entries (see the file comment), each inheriting the previous
/// entry's values; errors name the entry and key ("commands[2].gait").
void load(const ConfigNode& node, QuadrupedCommandSchedule& schedule);

}  // namespace walk::runner
