#pragma once
// Private to walk::core: the document tree behind ConfigNode, ConfigFile and ConfigWriter.
// yaml-cpp appears only in config_file.cpp, which converts its nodes into this tree.

#include <memory>
#include <string>
#include <vector>

#include "walk/core/config/config_node.hpp"

namespace walk::detail {

struct ConfigValue;

/// One key of a map with the position of the key and a comment written above it.
struct ConfigEntry {
  std::string key;
  int line = -1;    // 0-based, -1 unknown
  int column = -1;  // 0-based, -1 unknown
  std::unique_ptr<ConfigValue> value;
  std::string comment;
};

/// One node of a document.
struct ConfigValue {
  ConfigNode::Kind kind = ConfigNode::Kind::Null;
  std::string scalar;   // text of a scalar
  bool quoted = false;  // a quoted or block scalar (a string, never a number or boolean)
  std::vector<ConfigEntry> entries;                  // map, in document order
  std::vector<std::unique_ptr<ConfigValue>> items;   // sequence
  int source = 0;       // index into ConfigTree::sources
  int line = -1;        // 0-based, -1 unknown
  int column = -1;      // 0-based, -1 unknown
  mutable bool consumed = false;
  mutable std::vector<std::string> queried;  // keys a loader asked for (hints for typos)

  const ConfigEntry* find(const std::string& key) const {
    for (const auto& e : entries)
      if (e.key == key) return &e;
    return nullptr;
  }
  ConfigEntry* find(const std::string& key) {
    for (auto& e : entries)
      if (e.key == key) return &e;
    return nullptr;
  }
};

/// A document: its sources (file name, then one per command-line override) and its root.
struct ConfigTree {
  std::vector<std::string> sources;
  std::unique_ptr<ConfigValue> root;
  // Nodes replaced by overrides, kept alive so that older views stay valid.
  std::vector<std::unique_ptr<ConfigValue>> retired;
};

/// Constructs views (ConfigNode's constructor is private).
struct ConfigAccess {
  static ConfigNode make(std::shared_ptr<ConfigTree> tree, const ConfigValue* value,
                         std::string path) {
    return ConfigNode(std::move(tree), value, std::move(path));
  }
  static const ConfigValue* value(const ConfigNode& node) { return node.value_; }
  static const std::shared_ptr<ConfigTree>& tree(const ConfigNode& node) { return node.tree_; }
};

/// One step of a key path such as "plan.steps[3].position": a map key or a list index.
struct PathToken {
  bool is_index = false;
  std::string key;
  std::size_t index = 0;
};

/// Splits a key path into its steps; walk::Error prefixed by `what` if malformed.
std::vector<PathToken> parseKeyPath(const std::string& path, const std::string& what);

/// Deep copy (positions and sources kept, consumption flags cleared).
std::unique_ptr<ConfigValue> cloneValue(const ConfigValue& value, int source_offset = 0);
/// Block-style YAML text of a value (a map at the top: its entries at indent 0).
std::string emitYaml(const ConfigValue& value);
/// True if the text can be written as a plain (unquoted) YAML scalar that reads back as the
/// same string *and* is not taken for a number, boolean or null.
bool isPlainSafeString(const std::string& text);

}  // namespace walk::detail
