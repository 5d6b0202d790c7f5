#include "walk/runner/position_stabilizer.hpp"

#include "walk/core/config/config_node.hpp"
#include "walk/core/error.hpp"
#include "walk/core/robot/kinematics.hpp"

namespace walk::runner {

void load(const ConfigNode& s, PositionStabilizerConfig& config) {
  config.type = s.choice("type", {"zmp_admittance", "dcm_feedback", "hip_strategy"});
  const auto dcm_gains = [&](DcmFeedbackConfig& c) {
    s.optional("k_p", c.k_p, NumberCheck::between(1e-6, 1e3));
    s.optional("k_i", c.k_i, NumberCheck::between(0.0, 1e3));
    s.optional("integral_limit", c.integral_limit, NumberCheck::between(0.0, 10.0));
  };
  if (config.type == "zmp_admittance") {
    s.optional("k_x", config.zmp_admittance.k_x);
    s.optional("k_p", config.zmp_admittance.k_p);
    s.optional("max_com_offset", config.zmp_admittance.max_com_offset,
               NumberCheck::between(1e-6, 1.0));
  } else if (config.type == "dcm_feedback") {
    dcm_gains(config.dcm_feedback);
  } else {
    HipStrategyConfig& h = config.hip_strategy;
    dcm_gains(h.dcm);
    s.optional("return_stiffness", h.return_stiffness, NumberCheck::between(0.0, 1e4));
    s.optional("return_damping", h.return_damping, NumberCheck::between(0.0, 1e4));
    s.optional("max_tilt", h.max_tilt, NumberCheck::between(1e-3, 1.4));
  }
}

namespace {

Eigen::Vector2d trunkInertia(const RobotModel& model, const Eigen::VectorXd& q,
                             const Eigen::Isometry3d& base) {
  RobotData data(model);
  forwardKinematics(model, data, base, q);
  const Eigen::Vector3d c = centerOfMass(model, data);
  const Body& trunk = model.bodies().front();
  const Eigen::Matrix3d R = data.body_pose.front().linear();
  const Eigen::Matrix3d inertia = R * trunk.inertia * R.transpose();
  const Eigen::Vector3d d = data.body_com.front() - c;
  return Eigen::Vector2d(inertia(0, 0) + trunk.mass * (d.y() * d.y() + d.z() * d.z()),
                         inertia(1, 1) + trunk.mass * (d.x() * d.x() + d.z() * d.z()));
}

}  // namespace

std::unique_ptr<ZmpAdmittance> makeZmpAdmittance(ZmpAdmittanceConfig config, double com_height,
                                                 double gravity, double control_period,
                                                 const std::string& key) {
  config.com_height = com_height;
  config.gravity = gravity;
  config.control_period = control_period;
  try {
    return std::make_unique<ZmpAdmittance>(config);
  } catch (const Error& e) {
    throw Error(key + ": " + e.what());
  }
}

std::unique_ptr<Stabilizer> makePositionStabilizer(const PositionStabilizerConfig& config,
                                                   const RobotModel& model,
                                                   const Eigen::VectorXd& q,
                                                   const Eigen::Isometry3d& base,
                                                   double com_height, double gravity,
                                                   double control_period, const std::string& key) {
  if (config.type == "zmp_admittance") {
    return makeZmpAdmittance(config.zmp_admittance, com_height, gravity, control_period, key);
  }
  try {
    if (config.type == "dcm_feedback") {
      DcmFeedbackConfig c = config.dcm_feedback;
      c.com_height = com_height;
      c.gravity = gravity;
      c.control_period = control_period;
      return std::make_unique<DcmFeedback>(c);
    }
    HipStrategyConfig c = config.hip_strategy;
    c.dcm.com_height = com_height;
    c.dcm.gravity = gravity;
    c.dcm.control_period = control_period;
    c.mass = model.totalMass();
    c.trunk_inertia = trunkInertia(model, q, base);
    return std::make_unique<HipStrategy>(c);
  } catch (const Error& e) {
    throw Error(key + ": " + e.what());
  }
}

Eigen::Vector3d LipmComTarget::comTarget(StabilizerCommand command, const StabilizerOutput& output,
                                         const Eigen::Vector2d& c, const Eigen::Vector2d& c_dot,
                                         double omega, double height, double dt) {
  if (command != StabilizerCommand::Zmp) return output.com_position;
  const Eigen::Vector2d& xy = update(c, c_dot, output.cmp, omega, Eigen::Vector2d::Zero(), dt);
  return Eigen::Vector3d(xy.x(), xy.y(), height);
}

const Eigen::Vector2d& LipmComTarget::update(const Eigen::Vector2d& c, const Eigen::Vector2d& c_dot,
                                             const Eigen::Vector2d& cmp, double omega,
                                             const Eigen::Vector2d& reference_acceleration,
                                             double dt) {
  velocity_ += dt * (omega * omega * (c - cmp) + reference_acceleration);
  position_ += dt * velocity_;
  const Eigen::Vector2d offset = position_ - c;
  const Eigen::Vector2d limited = offset.cwiseMax(-max_offset_).cwiseMin(max_offset_);
  if (limited != offset) {
    position_ = c + limited;
    velocity_ = c_dot;
  }
  return position_;
}

}  // namespace walk::runner
