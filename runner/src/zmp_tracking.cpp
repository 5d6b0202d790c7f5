#include "walk/runner/zmp_tracking.hpp"

#include "walk/core/config/config_node.hpp"
#include "walk/stabilizers/zmp_admittance.hpp"

namespace walk::runner {

void load(const ConfigNode& node, ZmpTrackingConfig& config) {
  if (node.isNull()) return;
  if (node.has("type")) config.admittance = node.choice("type", {"admittance", "lipm"}) == "admittance";
  node.optional("k_x", config.k_x, NumberCheck::between(1e-6, 1e3));
  node.optional("k_p", config.k_p, NumberCheck::between(1e-6, 1e3));
  node.optional("max_com_offset", config.max_com_offset, NumberCheck::between(1e-6, 1.0));
}

ZmpTracking::ZmpTracking(const ZmpTrackingConfig& config, double lipm_max_offset,
                         double com_height, double gravity, double control_period,
                         const std::string& key)
    : lipm_(lipm_max_offset) {
  if (!config.admittance) return;
  ZmpAdmittanceConfig c;
  c.k_x = config.k_x;
  c.k_p = config.k_p;
  c.max_com_offset = config.max_com_offset;
  admittance_ = makeZmpAdmittance(c, com_height, gravity, control_period, key);
}

void ZmpTracking::reset(const Eigen::Vector2d& c) {
  lipm_.reset(c, Eigen::Vector2d::Zero());
  if (admittance_) admittance_->reset();
}

bool ZmpTracking::comTarget(const StabilizerInput& input, const StabilizerOutput& output,
                            const Eigen::Vector2d& c, const Eigen::Vector2d& c_dot, double omega,
                            double height, double dt, Eigen::Vector3d& com,
                            StabilizerFailure& failure) {
  if (!admittance_) {
    com = lipm_.comTarget(StabilizerCommand::Zmp, output, c, c_dot, omega, height, dt);
    return true;
  }
  input_ = input;
  input_.reference.zmp = output.zmp;
  if (admittance_->update(input_, output_) != StabilizerStatus::Ok) {
    failure = output_.failure;
    return false;
  }
  com = Eigen::Vector3d(output_.com_position.x(), output_.com_position.y(), height);
  return true;
}

}  // namespace walk::runner
