#include "walk/models/lipm.hpp"

#include <cmath>
#include <string>

#include "walk/core/error.hpp"

namespace walk {

Lipm::Lipm(const LipmConfig &config) : config_(config) {
  requirePositive(config.com_height, "LipmConfig.com_height");
  requirePositive(config.gravity, "LipmConfig.gravity");
  omega_ = std::sqrt(config.gravity / config.com_height);
}

LipmState Lipm::evolve(const LipmState &initial, const Eigen::Vector2d &zmp, double t) const {
  const double c = std::cosh(omega_ * t);
  const double s = std::sinh(omega_ * t);
  const Eigen::Vector2d offset = initial.position - zmp;
  LipmState out;
  out.position = zmp + offset * c + initial.velocity * (s / omega_);
  out.velocity = offset * (omega_ * s) + initial.velocity * c;
  return out;
}

Eigen::Vector2d Lipm::orbitalEnergy(const LipmState &state, const Eigen::Vector2d &zmp) const {
  const Eigen::Vector2d offset = state.position - zmp;
  return 0.5 * state.velocity.cwiseProduct(state.velocity) -
         0.5 * omega_ * omega_ * offset.cwiseProduct(offset);
}

}  // namespace walk
