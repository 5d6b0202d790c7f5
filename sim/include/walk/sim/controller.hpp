#pragma once
/// \file
/// The controller interface of walk::sim and the registry that builds controllers by name.
///
/// A controller is called at the control rate with the SensorData of that tick and fills a
/// JointCommand (held by the actuators until the next tick; the servo part of the command
/// is evaluated at every simulation step, see robot.hpp):
///
///   reset(context, sensors)   once before the run (may allocate, may throw walk::Error)
///   update(sensors, command)  every control tick; allocates nothing, never throws
///
/// A controller may publish reference signals (e.g. a ZMP or CoM reference); the log writes
/// them as columns ref_<name>.

#include <Eigen/Core>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "walk/core/config/config_node.hpp"
#include "walk/sim/robot.hpp"
#include "walk/sim/sensors.hpp"

namespace walk::sim {

/// What update() reports.
enum class ControlStatus {
  Ok,      ///< command valid
  Failed,  ///< the controller cannot continue (the run stops with its message)
};

/// What a controller may know of the robot it drives: its description, copied out of the
/// simulated robot before the run. It is a value, not the live Robot, so no controller can reach
/// the simulator's state (base pose, CoM: ground truth) through it.
struct RobotDescription {
  std::string name;                     ///< robot name from the URDF
  std::string base_link;                ///< base link name
  BaseType base = BaseType::Floating;   ///< floating or fixed base
  std::vector<std::string> joint_names; ///< actuated joints, in SensorData::q order (n)
  Eigen::VectorXd lower_limits;         ///< joint lower limits (n) [rad or m]
  Eigen::VectorXd upper_limits;         ///< joint upper limits (n) [rad or m]
  Eigen::VectorXd effort_limits;        ///< joint effort limits (n) [N m or N]
  std::vector<std::string> feet;        ///< foot links, in SensorData::feet order
  double total_mass = 0.0;              ///< from the URDF (robot.mass_scale not applied) [kg]
};

/// What a controller knows about the robot and the loop before the run.
struct ControllerContext {
  RobotDescription robot;        ///< joint names, limits, feet, mass (no state)
  double control_period = 1e-3;  ///< time between update() calls [s]
  double time_step = 1e-3;       ///< simulation step [s]
  std::string urdf;              ///< path of the robot's URDF (for a walk::RobotModel)
};

/// Interface of every controller run by walk::sim.
class Controller {
 public:
  virtual ~Controller() = default;
  /// Name as used in scenario files.
  virtual std::string name() const = 0;
  /// Prepares a run; `sensors` is the first sample. May allocate and throw walk::Error.
  virtual void reset(const ControllerContext& context, const SensorData& sensors) = 0;
  /// Computes the command for this tick. No allocation, no exception.
  virtual ControlStatus update(const SensorData& sensors, JointCommand& command) = 0;
  /// Names of the reference signals (fixed after reset()).
  virtual std::vector<std::string> referenceNames() const { return {}; }
  /// Values of the reference signals after the last update() (same order as the names).
  virtual const Eigen::VectorXd& references() const;
  /// Why update() failed (after ControlStatus::Failed).
  virtual std::string failureMessage() const { return "controller failed"; }
};

/// Builds a controller from its configuration map (the scenario's controller.config; may be
/// a Null node when absent). The factory reads every key it knows; unread keys are rejected.
using ControllerFactory = std::function<std::unique_ptr<Controller>(const ConfigNode& config)>;

/// Controllers by name. withBuiltins() knows `passive` and `hold`; programs add their own.
class ControllerRegistry {
 public:
  /// A registry with the built-in controllers.
  static ControllerRegistry withBuiltins();
  /// Adds (or replaces) a controller type.
  void add(const std::string& name, ControllerFactory factory);
  /// Builds controller `name` from `config`; walk::Error naming the known types when unknown.
  std::unique_ptr<Controller> create(const std::string& name, const ConfigNode& config) const;
  bool has(const std::string& name) const { return factories_.count(name) > 0; }
  /// Known names, sorted.
  std::vector<std::string> names() const;

 private:
  std::map<std::string, ControllerFactory> factories_;
};

}  // namespace walk::sim
