#pragma once
/// \file
/// Foot admittance of a position-controlled biped (Kajita et al., "Biped walking stabilization
/// based on linear inverted pendulum tracking", IROS 2010; seed 001): realises a desired ZMP
/// through the feet rather than through the CoM alone.
///
/// Distribution (`distribution: qp`, the default): the contact-force QP
/// (contact_force_distribution.hpp, passivity weights) over the soles in contact, each a
/// rectangle of vertex forces in friction pyramids, for the net wrench [0, 0, F_z; 0, 0, 0]
/// about p_d on the ground (the measured total normal force F_z, no moment about p_d: the ZMP
/// at p_d); each foot's desired normal force and CoP are those of its share. When the QP fails,
/// or with `distribution: projection`: with the sole centres r_R, r_L of two feet in contact,
/// p_d is projected onto the segment r_R r_L,
///   alpha = clamp((p_d - r_R) . (r_L - r_R) / |r_L - r_R|^2, 0, 1),
/// the left foot carries alpha F_z and the right 1 - alpha, and each foot's desired CoP is its
/// sole centre moved by p_d - (r_R + alpha (r_L - r_R)), clamped to its sole. With one foot in
/// contact, it carries F_z and its desired CoP is p_d clamped to its sole.
///
/// Ankle admittance, per foot in contact, on the CoP c (sole frame x, y) measured from the
/// filtered wrench:
///   d(theta_y)/dt =  K_c (c_x,d - c_x) - theta_y / T,   d(theta_x)/dt = -K_c (c_y,d - c_y) - theta_x / T,
/// a rotation of the sole target about its own axes (toe down moves the CoP forward);
/// foot force difference control on dF = F_L - F_R (measured normal forces, desired from the
/// distribution):
///   d(dz)/dt = -K_f (dF_d - dF) - dz / T,   left sole target +dz/2, right -dz/2.
/// The offsets leak back to zero with time constant T and are limited to +-max_rotation and
/// +-max_height. Feet out of contact leak back only. Allocation-free, never throws.

#include <array>
#include <memory>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "walk/core/contact/surface_contact.hpp"
#include "walk/core/wrench/contact_force_distribution.hpp"
#include "walk/stabilizers/stabilizer.hpp"

namespace walk {

class ConfigNode;

namespace runner {

struct FootAdmittanceConfig {
  double cop_gain = 4.0;         ///< K_c [rad/(s m)] (>= 0)
  double force_gain = 1e-4;      ///< K_f [m/(s N)] (>= 0)
  double leak_time = 1.0;        ///< T [s] (> 0)
  double max_rotation = 0.1;     ///< [rad] (> 0)
  double max_height = 0.02;      ///< [m] (> 0)
  /// How the desired ZMP is shared between the feet (key distribution: qp | projection).
  bool qp_distribution = true;
  /// Friction coefficient of the soles in the distribution QP (key friction, > 0).
  double friction = 0.7;
};

/// Strict loading, every key optional.
void load(const ConfigNode& node, FootAdmittanceConfig& config);

class FootAdmittance {
 public:
  explicit FootAdmittance(const FootAdmittanceConfig& config = {});
  FootAdmittance(const FootAdmittance&) = delete;
  FootAdmittance& operator=(const FootAdmittance&) = delete;
  void reset();
  /// One period dt: updates the offsets from the desired ZMP p_d and the feet (wrenches in
  /// world axes about the sole origins `soles`, world). sole_size (length, width) per foot.
  void update(const Eigen::Vector2d& zmp, const std::array<StabilizerFoot, kStabilizerMaxFeet>& feet,
              const std::array<Eigen::Isometry3d, kStabilizerMaxFeet>& soles,
              const std::array<Eigen::Vector2d, kStabilizerMaxFeet>& sole_size, int foot_count,
              double dt);
  /// Applies the offsets of foot i to its sole target (world).
  Eigen::Isometry3d apply(int foot, const Eigen::Isometry3d& target) const;
  /// Desired normal force of foot i [N] after the last update.
  double desiredForce(int foot) const { return force_d_[static_cast<std::size_t>(foot)]; }
  /// Desired CoP of foot i in its sole frame (x, y) [m] after the last update.
  const Eigen::Vector2d& desiredCop(int foot) const { return cop_d_[static_cast<std::size_t>(foot)]; }

 private:
  FootAdmittanceConfig config_;
  std::array<Eigen::Vector2d, kStabilizerMaxFeet> rotation_{};  ///< (theta_x, theta_y) per foot
  std::array<Eigen::Vector2d, kStabilizerMaxFeet> cop_d_{};
  double height_ = 0.0;  ///< dz (two feet)
  // Distribution QP over the soles (4 vertices each).
  bool distributeByQp(const Eigen::Vector2d& zmp, double total,
                      const std::array<StabilizerFoot, kStabilizerMaxFeet>& feet,
                      const std::array<Eigen::Isometry3d, kStabilizerMaxFeet>& soles,
                      const std::array<Eigen::Vector2d, kStabilizerMaxFeet>& sole_size,
                      int foot_count, double ground);
  std::unique_ptr<ContactForceDistribution> qp_;
  std::array<SurfaceContact, kStabilizerMaxFeet> surfaces_{};
  std::array<bool, kStabilizerMaxFeet> active_{};
  ContactForces forces_;
  std::array<double, kStabilizerMaxFeet> force_d_{};  ///< desired normal force per foot [N]
};

}  // namespace runner
}  // namespace walk
