#pragma once
/// \file
/// Hip strategy: DCM feedback whose correction continues beyond the support polygon with
/// centroidal angular momentum, by tilting the trunk (seed 001, "effect of an additional hip
/// torque"; Stephens, "Humanoid push recovery", Humanoids 2007).
///
/// With angular momentum L about the CoM, the horizontal LIPM becomes (world x-y, w^2 = g / z_c)
///   c_dd_x = w^2 (c_x - p_x) - L_dot_y / (M z_c),   c_dd_y = w^2 (c_y - p_y) + L_dot_x / (M z_c),
/// i.e. the CoM accelerates away from the centroidal moment pivot
///   cmp = p + (L_dot_y, -L_dot_x) / (M g).
/// The DCM feedback law (dcm_feedback.hpp) gives the ZMP p_u it wants; the ZMP can only be
/// p_d = clamp(p_u) (the support polygon). The rest, r = p_u - p_d, is asked of the trunk:
///   L_dot_d = M g (-r_y, r_x)      (so that cmp = p_u),
/// realised by the trunk's tilt (roll phi about x, pitch theta about y) as a rotating body of
/// inertia I_x, I_y about the CoM, with a spring-damper that brings it back upright:
///   phi_dd   = L_dot_d,x / I_x - k_r phi - d_r phi_d,
///   theta_dd = L_dot_d,y / I_y - k_r theta - d_r theta_d,
/// integrated (semi-implicit Euler) at the control period with |tilt| <= max_tilt (a trunk
/// that would pass the limit stops there: rate and acceleration zero while the acceleration
/// points further out). The output cmp is the pivot this trunk motion actually produces,
/// p_d + (I_y theta_dd, -I_x phi_dd) / (M g), which equals p_u while the tilt is free and the
/// spring is slack, and is p_d plus the spring's reaction when the trunk returns upright.
/// Inside the polygon (r = 0) the law is dcm_feedback plus the return of the trunk.
///
/// Bound (LIPM): the ZMP range d alone recovers a CoM velocity jump of at most d w; the trunk
/// adds the CMP excursion for as long as it can tilt, so the hip strategy can pass the
/// capturability bound M w d of the ankle strategies.

#include "walk/stabilizers/dcm_feedback.hpp"
#include "walk/stabilizers/stabilizer.hpp"

namespace walk {

class ConfigNode;

struct HipStrategyConfig {
  /// The DCM feedback part (com_height, gravity, control_period, k_p, k_i, integral_limit).
  DcmFeedbackConfig dcm;
  /// Robot mass M [kg], > 0.
  double mass = 40.0;
  /// Trunk rotational inertia about the CoM, about world x (roll) and y (pitch) [kg m^2], > 0.
  Eigen::Vector2d trunk_inertia = Eigen::Vector2d(3.0, 3.0);
  /// Return stiffness k_r [1/s^2] and damping d_r [1/s] of the trunk tilt, >= 0.
  double return_stiffness = 6.0;
  double return_damping = 5.0;
  /// Largest trunk tilt per axis [rad], > 0.
  double max_tilt = 0.4;
};

/// Strict YAML loading: the DcmFeedbackConfig keys plus mass, trunk_inertia, return_stiffness,
/// return_damping, max_tilt (all required).
void load(const ConfigNode& node, HipStrategyConfig& config);

class HipStrategy final : public Stabilizer {
 public:
  /// Throws walk::Error naming the field on a bad config.
  explicit HipStrategy(const HipStrategyConfig& config = {});
  void configure(const HipStrategyConfig& config);
  const HipStrategyConfig& config() const { return config_; }
  /// Trunk tilt (roll, pitch) [rad] and its rate [rad/s].
  const Eigen::Vector2d& tilt() const { return tilt_; }
  const Eigen::Vector2d& tiltRate() const { return rate_; }

  const char* name() const override { return "hip_strategy"; }
  StabilizerCommand command() const override { return StabilizerCommand::Zmp; }
  double controlPeriod() const override { return config_.dcm.control_period; }
  std::unique_ptr<Stabilizer> clone() const override {
    return std::make_unique<HipStrategy>(*this);
  }
  void reset() override;
  /// As DcmFeedback::update, plus cmp and trunk_tilt (has_trunk_tilt true).
  StabilizerStatus update(const StabilizerInput& input, StabilizerOutput& output) override;

 private:
  HipStrategyConfig config_;
  DcmFeedback dcm_;
  Eigen::Vector2d tilt_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d rate_ = Eigen::Vector2d::Zero();
};

}  // namespace walk
