#include "walk/runner/bisection.hpp"

#include <cmath>
#include <string>

#include "walk/core/error.hpp"

namespace walk::runner {

Bisection::Bisection(double low, double high, double tolerance)
    : low_(low), high_(high), tolerance_(tolerance) {
  if (!std::isfinite(low) || !std::isfinite(high) || !(low < high)) {
    throw Error("bisection: expected finite low < high, got " + std::to_string(low) + ", " +
                std::to_string(high));
  }
  if (!std::isfinite(tolerance) || !(tolerance > 0)) {
    throw Error("bisection: expected a positive tolerance, got " + std::to_string(tolerance));
  }
}

std::optional<double> Bisection::next() const {
  if (done_) return std::nullopt;
  if (probes_ == 0) return low_;
  if (probes_ == 1) return high_;
  return 0.5 * (*lo_ + *hi_);
}

void Bisection::report(bool survived) {
  const std::optional<double> value = next();
  if (!value) return;
  ++probes_;
  if (survived) {
    lo_ = *value;
  } else {
    hi_ = *value;
  }
  if (probes_ == 1 && !survived) done_ = true;        // low fails: nothing survives
  if (probes_ == 2 && survived) done_ = true;         // high survives
  if (lo_ && hi_ && *hi_ - *lo_ <= tolerance_) done_ = true;
}

int Bisection::maxProbes(double low, double high, double tolerance) {
  const double ratio = (high - low) / tolerance;
  return 2 + (ratio > 1 ? static_cast<int>(std::ceil(std::log2(ratio))) : 0);
}

BisectionResult bisect(double low, double high, double tolerance,
                       const std::function<bool(double)>& survives) {
  Bisection b(low, high, tolerance);
  while (const auto value = b.next()) b.report(survives(*value));
  return {b.largestSurvived(), b.smallestFailed(), b.probes()};
}

}  // namespace walk::runner
