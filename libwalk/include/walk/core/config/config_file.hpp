#pragma once
/// \file
/// A loaded YAML configuration document, with command-line overrides.

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "walk/core/config/config_node.hpp"

namespace walk {

/// One YAML configuration document (a file or a text), the owner of the nodes read from it.
///
/// \code
///   walk::ConfigFile file = walk::ConfigFile::load(path);
///   file.applyOverrides({"plan.step_time=0.7", "plan.steps[2].position=[0.3, 0.1, 0]"});
///   walk::loadConfig(file.root(), config);   // load(root, config) + root.finish()
/// \endcode
///
/// Copies share the same document. yaml-cpp is an implementation detail: no yaml-cpp type
/// appears in this interface.
class ConfigFile {
 public:
  /// Longest text accepted (16 MiB; walk's largest shipped configuration is under 2 kB).
  static constexpr std::size_t kMaxBytes = std::size_t{16} << 20;
  /// Most nodes (scalars, lists, maps) of one document with every alias copied in place.
  static constexpr std::size_t kMaxNodes = 250'000;
  /// Deepest nesting of lists and maps.
  static constexpr int kMaxDepth = 200;

  /// Reads and parses a YAML file. Errors (walk::Error): the file cannot be opened (message
  /// names the path and the reason), malformed YAML (file, line and column), duplicate keys,
  /// non-scalar keys, more than one document, a text longer than kMaxBytes, a document of
  /// more than kMaxNodes nodes once its aliases are expanded (an "alias bomb") or nested
  /// deeper than kMaxDepth levels.
  static ConfigFile load(const std::string& path);
  /// Parses YAML text; `source_name` stands for the file name in error messages. Same errors
  /// as load() (except the file ones).
  static ConfigFile parse(const std::string& text, const std::string& source_name = "<text>");

  /// The document root (a map for every configuration of walk).
  ConfigNode root() const;
  /// The file name or source name given at loading.
  const std::string& source() const;

  /// Applies one command-line override "key.path=value", e.g. "mass=12",
  /// "plan.steps[3].position=[0.1, 0.2, 0]", "solver={max_iter: 50}". The value is parsed as
  /// YAML. Missing map keys along the path are created (so a parameter that the file leaves
  /// at its default can be set); list indices must exist. A key that no loader reads is then
  /// rejected by finish() as an unknown key, with the override named as its source.
  /// Errors: no '=', empty key path or value, malformed value, a path through a scalar or a
  /// list index out of range. Apply overrides before reading: views of a replaced node keep
  /// showing the old value.
  void applyOverride(const std::string& assignment);
  /// True if a command-line argument has the form of an override "key.path=value" (a valid
  /// key path before the first '=', not starting with '-'), so that a program can tell
  /// `step_time=0.7` from its options and positional arguments.
  static bool isOverride(const std::string& argument);
  /// Applies every override in order.
  void applyOverrides(const std::vector<std::string>& assignments);

  /// Rejects every key of the document that was not read (root().finish()).
  void finish() const;
  /// The document (with overrides applied) as YAML text.
  std::string toYaml() const;

 private:
  ConfigFile() = default;
  std::shared_ptr<detail::ConfigTree> tree_;
};

/// Loads `config` from the YAML file at `path`: parse, apply `overrides` ("key.path=value"),
/// `load(root, config)`, then reject unknown keys in the whole document.
template <class T>
void loadConfigFile(const std::string& path, T& config,
                    const std::vector<std::string>& overrides = {}) {
  ConfigFile file = ConfigFile::load(path);
  file.applyOverrides(overrides);
  loadConfig(file.root(), config);
}

}  // namespace walk
