#pragma once
/// \file
/// Fast text for doubles in logs: printf's "%.<digits>g" byte for byte, and the shortest
/// round-trip text of std::to_chars.
///
/// writeGeneral(out, v, digits) writes exactly what std::snprintf(out, size, "%.*g", digits, v)
/// writes in the "C" locale (correctly rounded, ties to even, trailing zeros removed, exponent
/// form for exponents below -4 or at least `digits`). For 1 <= digits <= 15 and decimal
/// exponents within about +-22 of `digits` (every value a robot log normally holds) it rounds
/// after one multiplication by a power of ten, decided exactly (fma two-product, or a division
/// and its exact remainder) when the product lies within rounding error of a tie, in about
/// 14 ns, 2-3x faster than shortest round-trip text (bench_number_text); other values go to
/// std::to_chars with the same precision, which is specified to match printf.

namespace walk::text {

/// Room writeGeneral() and writeShortest() need at out: the text is at most 24 characters (no
/// terminating NUL), but writeGeneral() may overwrite all of out[0, kNumberTextMax).
inline constexpr int kNumberTextMax = 32;

/// Writes v as printf("%.*g", digits, v) to out (room for kNumberTextMax characters); returns
/// one past the text's last character (what follows is unspecified). digits is clamped to
/// [1, 17]. Never allocates, never throws.
char* writeGeneral(char* out, double v, int digits);

/// Writes the shortest text that reads back to the same double (std::to_chars(v)).
char* writeShortest(char* out, double v);

}  // namespace walk::text
