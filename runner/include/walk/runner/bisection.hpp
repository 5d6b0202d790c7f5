#pragma once
/// \file
/// Bisection for the largest value that survives, one probe at a time.
///
/// Survival is assumed monotone: if a value survives, every smaller one does. The search keeps
/// a bracket [lo, hi] with lo the largest value seen to survive and hi the smallest seen to fail:
///
///   probe low:   fails    -> done, nothing survives (largestSurvived() empty)
///   probe high:  survives -> done, everything up to high survives (smallestFailed() empty)
///   then probe (lo + hi) / 2 and move lo or hi there until hi - lo <= tolerance.
///
/// The number of probes is at most 2 + ceil(log2((high - low) / tolerance)) (maxProbes()).
/// The class is a state machine (next(), report()) so that a caller can run each probe as a
/// separate process and several searches side by side; bisect() drives it with a predicate.

#include <functional>
#include <optional>

namespace walk::runner {

class Bisection {
 public:
  /// Requires finite low < high and 0 < tolerance (walk::Error otherwise).
  Bisection(double low, double high, double tolerance);

  /// The value to probe next; std::nullopt once done().
  std::optional<double> next() const;
  /// The result of probing next(): true if it survived. Ignored once done().
  void report(bool survived);
  bool done() const { return done_; }

  /// The largest value that survived (the search's result), if any.
  std::optional<double> largestSurvived() const { return lo_; }
  /// The smallest value that failed, if any.
  std::optional<double> smallestFailed() const { return hi_; }
  /// Probes reported so far.
  int probes() const { return probes_; }

  /// 2 + ceil(log2((high - low) / tolerance)): the most probes a search can take.
  static int maxProbes(double low, double high, double tolerance);

 private:
  double low_, high_, tolerance_;
  std::optional<double> lo_, hi_;
  int probes_ = 0;
  bool done_ = false;
};

/// The result of bisect().
struct BisectionResult {
  std::optional<double> largest_survived;
  std::optional<double> smallest_failed;
  int probes = 0;
};

/// Runs a Bisection with `survives` as the probe.
BisectionResult bisect(double low, double high, double tolerance,
                       const std::function<bool(double)>& survives);

}  // namespace walk::runner
