// Bisection for the largest surviving value: on synthetic monotone survival predicates it
// brackets the threshold within the tolerance with at most 2 + ceil(log2((high - low) / tol))
// probes (and not much fewer), handles the ends (low fails, high survives), never probes
// outside [low, high], and the state machine and bisect() agree.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "walk/core/error.hpp"
#include "walk/runner/bisection.hpp"

namespace {

using walk::runner::Bisection;
using walk::runner::bisect;

TEST(Bisection, BracketsTheThresholdOfMonotonePredicates) {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 500; ++trial) {
    const double low = std::uniform_real_distribution<double>(-100, 100)(rng);
    const double high = low + std::uniform_real_distribution<double>(1, 1000)(rng);
    const double tol = (high - low) * std::pow(10.0, std::uniform_real_distribution<double>(-5, -0.5)(rng));
    const double threshold = std::uniform_real_distribution<double>(low, high)(rng);
    int calls = 0;
    const auto r = bisect(low, high, tol, [&](double v) {
      ++calls;
      EXPECT_GE(v, low);
      EXPECT_LE(v, high);
      return v <= threshold;
    });
    ASSERT_TRUE(r.largest_survived.has_value());
    ASSERT_TRUE(r.smallest_failed.has_value());
    EXPECT_LE(*r.largest_survived, threshold);
    EXPECT_GT(*r.smallest_failed, threshold);
    EXPECT_LE(*r.smallest_failed - *r.largest_survived, tol);
    EXPECT_EQ(calls, r.probes);
    // log2((high - low) / tol) + O(1): the bound, and no more than 3 below it.
    const double log_ratio = std::log2((high - low) / tol);
    EXPECT_LE(r.probes, Bisection::maxProbes(low, high, tol));
    EXPECT_LE(r.probes, 2 + std::ceil(log_ratio));
    EXPECT_GE(r.probes, log_ratio - 1);
  }
}

TEST(Bisection, EndsOfTheRange) {
  int calls = 0;
  const auto none = bisect(0, 600, 5, [&](double v) {
    ++calls;
    return v < -1;  // nothing survives
  });
  EXPECT_FALSE(none.largest_survived.has_value());
  ASSERT_TRUE(none.smallest_failed.has_value());
  EXPECT_EQ(*none.smallest_failed, 0.0);
  EXPECT_EQ(none.probes, 1);
  EXPECT_EQ(calls, 1);

  const auto all = bisect(0, 600, 5, [](double) { return true; });
  ASSERT_TRUE(all.largest_survived.has_value());
  EXPECT_EQ(*all.largest_survived, 600.0);
  EXPECT_FALSE(all.smallest_failed.has_value());
  EXPECT_EQ(all.probes, 2);
}

TEST(Bisection, StateMachineProbesLowThenHighThenMidpoints) {
  Bisection b(10, 50, 3);
  ASSERT_EQ(b.next(), 10.0);
  b.report(true);
  ASSERT_EQ(b.next(), 50.0);
  b.report(false);
  ASSERT_EQ(b.next(), 30.0);
  b.report(false);  // bracket [10, 30]
  ASSERT_EQ(b.next(), 20.0);
  b.report(true);  // [20, 30]
  ASSERT_EQ(b.next(), 25.0);
  b.report(true);  // [25, 30]
  ASSERT_EQ(b.next(), 27.5);
  b.report(false);  // [25, 27.5]: 2.5 <= 3
  EXPECT_TRUE(b.done());
  EXPECT_FALSE(b.next().has_value());
  EXPECT_EQ(b.largestSurvived(), 25.0);
  EXPECT_EQ(b.smallestFailed(), 27.5);
  EXPECT_EQ(b.probes(), 6);
  b.report(true);  // ignored once done
  EXPECT_EQ(b.probes(), 6);
}

TEST(Bisection, RejectsBadRanges) {
  EXPECT_THROW(Bisection(5, 5, 1), walk::Error);
  EXPECT_THROW(Bisection(6, 5, 1), walk::Error);
  EXPECT_THROW(Bisection(0, 5, 0), walk::Error);
  EXPECT_THROW(Bisection(0, 5, -1), walk::Error);
  EXPECT_THROW(Bisection(0, std::nan(""), 1), walk::Error);
  EXPECT_THROW(Bisection(0, INFINITY, 1), walk::Error);
}

}  // namespace
