#pragma once
/// \file
/// The one exception type of walk, for configuration and input-file errors.
///
/// Control loops never throw: they return a status. Everything that reads a file or a
/// configuration throws walk::Error with a message that names the file, the key path and the
/// expected-versus-got values.

#include <stdexcept>
#include <string>
#include <string_view>

namespace walk {

/// Configuration or input error; what() names the file, key and the offending value.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

/// Throws walk::Error "<field>: expected <expected>, got <got>" unless ok (for checks of
/// configuration structs; field is the key path, e.g. "world.time_step"; got in its shortest
/// round-trip text). Allocates only to throw.
void require(bool ok, std::string_view field, std::string_view expected, double got);

/// require(value finite and > 0, field, "a finite number > 0", value).
void requirePositive(double value, std::string_view field);

}  // namespace walk
