#pragma once
/// \file
/// Built-in controllers: `passive` (zero torque) and `hold` (joint PD to the initial posture).

#include "walk/sim/controller.hpp"

namespace walk::sim {

/// Zero torque and zero gains on every joint: the robot moves under gravity and contacts only.
class PassiveController final : public Controller {
 public:
  std::string name() const override { return "passive"; }
  void reset(const ControllerContext& context, const SensorData& sensors) override;
  ControlStatus update(const SensorData& sensors, JointCommand& command) override;

 private:
  JointCommand command_;
};

/// Gains of the hold controller.
struct HoldConfig {
  /// Joint stiffness kp [N m/rad or N/m] (>= 0).
  double kp = 300.0;
  /// Joint damping kd [N m s/rad or N s/m] (>= 0).
  double kd = 10.0;
};

/// Reads `kp`, `kd` (both optional, >= 0).
void load(const ConfigNode& node, HoldConfig& config);

/// Holds the posture of the first sample: per joint the command
///   tau = kp (q_0 - q) + kd (0 - qd),
/// sent as references q_0, qd = 0 with gains kp, kd so that the actuators evaluate it at every
/// simulation step (implicitly with servo actuation).
class HoldController final : public Controller {
 public:
  explicit HoldController(const HoldConfig& config = {});
  std::string name() const override { return "hold"; }
  void reset(const ControllerContext& context, const SensorData& sensors) override;
  ControlStatus update(const SensorData& sensors, JointCommand& command) override;
  std::vector<std::string> referenceNames() const override { return {}; }

 private:
  HoldConfig config_;
  JointCommand command_;
};

}  // namespace walk::sim
