#pragma once
/// \file
/// How a walking robot under position control realises the desired ZMP of a ZMP-command
/// stabilizer (dcm_feedback, hip_strategy): the CoM target of the whole-body IK.
///
/// `admittance` (the default): Choi's CoM-ZMP admittance (zmp_admittance.hpp) about the
/// pattern, with the stabilizer's desired ZMP p_d in place of the pattern's ZMP,
///
///   xd_d = xd_ref - K_X (x_d - x_ref) + K_P (p - p_d),      x_d <- x_d + dt xd_d,
///
/// x_ref, xd_ref the pattern's CoM and velocity, p the measured ZMP; |x_d - x_ref| is limited to
/// max_com_offset per axis. The pattern's CoM motion is the feed-forward, and a ZMP ahead of
/// the measured one slows the CoM target, which moves the real ZMP forward.
/// Closed loop with the DCM feedback p_d = p_ref + (1 + k / w) (xi - xi_ref), on the LIPM with
/// an ideal position tracker (x = x_d, p = x - xdd / w^2, consistent reference), the CoM error
/// e = x - x_ref obeys
///
///   (K_P / w^2) edd + (1 + K_P (1 + k / w) / w) ed + (K_X + K_P k / w) e = 0,
///
/// stable for K_P > 0, K_X > 0, k >= 0: the DCM gain k adds K_P k / w to the stiffness of
/// Choi's loop and K_P k / w^2 to its damping (for the shipped biped's gains the decay is fastest
/// near k = 7.5, where the poles turn real; beyond it the slow pole returns towards zero).
///
/// `lipm`: the LIPM driven by the desired CMP from the estimated CoM (LipmComTarget,
/// position_stabilizer.hpp), bounded by the joint layer's max_com_offset. It does not walk the
/// shipped biped: the landing foot is not loaded in double support, and the DCM runs off.
///
/// YAML (controller.config.zmp_tracking, all optional): type (admittance | lipm), k_x, k_p
/// [1/s] (Choi's condition K_X > w > K_P > 0 is checked when built), max_com_offset [m].

#include <memory>
#include <string>

#include <Eigen/Core>

#include "walk/runner/position_stabilizer.hpp"
#include "walk/stabilizers/stabilizer.hpp"

namespace walk {

class ConfigNode;

namespace runner {

struct ZmpTrackingConfig {
  bool admittance = true;  ///< type: admittance (true) | lipm (false)
  double k_x = 8.0;        ///< K_X [1/s]
  double k_p = 1.5;        ///< K_P [1/s]
  double max_com_offset = 0.1;  ///< [m] (> 0)
};

/// Strict loading (every key optional).
void load(const ConfigNode& node, ZmpTrackingConfig& config);

class ZmpTracking {
 public:
  /// For a robot whose CoM is com_height above its soles; lipm_max_offset bounds the `lipm`
  /// target. Throws walk::Error prefixed with `key` for gains that break Choi's condition.
  ZmpTracking(const ZmpTrackingConfig& config, double lipm_max_offset, double com_height,
              double gravity, double control_period, const std::string& key);
  ZmpTracking(const ZmpTracking&) = delete;
  ZmpTracking& operator=(const ZmpTracking&) = delete;

  /// Starts at the estimated CoM c (x-y) at rest.
  void reset(const Eigen::Vector2d& c);
  /// One period: the CoM target (x-y; z = height) for the stabilizer input `input` (pattern
  /// reference, estimate, feet) and the stabilizer's output `output` (desired ZMP, CMP,
  /// measured ZMP). c, c_dot, omega: the estimated CoM, its velocity and w. Returns false,
  /// leaving com unchanged, when the admittance fails (non-finite input, no measured ZMP);
  /// `failure` then says why. Allocation-free, never throws.
  bool comTarget(const StabilizerInput& input, const StabilizerOutput& output,
                 const Eigen::Vector2d& c, const Eigen::Vector2d& c_dot, double omega,
                 double height, double dt, Eigen::Vector3d& com, StabilizerFailure& failure);

 private:
  std::unique_ptr<Stabilizer> admittance_;  ///< ZmpAdmittance, or null for lipm
  LipmComTarget lipm_;
  StabilizerInput input_;
  StabilizerOutput output_;
};

}  // namespace runner
}  // namespace walk
