#pragma once
/// \file
/// The joint layer of a position-controlled runner controller (`balance`, `walking`): what lies
/// between the stabilizer and the joint servos, configured by the same keys in both.
///
/// YAML (controller.config, all optional): `foot_admittance` (its gains, foot_admittance.hpp, and
/// `enabled`: unset means on for a ZMP-command stabilizer, off for a CoM-command one),
/// `max_com_offset` (the LIPM CoM target's largest distance from the estimated CoM per axis [m],
/// position_stabilizer.hpp), `servo: {kp, kd}` (the joint servo gains [N m/rad, N m s/rad]).

#include <optional>

#include "walk/runner/foot_admittance.hpp"

namespace walk {

class ConfigNode;

namespace runner {

struct PositionLayerConfig {
  FootAdmittanceConfig foot_admittance;
  std::optional<bool> foot_admittance_enabled;
  double max_com_offset = 0.02;
  double servo_kp = 3000.0;
  double servo_kd = 300.0;
};

/// Reads the keys above from a controller's config map (the other keys are the controller's).
void loadPositionLayer(const ConfigNode& node, PositionLayerConfig& config);

}  // namespace runner
}  // namespace walk
