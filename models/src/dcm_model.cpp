#include "walk/models/dcm_model.hpp"

#include <cmath>

namespace walk {

DcmModel::DcmModel(const LipmConfig &config) : lipm_(config), omega_(lipm_.omega()) {}

DcmState DcmModel::evolve(const DcmState &initial, const Eigen::Vector2d &zmp, double t) const {
  const double grow = std::exp(omega_ * t);
  const double decay = 1.0 / grow;
  DcmState out;
  out.dcm = zmp + (initial.dcm - zmp) * grow;
  out.com = zmp + (initial.com - zmp) * decay + (initial.dcm - zmp) * (0.5 * (grow - decay));
  return out;
}

Eigen::Vector2d DcmModel::dcmAtStart(const Eigen::Vector2d &zmp, const Eigen::Vector2d &dcm_end,
                                     double t) const {
  return zmp + (dcm_end - zmp) * std::exp(-omega_ * t);
}

Eigen::Vector2d DcmModel::constantZmp(const Eigen::Vector2d &dcm_start,
                                      const Eigen::Vector2d &dcm_end, double t) const {
  const double grow = std::exp(omega_ * t);
  return (dcm_end - dcm_start * grow) / (1.0 - grow);
}

Eigen::Vector2d DcmModel::comStep(const Eigen::Vector2d &com, const Eigen::Vector2d &dcm_start,
                                  const Eigen::Vector2d &dcm_end, double dt) const {
  const double wdt = omega_ * dt;
  const double decay = std::exp(-wdt);
  // -expm1 keeps 1 - e^{-w dt} accurate for small steps.
  const double one_minus = -std::expm1(-wdt);
  const double ramp = 1.0 - one_minus / wdt;
  return decay * com + one_minus * dcm_start + ramp * (dcm_end - dcm_start);
}

}  // namespace walk
