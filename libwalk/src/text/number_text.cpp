#include "walk/core/text/number_text.hpp"

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace walk::text {

namespace {

// 10^k for 0 <= k <= 22: every one is exactly representable as a double.
constexpr double kExactPow10[23] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                    1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                    1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
constexpr std::uint64_t kPow10Int[17] = {1ULL,
                                         10ULL,
                                         100ULL,
                                         1000ULL,
                                         10000ULL,
                                         100000ULL,
                                         1000000ULL,
                                         10000000ULL,
                                         100000000ULL,
                                         1000000000ULL,
                                         10000000000ULL,
                                         100000000000ULL,
                                         1000000000000ULL,
                                         10000000000000ULL,
                                         100000000000000ULL,
                                         1000000000000000ULL,
                                         10000000000000000ULL};

constexpr char kDigitPairs[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

char* fallback(char* out, double v, int digits) {
  return std::to_chars(out, out + kNumberTextMax, v, std::chars_format::general, digits).ptr;
}

// 10^-k for 1 <= k <= 22, correctly rounded (relative error at most 2^-53).
constexpr double kInversePow10[23] = {1e-0,  1e-1,  1e-2,  1e-3,  1e-4,  1e-5,  1e-6,  1e-7,
                                      1e-8,  1e-9,  1e-10, 1e-11, 1e-12, 1e-13, 1e-14, 1e-15,
                                      1e-16, 1e-17, 1e-18, 1e-19, 1e-20, 1e-21, 1e-22};

constexpr double kTwo52 = 4503599627370496.0;

// N = round_half_even(a 10^k) for a > 0, |k| <= 22, decided on the exact value of the product
// (or quotient): p = fl(a 10^k) and the sign of its rounding error, which the fma gives exactly
// (a s - p for the product, the remainder a - p s for the quotient by s = 10^-k). Requires
// p < 2^52 so that p's fractional part is exact; false otherwise.
bool roundExactly(double a, int k, std::uint64_t& N) {
  double p;
  double err;  // only its sign matters: the exact value is p + (tiny) err
  if (k >= 0) {
    const double s = kExactPow10[k];
    p = a * s;
    err = std::fma(a, s, -p);
  } else {
    const double s = kExactPow10[-k];
    p = a / s;
    err = std::fma(-p, s, a);
  }
  if (!(p < kTwo52)) return false;
  const auto n0 = static_cast<std::uint64_t>(p);
  const double t = (p - static_cast<double>(n0)) - 0.5;  // both steps exact
  bool up;
  if (t != 0.0) {
    up = t > 0.0;  // |err| < half an ulp of p <= |t|
  } else if (err != 0.0) {
    up = err > 0.0;  // an apparent tie: the exact value lies on the side of err
  } else {
    up = (n0 & 1U) != 0;  // exact tie: to even
  }
  N = n0 + (up ? 1U : 0U);
  return true;
}

// As roundExactly, fast: one multiplication (by 10^k, or by the rounded 10^-k), whose error is
// below 2^-52 p (2^-53 for an exact power, twice that with a rounded one); only when the
// fractional part is that close to one half is the exact decision needed.
bool scaleAndRound(double a, int k, std::uint64_t& N) {
  const double p = k >= 0 ? a * kExactPow10[k] : a * kInversePow10[-k];
  if (!(p < kTwo52)) return false;
  const auto n0 = static_cast<std::uint64_t>(p);
  const double t = (p - static_cast<double>(n0)) - 0.5;
  const double window = p * 0x1p-50;  // > 2 |p - a 10^k|
  if (t > window) {
    N = n0 + 1;
  } else if (t < -window) {
    N = n0;
  } else {
    return roundExactly(a, k, N);
  }
  return true;
}

// Writes the `count` decimal digits of N (with leading zeros) to out.
void writeDigits(char* out, std::uint64_t N, int count) {
  int i = count;
  while (i >= 2) {
    const auto pair = static_cast<unsigned>(N % 100);
    N /= 100;
    i -= 2;
    std::memcpy(out + i, kDigitPairs + 2 * pair, 2);
  }
  if (i == 1) out[0] = static_cast<char>('0' + N % 10);
}

}  // namespace

char* writeGeneral(char* out, double v, int digits) {
  const int P = std::clamp(digits, 1, 17);
  if (!std::isfinite(v) || P > 15) return fallback(out, v, P);
  if (v == 0.0) {
    if (std::signbit(v)) *out++ = '-';
    *out++ = '0';
    return out;
  }
  const double a = std::abs(v);
  // Decimal exponent estimate from the binary one: e10 or e10 - 1 where 10^e10 <= a.
  const auto bits = std::bit_cast<std::uint64_t>(a);
  const int e2 = static_cast<int>(bits >> 52) - 1023;  // floor(log2 a) for normal a
  if (e2 == -1023) return fallback(out, v, P);         // subnormal
  int X = (e2 * 78913) >> 18;  // floor(e2 log10 2) (exact for |e2| < 1700) <= floor(log10 a)
  std::uint64_t N = 0;
  for (int attempt = 0;; ++attempt) {
    const int k = P - 1 - X;
    if (k > 22 || k < -22 || !scaleAndRound(a, k, N)) return fallback(out, v, P);
    if (N < kPow10Int[P] || attempt > 0) break;
    // a 10^k rounded to 10^P or more: the exponent is X + 1 (a >= 10^(X+1)), or a rounds up
    // to exactly 10^(X+1); retry once with X + 1 (which handles both).
    ++X;
  }
  if (N >= kPow10Int[P]) {  // rounded up to 10^P with the final exponent: carry
    N /= 10;
    ++X;
  }
  // The text is built in t with fixed-size copies (which may copy junk past the end of what
  // is kept) and moved to out with one fixed-size copy: no variable-length memcpy calls.
  char t[64];
  char* o = t;
  if (v < 0.0) *o++ = '-';
  char d[32] = {};
  writeDigits(d, N, P);
  int len = P;
  while (len > 1 && d[len - 1] == '0') --len;  // %g removes trailing zeros
  if (X < P && X >= -4) {
    // Fixed notation: P - 1 - X decimals before trailing-zero removal.
    if (X >= 0) {
      const int int_digits = X + 1;  // <= P: d holds every digit of the integer part
      std::memcpy(o, d, 16);
      o += int_digits;
      if (len > int_digits) {
        *o = '.';
        std::memcpy(o + 1, d + int_digits, 16);
        o += 1 + (len - int_digits);
      }
    } else {
      std::memcpy(o, "0.000000", 8);
      o += 2 + (-X - 1);
      std::memcpy(o, d, 16);
      o += len;
    }
  } else {
    // Exponent notation: d[.ddd]e+XX.
    o[0] = d[0];
    if (len > 1) {
      o[1] = '.';
      std::memcpy(o + 2, d + 1, 16);
      o += len + 1;
    } else {
      o += 1;
    }
    *o++ = 'e';
    int e = X;
    if (e < 0) {
      *o++ = '-';
      e = -e;
    } else {
      *o++ = '+';
    }
    if (e >= 100) {
      *o++ = static_cast<char>('0' + e / 100);
      e %= 100;
    }
    std::memcpy(o, kDigitPairs + 2 * e, 2);
    o += 2;
  }
  static_assert(kNumberTextMax == 32);
  std::memcpy(out, t, kNumberTextMax);  // o - t <= 23 (sign, 15 digits, '.', "e-308")
  return out + (o - t);
}

char* writeShortest(char* out, double v) {
  return std::to_chars(out, out + kNumberTextMax, v).ptr;
}

}  // namespace walk::text
