#include "walk/core/error.hpp"

#include <cmath>
#include <sstream>

namespace walk {

void require(bool ok, const std::string& field, const std::string& expected, double got) {
  if (ok) return;
  std::ostringstream s;
  s << field << ": expected " << expected << ", got " << got;
  throw Error(s.str());
}

void requirePositive(double value, const std::string& field) {
  require(std::isfinite(value) && value > 0.0, field, "a finite number > 0", value);
}

}  // namespace walk
