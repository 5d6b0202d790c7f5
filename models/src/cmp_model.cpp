#include "walk/models/cmp_model.hpp"

#include <cmath>
#include <string>

#include "walk/core/error.hpp"

namespace walk {

CmpModel::CmpModel(const CmpModelConfig &config) : config_(config) {
  requirePositive(config.mass, "CmpModelConfig.mass");
  requirePositive(config.gravity, "CmpModelConfig.gravity");
}

Eigen::Vector2d CmpModel::acceleration(const Eigen::Vector2d &com, double height,
                                       double vertical_acceleration, const Eigen::Vector2d &zmp,
                                       const Eigen::Vector2d &hip_torque) const {
  return (config_.gravity + vertical_acceleration) / height * (com - zmp) +
         hip_torque / (config_.mass * height);
}

}  // namespace walk
