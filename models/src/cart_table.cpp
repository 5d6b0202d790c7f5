#include "walk/models/cart_table.hpp"

#include <cmath>
#include <string>

#include "walk/core/error.hpp"

namespace walk {

CartTableModel::CartTableModel(const CartTableConfig& config) : config_(config) {
  requirePositive(config.com_height, "CartTableConfig.com_height");
  requirePositive(config.sample_period, "CartTableConfig.sample_period");
  requirePositive(config.gravity, "CartTableConfig.gravity");
  const double t = config.sample_period;
  // Exact discretisation of the triple integrator (input held constant over a sample).
  // clang-format off
  a_ << 1.0, t, t * t / 2.0,
        0.0, 1.0, t,
        0.0, 0.0, 1.0;
  // clang-format on
  b_ << t * t * t / 6.0, t * t / 2.0, t;
  c_ << 1.0, 0.0, -config.com_height / config.gravity;
}

double CartTableModel::naturalFrequency() const {
  return std::sqrt(config_.gravity / config_.com_height);
}

}  // namespace walk
