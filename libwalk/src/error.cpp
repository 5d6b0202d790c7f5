#include "walk/core/error.hpp"

#include <cmath>

#include "walk/core/text/number_text.hpp"

namespace walk {

void require(bool ok, std::string_view field, std::string_view expected, double got) {
  if (ok) return;
  char text[text::kNumberTextMax];
  const char* end = text::writeShortest(text, got);
  const std::string_view got_text(text, static_cast<std::size_t>(end - text));
  std::string message(field);
  message.append(": expected ").append(expected).append(", got ").append(got_text);
  throw Error(message);
}

void requirePositive(double value, std::string_view field) {
  require(std::isfinite(value) && value > 0.0, field, "a finite number > 0", value);
}

}  // namespace walk
