#pragma once
/// \file
/// What a number read from a configuration must satisfy: finiteness and bounds.

#include <limits>
#include <string>

namespace walk {

/// Acceptance rule for a number read from a configuration file (scalars, and every element of
/// a list such as an Eigen vector).
///
/// The default accepts every finite number and rejects .nan and +-.inf. Bounds apply to the
/// value itself, so `NumberCheck::positive().orInfinity()` accepts (0, +inf] but not -inf.
/// Integers are checked against the same bounds.
struct NumberCheck {
  /// Accept .nan (never compared with the bounds).
  bool allow_nan = false;
  /// Accept +.inf and -.inf (still subject to the bounds).
  bool allow_infinity = false;
  /// Lower bound of the accepted values.
  double lower = -std::numeric_limits<double>::infinity();
  /// If true the lower bound itself is rejected (value > lower), else value >= lower.
  bool lower_strict = false;
  /// Upper bound of the accepted values.
  double upper = std::numeric_limits<double>::infinity();
  /// If true the upper bound itself is rejected (value < upper), else value <= upper.
  bool upper_strict = false;

  /// Every finite number (the default).
  static NumberCheck finite() { return {}; }
  /// value > 0.
  static NumberCheck positive() { return greaterThan(0.0); }
  /// value >= 0.
  static NumberCheck nonNegative() { return atLeast(0.0); }
  /// value >= bound.
  static NumberCheck atLeast(double bound) {
    NumberCheck c;
    c.lower = bound;
    return c;
  }
  /// value > bound.
  static NumberCheck greaterThan(double bound) {
    NumberCheck c;
    c.lower = bound;
    c.lower_strict = true;
    return c;
  }
  /// value <= bound.
  static NumberCheck atMost(double bound) {
    NumberCheck c;
    c.upper = bound;
    return c;
  }
  /// lo <= value <= hi.
  static NumberCheck between(double lo, double hi) {
    NumberCheck c;
    c.lower = lo;
    c.upper = hi;
    return c;
  }
  /// The same rule, also accepting +-.inf where the bounds allow it (e.g. an unbounded f_max).
  NumberCheck orInfinity() const {
    NumberCheck c = *this;
    c.allow_infinity = true;
    return c;
  }
  /// The same rule, also accepting .nan.
  NumberCheck orNaN() const {
    NumberCheck c = *this;
    c.allow_nan = true;
    return c;
  }

  /// True if the value satisfies the rule.
  bool accepts(double value) const;
  /// What the rule expects, in words: "a finite number > 0", "a number >= 0 or .inf".
  std::string describe(const std::string& noun = "number") const;
};

}  // namespace walk
