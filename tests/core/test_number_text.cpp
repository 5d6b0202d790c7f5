// walk::text::writeGeneral against the C library's printf("%.*g") (an independent, correctly
// rounded reference) byte for byte, on random bit patterns of every exponent, on robot-log-like
// values, on exact decimal ties and their neighbours, on carries and on special values.
#include <gtest/gtest.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <random>
#include <string>

#include <walk/core/text/number_text.hpp>

namespace {

std::string ours(double v, int digits) {
  char buf[walk::text::kNumberTextMax];
  char* end = walk::text::writeGeneral(buf, v, digits);
  return std::string(buf, end);
}

std::string printfG(double v, int digits) {
  char buf[64];
  const int n = std::snprintf(buf, sizeof(buf), "%.*g", digits, v);
  return std::string(buf, static_cast<std::size_t>(n));
}

// Counts mismatches (and reports the first few) so one failure does not flood the log.
class Checker {
 public:
  void check(double v, int digits) {
    const std::string a = ours(v, digits), b = printfG(v, digits);
    ++checked_;
    if (a == b) return;
    if (++mismatches_ <= 10) {
      ADD_FAILURE() << "digits " << digits << ", value bits 0x" << std::hex
                    << std::bit_cast<std::uint64_t>(v) << std::dec << ": ours '" << a
                    << "', printf '" << b << "'";
    }
  }
  long checked() const { return checked_; }

 private:
  long checked_ = 0;
  long mismatches_ = 0;
};

TEST(NumberText, MatchesPrintfOnRandomBitPatterns) {
  std::mt19937_64 rng(7);
  Checker c;
  for (int i = 0; i < 200000; ++i) {
    const double v = std::bit_cast<double>(rng());
    if (!std::isfinite(v)) continue;
    c.check(v, 1 + static_cast<int>(rng() % 17));
  }
  EXPECT_GT(c.checked(), 190000);
}

TEST(NumberText, MatchesPrintfOnLogLikeValues) {
  // Magnitudes 1e-12 .. 1e6 (positions, velocities, torques, forces, noise), every precision.
  std::mt19937_64 rng(11);
  std::normal_distribution<double> N(0.0, 1.0);
  std::uniform_real_distribution<double> E(-12.0, 6.0);
  Checker c;
  for (int i = 0; i < 100000; ++i) {
    const double v = N(rng) * std::pow(10.0, E(rng));
    for (int digits = 1; digits <= 17; ++digits) c.check(v, digits);
  }
  // Short decimals such as time stamps and set points: 0.001 k.
  for (int k = -5000; k <= 5000; ++k) {
    for (int digits : {1, 3, 6, 9, 12, 15}) c.check(0.001 * k, digits);
  }
}

TEST(NumberText, MatchesPrintfOnDecimalTiesAndNeighbours) {
  // Values whose decimal expansion is (almost) exactly halfway at the rounding digit: the
  // decimal strings d1...dP5 x 10^e, their nearest doubles and the doubles one and two ulps
  // either side; and binary values that are exact ties (k / 2^j).
  std::mt19937_64 rng(13);
  Checker c;
  for (int i = 0; i < 40000; ++i) {
    const int digits = 1 + static_cast<int>(rng() % 15);
    const std::uint64_t mantissa = rng() % 1000000000000000ULL;
    const int exponent = static_cast<int>(rng() % 40) - 20;
    std::string text = std::to_string(mantissa).substr(0, static_cast<std::size_t>(digits)) + "5e" +
                       std::to_string(exponent);
    double v = std::strtod(text.c_str(), nullptr);
    for (int s = 0; s < 2; ++s) v = std::nextafter(v, 0.0);
    for (int s = 0; s < 5; ++s) {
      c.check(v, digits);
      c.check(-v, digits);
      v = std::nextafter(v, std::numeric_limits<double>::infinity());
    }
  }
  for (int j = 1; j <= 12; ++j) {
    for (int k = 1; k < 4000; k += 2) {
      for (int digits = 1; digits <= 6; ++digits) c.check(std::ldexp(k, -j), digits);
    }
  }
}

TEST(NumberText, CarriesIntegersAndSpecialValues) {
  Checker c;
  for (double v : {9.5, 99.5, 9.9999999995, 0.00099999999995, 999999999.5, 9.999e-5, 0.0001,
                   0.00001, 1.0, 10.0, 100.0, 123456789.0, 1e15, 1e16, 1e17, 1e22, 1e23, 1e300,
                   1.7976931348623157e308, 2.2250738585072014e-308, 4.9e-324, 1e-310, 0.1, 0.3,
                   2.0 / 3.0}) {
    for (int digits = 1; digits <= 17; ++digits) {
      c.check(v, digits);
      c.check(-v, digits);
    }
  }
  for (double v : {0.0, -0.0, std::numeric_limits<double>::infinity(),
                   -std::numeric_limits<double>::infinity()}) {
    for (int digits : {1, 9, 17}) c.check(v, digits);
  }
  // NaN: printf's text is "nan" or "-nan"; ours must be one of those.
  const std::string nan = ours(std::numeric_limits<double>::quiet_NaN(), 9);
  EXPECT_TRUE(nan == "nan" || nan == "-nan") << nan;
}

TEST(NumberText, DigitsAreClampedToOneThroughSeventeen) {
  EXPECT_EQ(ours(0.123456, 0), printfG(0.123456, 1));
  EXPECT_EQ(ours(0.1, 40), printfG(0.1, 17));
}

TEST(NumberText, ShortestReadsBackExactly) {
  std::mt19937_64 rng(17);
  for (int i = 0; i < 100000; ++i) {
    const double v = std::bit_cast<double>(rng());
    if (!std::isfinite(v)) continue;
    char buf[walk::text::kNumberTextMax + 1];
    char* end = walk::text::writeShortest(buf, v);
    *end = '\0';
    ASSERT_EQ(std::strtod(buf, nullptr), v) << buf;
  }
}

}  // namespace
