#pragma once
/// \file
/// A read-only view of one node (map, list or scalar) of a loaded YAML configuration.
///
/// The convention every component of walk follows (Drake-style strict loading):
///
/// \code
///   struct FootConfig {
///     /// Sole length along the foot x axis [m].
///     double length = 0.19;
///     /// Sole corner offsets in the foot frame [m] (x, y, z).
///     Eigen::Vector3d offset = Eigen::Vector3d::Zero();
///   };
///   // Found by argument-dependent lookup: put it in the namespace of FootConfig.
///   void load(const walk::ConfigNode& n, FootConfig& c) {
///     n.optional("length", c.length, walk::NumberCheck::positive());  // keeps the default
///     n.required("offset", c.offset);                                // must be present
///   }
///   // Somewhere in a program:
///   walk::ConfigFile file = walk::ConfigFile::load("foot.yaml");
///   FootConfig foot;
///   walk::loadConfig(file.root(), foot);  // load(), then finish(): rejects unknown keys
/// \endcode
///
/// Every key that is read (required, optional, child, list element) is marked as consumed;
/// `finish()` then rejects every key of the subtree that no loader read, naming its full key
/// path (e.g. "plan.steps[3].positon"), the file and the line. A struct member that has its own
/// `load(const ConfigNode&, T&)` is read with `n.optional("foot", c.foot)` like any other value.
///
/// Every error is a walk::Error whose message names the file, line:column, the key path, what
/// was expected and what was found.

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "walk/core/config/number_check.hpp"

namespace walk {

namespace detail {
struct ConfigTree;
struct ConfigValue;
struct ConfigAccess;

template <class T>
struct IsStdVector : std::false_type {};
template <class U, class A>
struct IsStdVector<std::vector<U, A>> : std::true_type {};
template <class T>
struct IsStdOptional : std::false_type {};
template <class U>
struct IsStdOptional<std::optional<U>> : std::true_type {};
template <class T>
struct IsStdArray : std::false_type {};
template <class U, std::size_t N>
struct IsStdArray<std::array<U, N>> : std::true_type {};
template <class T>
struct IsStringMap : std::false_type {};
template <class U, class C, class A>
struct IsStringMap<std::map<std::string, U, C, A>> : std::true_type {};
template <class T>
inline constexpr bool kIsEigenDense = std::is_base_of_v<Eigen::MatrixBase<T>, T>;
template <class T>
inline constexpr bool kIsPlainInteger =
    std::is_integral_v<T> && !std::is_same_v<T, bool> && !std::is_same_v<T, char>;
}  // namespace detail

/// Read-only view of one node of a configuration document, with its key path and file.
///
/// Cheap to copy; keeps the document alive. Obtained from ConfigFile::root() and then
/// child(), operator[] and friends. Not thread-safe (reading marks keys as consumed).
class ConfigNode {
 public:
  /// What the node holds. A key without a value (`key:`) and `~`/`null` are Null.
  enum class Kind { Null, Scalar, Sequence, Map };

  // ---- structure -------------------------------------------------------------------------

  /// What this node holds.
  Kind kind() const;
  bool isNull() const { return kind() == Kind::Null; }
  bool isScalar() const { return kind() == Kind::Scalar; }
  bool isSequence() const { return kind() == Kind::Sequence; }
  bool isMap() const { return kind() == Kind::Map; }

  /// Full key path from the document root, e.g. "plan.steps[3].position"; "" for the root.
  const std::string& path() const { return path_; }
  /// Name of the file (or text source, or command-line override) this node comes from.
  const std::string& source() const;
  /// 1-based line of the node in its source, 0 if unknown.
  int line() const;
  /// 1-based column of the node in its source, 0 if unknown.
  int column() const;
  /// "file:line:column" (or just the source name when no position is known).
  std::string location() const;

  /// True if this node is a map that has `key` (a Null node counts as an empty map).
  /// Does not consume the key.
  bool has(const std::string& key) const;
  /// The keys of this map in document order (a Null node is an empty map). Consumes nothing.
  std::vector<std::string> keys() const;
  /// Number of elements of a list or keys of a map (0 for Null); error for a scalar.
  std::size_t size() const;

  /// The value of a required key of this map; error naming the key path if it is missing
  /// or if this node is not a map. Consumes the key.
  ConfigNode child(const std::string& key) const;
  /// The value of a key of this map if present (consumed), std::nullopt otherwise.
  std::optional<ConfigNode> optionalChild(const std::string& key) const;
  /// Element i of a list (consumed); error if this is not a list or i is out of range.
  ConfigNode operator[](std::size_t i) const;
  /// The node at a relative key path such as "steps[3].position" (each step consumed like
  /// child() / operator[]); error naming the first missing key or bad index.
  ConfigNode at(const std::string& key_path) const;
  /// The node at a relative key path if every step exists (steps consumed), else nullopt.
  std::optional<ConfigNode> find(const std::string& key_path) const;
  /// All elements of a list (all consumed); error if this is not a list.
  std::vector<ConfigNode> elements() const;
  /// Marks `key` and its whole subtree as consumed without reading it (if present).
  void ignore(const std::string& key) const;
  /// Marks this node and its whole subtree as consumed.
  void ignoreAll() const;

  // ---- typed reads of this node ----------------------------------------------------------
  //
  // Supported T: double, float, bool, integers, std::string, Eigen vectors (from a list of
  // numbers, fixed size checked), Eigen matrices (from a list of rows), std::vector<U>,
  // std::array<U, N>, std::map<std::string, U>, std::optional<U> (null -> std::nullopt; for
  // a parameter that may be left unset) (U any supported type), and any struct with
  // `void load(const walk::ConfigNode&, T&)` found by argument-dependent lookup (from a map).
  // `check` applies to every number read (default: finite numbers only).

  /// Reads this node as T into `out`.
  template <class T>
  void read(T& out, const NumberCheck& check = {}) const;
  /// Reads this node as T.
  template <class T>
  T as(const NumberCheck& check = {}) const {
    T value{};
    read(value, check);
    return value;
  }

  // ---- typed reads of the keys of this map -----------------------------------------------

  /// Reads the required `key` into `out`; error if missing.
  template <class T>
  void required(const std::string& key, T& out, const NumberCheck& check = {}) const {
    requiredChild(key, describe<T>(check)).read(out, check);
  }
  /// Returns the required `key` read as T; error if missing.
  template <class T>
  T required(const std::string& key, const NumberCheck& check = {}) const {
    T value{};
    required(key, value, check);
    return value;
  }
  /// Reads `key` into `out` if present; otherwise leaves `out` (the default) untouched.
  template <class T>
  void optional(const std::string& key, T& out, const NumberCheck& check = {}) const {
    if (const auto c = optionalChild(key)) c->read(out, check);
  }
  /// Returns `key` read as T if present, `fallback` otherwise.
  template <class T>
  T optional(const std::string& key, const T& fallback, const NumberCheck& check = {}) const {
    T value = fallback;
    optional(key, value, check);
    return value;
  }
  /// Returns the string `key` if present, `fallback` otherwise.
  std::string optional(const std::string& key, const char* fallback) const {
    return optional<std::string>(key, std::string(fallback));
  }

  /// Required string `key` that must be one of `allowed`; returns it.
  std::string choice(const std::string& key, const std::vector<std::string>& allowed) const;
  /// Optional string `key` that must be one of `allowed`; `value` keeps its default if absent.
  void optionalChoice(const std::string& key, std::string& value,
                      const std::vector<std::string>& allowed) const;
  /// Required enumeration: `n.choice<Side>("side", {{"left", Side::Left}, {"right", Side::Right}})`.
  template <class E>
  E choice(const std::string& key, const std::vector<std::pair<std::string, E>>& options) const;
  /// Optional enumeration; `value` keeps its default if the key is absent.
  template <class E>
  void optionalChoice(const std::string& key, E& value,
                      const std::vector<std::pair<std::string, E>>& options) const;
  /// Reads this node as one of `allowed` strings and returns its index in `allowed`.
  std::size_t readChoice(const std::vector<std::string>& allowed) const;
  /// "one of 'csv', 'json'".
  static std::string describeChoice(const std::vector<std::string>& allowed);

  // ---- strictness and errors -------------------------------------------------------------

  /// Rejects every key (and list element) of this subtree that was not consumed: throws one
  /// walk::Error listing each unknown key with its full path, file and line, the keys the
  /// loader accepts there and a "did you mean" suggestion.
  void finish() const;

  /// Throws walk::Error "<file>:<line>:<col>: key '<path>': <message>".
  [[noreturn]] void fail(const std::string& message) const;
  /// Throws walk::Error located at `key` of this map if present, else at this map.
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;
  /// Throws the standard "expected <expected>, got <what this node holds>" error.
  [[noreturn]] void failExpected(const std::string& expected) const;
  /// Error unless this node is a map (a Null node counts as an empty map); consumes it.
  void expectMap() const;
  /// Error unless this node is a list (of `expected_size` elements if >= 0); consumes it.
  void expectSequence(std::ptrdiff_t expected_size = -1) const;

  /// This subtree as YAML text (as ConfigWriter writes it), e.g. for --dump-scenario.
  std::string toYaml() const;

  /// What a read of T expects, in words ("a finite number", "a list of 3 numbers", ...).
  template <class T>
  static std::string describe(const NumberCheck& check = {});

  // ---- non-template primitives used by read<T>() ----------------------------------------
  void readScalar(double& out, const NumberCheck& check) const;
  void readScalar(long long& out, const NumberCheck& check, long long min, long long max) const;
  void readScalar(unsigned long long& out, const NumberCheck& check,
                  unsigned long long max) const;
  void readScalar(bool& out) const;
  void readScalar(std::string& out) const;
  /// List of numbers; expected_size < 0 accepts any length.
  void readNumbers(std::vector<double>& out, std::ptrdiff_t expected_size,
                   const NumberCheck& check) const;
  /// List of rows of numbers (row-major into `out`), every row of the same length.
  void readNumberRows(std::vector<double>& out, std::ptrdiff_t& rows, std::ptrdiff_t& cols,
                      std::ptrdiff_t expected_rows, std::ptrdiff_t expected_cols,
                      const NumberCheck& check) const;

 private:
  friend struct detail::ConfigAccess;
  ConfigNode(std::shared_ptr<detail::ConfigTree> tree, const detail::ConfigValue* value,
             std::string path);
  ConfigNode requiredChild(const std::string& key, const std::string& expected) const;
  void touch() const;

  std::shared_ptr<detail::ConfigTree> tree_;
  const detail::ConfigValue* value_ = nullptr;
  std::string path_;
};

/// Loads `config` from `node` with its `load(const ConfigNode&, T&)`, then rejects every key
/// of `node` the loader did not read (ConfigNode::finish()).
template <class T>
void loadConfig(const ConfigNode& node, T& config) {
  node.read(config);
  node.finish();
}

// ---- template implementations ---------------------------------------------------------------

namespace detail {
// Calls the struct's load() by argument-dependent lookup.
template <class T>
void loadByAdl(const ConfigNode& node, T& value) {
  load(node, value);
}
}  // namespace detail

template <class T>
void ConfigNode::read(T& out, const NumberCheck& check) const {
  if constexpr (std::is_floating_point_v<T>) {
    double v = 0.0;
    readScalar(v, check);
    out = static_cast<T>(v);
  } else if constexpr (std::is_same_v<T, bool>) {
    readScalar(out);
  } else if constexpr (detail::kIsPlainInteger<T> && std::is_signed_v<T>) {
    long long v = 0;
    readScalar(v, check, std::numeric_limits<T>::min(), std::numeric_limits<T>::max());
    out = static_cast<T>(v);
  } else if constexpr (detail::kIsPlainInteger<T>) {
    unsigned long long v = 0;
    readScalar(v, check, std::numeric_limits<T>::max());
    out = static_cast<T>(v);
  } else if constexpr (std::is_same_v<T, std::string>) {
    readScalar(out);
  } else if constexpr (detail::kIsEigenDense<T>) {
    static_assert(std::is_same_v<typename T::Scalar, double>,
                  "walk::ConfigNode reads Eigen types of double only");
    constexpr int R = T::RowsAtCompileTime;
    constexpr int C = T::ColsAtCompileTime;
    if constexpr (R == 1 || C == 1) {
      constexpr int N = (R == 1) ? C : R;
      std::vector<double> v;
      readNumbers(v, N == Eigen::Dynamic ? -1 : N, check);
      if constexpr (R == 1) {
        out.resize(1, static_cast<Eigen::Index>(v.size()));
      } else {
        out.resize(static_cast<Eigen::Index>(v.size()), 1);
      }
      for (std::size_t i = 0; i < v.size(); ++i) out(static_cast<Eigen::Index>(i)) = v[i];
    } else {
      std::vector<double> v;
      std::ptrdiff_t rows = 0, cols = 0;
      readNumberRows(v, rows, cols, R == Eigen::Dynamic ? -1 : R, C == Eigen::Dynamic ? -1 : C,
                     check);
      out.resize(rows, cols);
      for (std::ptrdiff_t r = 0; r < rows; ++r)
        for (std::ptrdiff_t c = 0; c < cols; ++c) out(r, c) = v[r * cols + c];
    }
  } else if constexpr (detail::IsStdVector<T>::value) {
    expectSequence();
    T result;
    const std::size_t n = size();
    result.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
      typename T::value_type element{};
      (*this)[i].read(element, check);
      result.push_back(std::move(element));
    }
    out = std::move(result);
  } else if constexpr (detail::IsStdArray<T>::value) {
    expectSequence(static_cast<std::ptrdiff_t>(std::tuple_size_v<T>));
    for (std::size_t i = 0; i < out.size(); ++i) (*this)[i].read(out[i], check);
  } else if constexpr (detail::IsStringMap<T>::value) {
    expectMap();
    T result;
    for (const std::string& key : keys()) {
      typename T::mapped_type element{};
      child(key).read(element, check);
      result.emplace(key, std::move(element));
    }
    out = std::move(result);
  } else if constexpr (detail::IsStdOptional<T>::value) {
    if (isNull()) {
      touch();
      out.reset();
    } else {
      typename T::value_type element{};
      read(element, check);
      out = std::move(element);
    }
  } else if constexpr (std::is_same_v<T, ConfigNode>) {
    touch();
    out = *this;
  } else {
    static_assert(!std::is_enum_v<T>, "read enumerations with ConfigNode::choice()");
    static_assert(!std::is_pointer_v<T> && !std::is_array_v<T>,
                  "unsupported configuration type (use std::string for text)");
    // A config struct: void load(const walk::ConfigNode&, T&), found by ADL.
    expectMap();
    detail::loadByAdl(*this, out);
  }
}

template <class T>
std::string ConfigNode::describe(const NumberCheck& check) {
  if constexpr (std::is_floating_point_v<T>) {
    return check.describe("number");
  } else if constexpr (std::is_same_v<T, bool>) {
    return "true or false";
  } else if constexpr (detail::kIsPlainInteger<T>) {
    return check.describe("integer");
  } else if constexpr (std::is_same_v<T, std::string>) {
    return "a string";
  } else if constexpr (detail::kIsEigenDense<T>) {
    constexpr int R = T::RowsAtCompileTime;
    constexpr int C = T::ColsAtCompileTime;
    if constexpr (R == 1 || C == 1) {
      constexpr int N = (R == 1) ? C : R;
      if constexpr (N == Eigen::Dynamic) {
        return "a list of numbers";
      } else {
        return "a list of " + std::to_string(N) + " numbers";
      }
    } else if constexpr (R != Eigen::Dynamic && C != Eigen::Dynamic) {
      return "a list of " + std::to_string(R) + " rows of " + std::to_string(C) + " numbers";
    } else {
      return "a list of rows of numbers";
    }
  } else if constexpr (detail::IsStdVector<T>::value || detail::IsStdArray<T>::value) {
    return "a list";
  } else if constexpr (detail::IsStdOptional<T>::value) {
    return describe<typename T::value_type>(check) + " or null";
  } else {
    return "a map";
  }
}

template <class E>
E ConfigNode::choice(const std::string& key,
                     const std::vector<std::pair<std::string, E>>& options) const {
  std::vector<std::string> names;
  names.reserve(options.size());
  for (const auto& o : options) names.push_back(o.first);
  return options[requiredChild(key, describeChoice(names)).readChoice(names)].second;
}

template <class E>
void ConfigNode::optionalChoice(const std::string& key, E& value,
                                const std::vector<std::pair<std::string, E>>& options) const {
  const auto c = optionalChild(key);
  if (!c) return;
  std::vector<std::string> names;
  names.reserve(options.size());
  for (const auto& o : options) names.push_back(o.first);
  value = options[c->readChoice(names)].second;
}

}  // namespace walk
