#pragma once
/// \file
/// Writing a configuration back out as YAML text (e.g. for --dump-plan / --dump-scenario).

#include <Eigen/Core>
#include <array>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "walk/core/config/config_node.hpp"

namespace walk {

/// Builds a YAML document from key/value pairs, nested maps and lists; doubles are written
/// with full precision (shortest text that reads back to the same double; .inf, -.inf, .nan).
///
/// \code
///   walk::ConfigWriter w;
///   w.comment("footstep plan used for this run");
///   w.write("step_time", 0.8).write("com_height", 0.814);
///   w.beginList("steps");
///   for (const auto& s : steps) {
///     w.beginMap().write("position", s.position).write("side", "left").end();
///   }
///   w.end();
///   w.write("foot", foot_config);   // calls save(ConfigWriter&, const FootConfig&) via ADL
///   std::string text = w.str();     // or w.save(path)
/// \endcode
///
/// The top level is a map. write(key, v) adds a key to the innermost open map; item(v) adds
/// an element to the innermost open list. Supported values: double, float, bool, integers,
/// strings, Eigen vectors (a flow list) and matrices (a list of rows), std::vector, std::array,
/// std::map<std::string, U>, std::optional<U> (null when empty), a ConfigNode (copied subtree), and structs with
/// `void save(walk::ConfigWriter&, const T&)` found by argument-dependent lookup (written as a
/// nested map: save() calls write() for each member). Misuse (write() inside a list, end()
/// with nothing open, str() with a map or list still open) throws std::logic_error.
class ConfigWriter {
 public:
  ConfigWriter();
  ~ConfigWriter();
  ConfigWriter(ConfigWriter&&) noexcept;
  ConfigWriter& operator=(ConfigWriter&&) noexcept;
  ConfigWriter(const ConfigWriter&) = delete;
  ConfigWriter& operator=(const ConfigWriter&) = delete;

  /// Adds `key: value` to the innermost open map.
  template <class T>
  ConfigWriter& write(const std::string& key, const T& value) {
    key_(key);
    value_(value);
    return *this;
  }
  /// Adds `value` as the next element of the innermost open list.
  template <class T>
  ConfigWriter& item(const T& value) {
    value_(value);
    return *this;
  }
  /// Opens a nested map under `key` of the innermost open map.
  ConfigWriter& beginMap(const std::string& key);
  /// Opens a nested list under `key` of the innermost open map.
  ConfigWriter& beginList(const std::string& key);
  /// Opens a map as the next element of the innermost open list.
  ConfigWriter& beginMap();
  /// Opens a list as the next element of the innermost open list.
  ConfigWriter& beginList();
  /// Closes the innermost open map or list.
  ConfigWriter& end();
  /// A comment line written above the next key of the innermost open map.
  ConfigWriter& comment(const std::string& text);

  /// The YAML text; every nested map and list must have been closed.
  std::string str() const;
  /// Writes str() to a file; walk::Error naming the path if it cannot be written.
  void save(const std::string& path) const;

  // ---- primitives (the templates above dispatch to these) -------------------------------
  void key_(const std::string& key);
  void valueDouble(double v);
  void valueInteger(long long v);
  void valueUnsigned(unsigned long long v);
  void valueBool(bool v);
  void valueString(std::string_view v);
  void valueNode(const ConfigNode& node);
  void valueNull();

  /// Writes one value into the pending slot (after key_() in a map, or as a list element).
  template <class T>
  void value_(const T& value);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Text of a double as ConfigWriter writes it: the shortest decimal that reads back to the
/// same double, always with a decimal point so that YAML 1.1 readers see a float too
/// ("0.1", "1.0e-06", "72711.0"); ".inf", "-.inf", ".nan" for non-finite values.
std::string formatConfigDouble(double v);

namespace detail {
// Calls the struct's save() by argument-dependent lookup (outside ConfigWriter, whose member
// save(path) would hide it).
template <class T>
void saveByAdl(ConfigWriter& writer, const T& value) {
  save(writer, value);
}
}  // namespace detail

template <class T>
void ConfigWriter::value_(const T& value) {
  if constexpr (std::is_floating_point_v<T>) {
    valueDouble(static_cast<double>(value));
  } else if constexpr (std::is_same_v<T, bool>) {
    valueBool(value);
  } else if constexpr (detail::kIsPlainInteger<T> && std::is_signed_v<T>) {
    valueInteger(static_cast<long long>(value));
  } else if constexpr (detail::kIsPlainInteger<T>) {
    valueUnsigned(static_cast<unsigned long long>(value));
  } else if constexpr (std::is_convertible_v<const T&, std::string_view>) {
    valueString(std::string_view(value));
  } else if constexpr (std::is_same_v<T, ConfigNode>) {
    valueNode(value);
  } else if constexpr (detail::IsStdOptional<T>::value) {
    if (value) {
      value_(*value);
    } else {
      valueNull();
    }
  } else if constexpr (detail::kIsEigenDense<T>) {
    if constexpr (T::RowsAtCompileTime == 1 || T::ColsAtCompileTime == 1) {
      beginList();
      for (Eigen::Index i = 0; i < value.size(); ++i) valueDouble(double(value(i)));
      end();
    } else {
      beginList();
      for (Eigen::Index r = 0; r < value.rows(); ++r) {
        beginList();
        for (Eigen::Index c = 0; c < value.cols(); ++c) valueDouble(double(value(r, c)));
        end();
      }
      end();
    }
  } else if constexpr (detail::IsStdVector<T>::value || detail::IsStdArray<T>::value) {
    beginList();
    for (const auto& element : value) value_(element);
    end();
  } else if constexpr (detail::IsStringMap<T>::value) {
    beginMap();
    for (const auto& [k, element] : value) {
      key_(k);
      value_(element);
    }
    end();
  } else {
    static_assert(!std::is_enum_v<T>, "write enumerations as their string name");
    // A config struct: void save(walk::ConfigWriter&, const T&), found by ADL.
    beginMap();
    detail::saveByAdl(*this, value);
    end();
  }
}

/// YAML text of a config struct with `save(ConfigWriter&, const T&)`, its keys at the top level
/// (for --dump-plan / --dump-scenario). `header` becomes a comment above the first key.
template <class T>
std::string configToYaml(const T& config, const std::string& header = "") {
  ConfigWriter writer;
  if (!header.empty()) writer.comment(header);
  detail::saveByAdl(writer, config);
  return writer.str();
}

}  // namespace walk
