#include "walk/runner/position_layer.hpp"

#include "walk/core/config/config_node.hpp"

namespace walk::runner {

void loadPositionLayer(const ConfigNode& node, PositionLayerConfig& config) {
  if (const auto f = node.optionalChild("foot_admittance")) {
    if (f->has("enabled")) {
      bool enabled = true;
      f->required("enabled", enabled);
      config.foot_admittance_enabled = enabled;
    }
    load(*f, config.foot_admittance);
  }
  node.optional("max_com_offset", config.max_com_offset, NumberCheck::between(1e-6, 1.0));
  if (const auto s = node.optionalChild("servo")) {
    s->optional("kp", config.servo_kp, NumberCheck::between(0.0, 1e7));
    s->optional("kd", config.servo_kd, NumberCheck::between(0.0, 1e6));
  }
}

}  // namespace walk::runner
