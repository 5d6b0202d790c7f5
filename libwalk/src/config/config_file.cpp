#include "walk/core/config/config_file.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <utility>

#include "config_tree.hpp"
#include "walk/core/error.hpp"
#include "yaml_text_check.hpp"

namespace walk {

using detail::ConfigAccess;
using detail::ConfigEntry;
using detail::ConfigTree;
using detail::ConfigValue;
using detail::parseKeyPath;
using detail::PathToken;

namespace {

constexpr int kMaxDepth = ConfigFile::kMaxDepth;
constexpr std::size_t kMaxNodes = ConfigFile::kMaxNodes;
constexpr std::size_t kMaxBytes = ConfigFile::kMaxBytes;

std::string position(const std::string& source, const YAML::Mark& mark) {
  if (mark.is_null() || mark.line < 0) return source;
  return source + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
}

std::string joinPath(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

// Which scalars are strings whatever their text (quoted, block, or tagged !!str).
bool isStringTag(const std::string& tag) {
  return tag == "!" || tag == "tag:yaml.org,2002:str";
}

bool isPlainTag(const std::string& tag) {
  return tag.empty() || tag == "?" || tag == "tag:yaml.org,2002:int" ||
         tag == "tag:yaml.org,2002:float" || tag == "tag:yaml.org,2002:bool" ||
         tag == "tag:yaml.org,2002:null";
}

// Copies a yaml-cpp document into a ConfigValue tree. An alias is copied at every place it
// is used, so a short text can stand for an exponentially large tree: the number of nodes
// is bounded (kMaxNodes), as is the depth (kMaxDepth). checkSize() counts the nodes before
// any is made, cheaply: an alias is the very yaml-cpp node of its anchor, so the size of a
// shared list or map is counted once and reused. convert() counts the nodes it makes too.
struct Converter {
  Converter(const std::string& name, int index) : source_name(name), source(index) {}

  const std::string& source_name;
  int source;
  std::size_t nodes = 0;

  // Counts above kMaxNodes are not needed: a size is at most kMaxNodes + 1 ("too many").
  static constexpr std::size_t kTooMany = kMaxNodes + 1;
  // A list or map of the document: its position (an alias shares its anchor's) and kind.
  using NodeKey = std::pair<int, int>;
  std::map<NodeKey, std::size_t> sizes;  // expanded sizes of the lists and maps counted
  std::set<NodeKey> counting;            // being counted (a recursive alias reaches one)

  static NodeKey keyOf(const YAML::Node& n) {
    return {n.Mark().pos, static_cast<int>(n.Type())};
  }

  // Number of nodes convert() would make of `n` (itself, its list items and map values),
  // at most kTooMany.
  std::size_t expandedSize(const YAML::Node& n, int depth) {
    if (!n.IsSequence() && !n.IsMap()) return 1;
    // Too deep, or an alias inside its own anchor: convert() reports the depth.
    if (depth > kMaxDepth) return 1;
    const NodeKey key = keyOf(n);
    const bool known_position = !n.Mark().is_null();
    if (known_position) {
      if (const auto it = sizes.find(key); it != sizes.end()) return it->second;
      if (!counting.insert(key).second) return 1;
    }
    std::size_t total = 1;
    for (auto it = n.begin(); it != n.end() && total < kTooMany; ++it) {
      const YAML::Node child = n.IsMap() ? YAML::Node(it->second) : YAML::Node(*it);
      total = std::min(kTooMany, total + expandedSize(child, depth + 1));
    }
    if (known_position) {
      counting.erase(key);
      sizes.emplace(key, total);
    }
    return total;
  }

  // Rejects a document of more than kMaxNodes nodes, naming the node at which convert()
  // would pass the limit (the (kMaxNodes + 1)-th in document order).
  void checkSize(const YAML::Node& root, const std::string& root_path) {
    if (expandedSize(root, 0) <= kMaxNodes) return;
    YAML::Node n = root;
    std::string path = root_path;
    YAML::Mark key_mark = YAML::Mark::null_mark();  // of the last map key on the way
    std::size_t index = kTooMany;  // of the node sought, in document order within n, from 1
    int depth = 0;
    while (index > 1 && depth <= kMaxDepth) {
      --index;  // n itself
      bool descended = false;
      std::size_t i = 0;
      for (auto it = n.begin(); it != n.end(); ++it, ++i) {
        const YAML::Node child = n.IsMap() ? YAML::Node(it->second) : YAML::Node(*it);
        const std::size_t size = expandedSize(child, depth + 1);
        if (index <= size) {
          if (n.IsMap()) {
            const YAML::Node key = it->first;
            path = joinPath(path, key.IsScalar() ? key.Scalar() : "?");
            key_mark = key.Mark();
          } else {
            path += "[" + std::to_string(i) + "]";
          }
          n = child;
          descended = true;
          break;
        }
        index -= size;
      }
      if (!descended) break;
      ++depth;
    }
    throw Error(position(source_name, key_mark) + ": more than " +
                std::to_string(kMaxNodes) + " nodes with its aliases expanded (at key '" +
                path + "'); a configuration this large is not supported (an alias bomb?)");
  }

  std::unique_ptr<ConfigValue> convert(const YAML::Node& n, const std::string& path,
                                       const YAML::Mark& fallback, int depth) {
    if (++nodes > kMaxNodes) {
      throw Error(source_name + ": more than " + std::to_string(kMaxNodes) +
                  " nodes with its aliases expanded (at key '" + path +
                  "'); a configuration this large is not supported (an alias bomb?)");
    }
    auto v = std::make_unique<ConfigValue>();
    v->source = source;
    YAML::Mark mark = n.Mark();
    if (mark.is_null() || mark.line < 0) mark = fallback;
    if (!mark.is_null() && mark.line >= 0) {
      v->line = mark.line;
      v->column = mark.column;
    }
    if (depth > kMaxDepth) {
      throw Error(position(source_name, mark) + ": key '" + path + "': nested deeper than " +
                  std::to_string(kMaxDepth) + " levels (a recursive alias?)");
    }
    switch (n.Type()) {
      case YAML::NodeType::Undefined:
      case YAML::NodeType::Null:
        v->kind = ConfigNode::Kind::Null;
        break;
      case YAML::NodeType::Scalar: {
        v->kind = ConfigNode::Kind::Scalar;
        v->scalar = n.Scalar();
        const std::string& tag = n.Tag();
        if (isStringTag(tag)) {
          v->quoted = true;
        } else if (!isPlainTag(tag)) {
          throw Error(position(source_name, mark) + ": key '" + path +
                      "': unsupported YAML tag '" + tag + "'");
        }
        break;
      }
      case YAML::NodeType::Sequence: {
        v->kind = ConfigNode::Kind::Sequence;
        std::size_t i = 0;
        for (const YAML::Node& item : n) {
          v->items.push_back(
              convert(item, path + "[" + std::to_string(i) + "]", mark, depth + 1));
          ++i;
        }
        break;
      }
      case YAML::NodeType::Map: {
        v->kind = ConfigNode::Kind::Map;
        std::vector<std::unique_ptr<ConfigValue>> merged;  // maps named by merge keys "<<"
        for (auto it = n.begin(); it != n.end(); ++it) {
          // A copy (a handle): `it->first` lives in a temporary proxy of the iterator.
          const YAML::Node key = it->first;
          const YAML::Mark key_mark = key.Mark().is_null() ? mark : key.Mark();
          if (!key.IsScalar()) {
            throw Error(position(source_name, key_mark) + ": key '" + path +
                        "': map keys must be plain strings, got a " +
                        (key.IsSequence() ? "list" : key.IsMap() ? "map" : "null") + " key");
          }
          const std::string name = key.Scalar();
          const std::string child_path = joinPath(path, name);
          if (name == "<<" && !isStringTag(key.Tag())) {
            // YAML merge key: "<<: *defaults" or "<<: [*a, *b]"; explicit keys win.
            auto m = convert(it->second, child_path, key_mark, depth + 1);
            bool ok = m->kind == ConfigNode::Kind::Map;
            if (m->kind == ConfigNode::Kind::Sequence) {
              ok = true;
              for (auto& item : m->items) {
                if (item->kind != ConfigNode::Kind::Map) ok = false;
              }
              if (ok) {
                for (auto& item : m->items) merged.push_back(std::move(item));
              }
            } else if (ok) {
              merged.push_back(std::move(m));
            }
            if (!ok) {
              throw Error(position(source_name, key_mark) + ": key '" + child_path +
                          "': a merge key takes a map or a list of maps");
            }
            continue;
          }
          if (const ConfigEntry* first = v->find(name)) {
            throw Error(position(source_name, key_mark) + ": duplicate key '" + child_path +
                        "' (first given at line " + std::to_string(first->line + 1) + ")");
          }
          ConfigEntry e;
          e.key = name;
          e.line = key_mark.is_null() ? -1 : key_mark.line;
          e.column = key_mark.is_null() ? -1 : key_mark.column;
          e.value = convert(it->second, child_path, key_mark, depth + 1);
          v->entries.push_back(std::move(e));
        }
        for (auto& m : merged) {
          for (auto& e : m->entries) {
            if (v->find(e.key) == nullptr) v->entries.push_back(std::move(e));
          }
        }
        break;
      }
    }
    return v;
  }
};

// Receives the events of yaml-cpp's parser and keeps only where each document starts.
class DocumentStarts : public YAML::EventHandler {
 public:
  std::vector<YAML::Mark> marks;
  void OnDocumentStart(const YAML::Mark& mark) override { marks.push_back(mark); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

// The number of YAML documents of a text, parsed without building them (YAML::Exception if
// malformed). yaml-cpp's YAML::LoadAll makes documents until the text is used up and never
// stops on a token that no document consumes (findStrayComma() rejects the one known); here a
// document that starts where the one before started is an error, whatever the token.
std::size_t countDocuments(const std::string& text, const std::string& what) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  DocumentStarts starts;
  std::size_t documents = 0;
  while (parser.HandleNextDocument(starts)) {
    ++documents;
    const auto& m = starts.marks;
    const bool stuck = m.size() >= 2 && m[m.size() - 1].pos == m[m.size() - 2].pos;
    // Each document takes one character at least (the text has no more documents).
    if (stuck || documents > text.size() + 1) {
      throw Error(position(what, m.empty() ? YAML::Mark::null_mark() : m.back()) +
                  ": malformed YAML: the YAML reader cannot go past this point");
    }
  }
  return documents;
}

// Parses one YAML document; `what` prefixes errors ("file.yaml" or the override).
// An override's value is one line: its errors give the column in the value, not a position.
std::unique_ptr<ConfigValue> parseDocument(const std::string& text, const std::string& what,
                                           int source, const std::string& path_prefix,
                                           bool is_override = false) {
  if (text.size() > kMaxBytes) {
    throw Error(what + ": " + std::to_string(text.size()) + " bytes, more than the " +
                std::to_string(kMaxBytes) + " a configuration text may have");
  }
  // Where yaml-cpp would not stop (yaml_text_check.hpp).
  const auto reject = [&](const detail::TextPosition& at, const std::string& why) {
    if (is_override) {
      throw Error(what + ": malformed YAML value: " + why + " (at column " +
                  std::to_string(at.column + 1) + " of the value)");
    }
    throw Error(what + ":" + std::to_string(at.line + 1) + ":" + std::to_string(at.column + 1) +
                ": malformed YAML: " + why);
  };
  if (const auto nul = detail::findNul(text)) {
    reject(*nul, "a NUL character (a configuration is UTF-8 text, which holds none)");
  }
  if (const auto comma = detail::findStrayComma(text)) {
    reject(*comma,
           "a ',' outside every [list] and {map}: YAML separates only the entries of a flow "
           "collection by commas (quote a value that holds one)");
  }
  YAML::Node doc;
  std::size_t documents = 0;
  try {
    documents = countDocuments(text, what);
    if (documents == 1) doc = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    if (is_override) {
      const std::string at =
          e.mark.is_null() ? "" : " (at column " + std::to_string(e.mark.column + 1) + " of the value)";
      throw Error(what + ": malformed YAML value: " + e.msg + at);
    }
    throw Error(position(what, e.mark) + ": malformed YAML: " + e.msg);
  }
  if (documents > 1) {
    throw Error(what + ": expected one YAML document, found " + std::to_string(documents));
  }
  if (documents == 0) {
    auto v = std::make_unique<ConfigValue>();
    v->source = source;
    return v;
  }
  Converter converter(what, source);
  converter.checkSize(doc, path_prefix);
  return converter.convert(doc, path_prefix, YAML::Mark::null_mark(), 0);
}

void forgetPositions(ConfigValue& v) {
  v.line = v.column = -1;
  for (auto& e : v.entries) {
    e.line = e.column = -1;
    forgetPositions(*e.value);
  }
  for (auto& i : v.items) forgetPositions(*i);
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

std::string kindWords(const ConfigValue& v) {
  switch (v.kind) {
    case ConfigNode::Kind::Null:
      return "empty";
    case ConfigNode::Kind::Scalar:
      return "a scalar ('" + v.scalar + "')";
    case ConfigNode::Kind::Sequence:
      return "a list";
    case ConfigNode::Kind::Map:
      return "a map";
  }
  return "?";
}

}  // namespace

namespace detail {

std::vector<PathToken> parseKeyPath(const std::string& path, const std::string& what) {
  std::vector<PathToken> tokens;
  std::size_t i = 0;
  auto bad = [&](const std::string& why) -> Error {
    return Error(what + ": bad key path '" + path + "': " + why);
  };
  if (path.empty()) throw bad("empty");
  while (i <= path.size()) {
    // A key up to '.', '[' or the end.
    std::size_t j = i;
    while (j < path.size() && path[j] != '.' && path[j] != '[' && path[j] != ']') ++j;
    if (j == i) throw bad("empty key at position " + std::to_string(i + 1));
    PathToken key;
    key.key = path.substr(i, j - i);
    tokens.push_back(key);
    i = j;
    // Any number of [index] suffixes.
    while (i < path.size() && path[i] == '[') {
      const std::size_t close = path.find(']', i);
      if (close == std::string::npos) throw bad("missing ']'");
      const std::string digits = path.substr(i + 1, close - i - 1);
      if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos) {
        throw bad("list index '" + digits + "' is not a non-negative integer");
      }
      PathToken index;
      index.is_index = true;
      index.index = std::stoul(digits);
      tokens.push_back(index);
      i = close + 1;
    }
    if (i == path.size()) break;
    if (path[i] != '.') throw bad("unexpected '" + std::string(1, path[i]) + "'");
    ++i;
  }
  return tokens;
}

}  // namespace detail

ConfigFile ConfigFile::parse(const std::string& text, const std::string& source_name) {
  ConfigFile file;
  file.tree_ = std::make_shared<ConfigTree>();
  file.tree_->sources.push_back(source_name);
  file.tree_->root = parseDocument(text, source_name, 0, "");
  return file;
}

ConfigFile ConfigFile::load(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw Error("cannot read configuration file '" + path + "': it is a directory");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const int err = errno;
    throw Error("cannot open configuration file '" + path + "': " +
                (err != 0 ? std::strerror(err) : "unknown error"));
  }
  // Refuse a huge file before reading it (a fifo or device reports no size: read, then check).
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec && size > kMaxBytes) {
    throw Error("configuration file '" + path + "': " + std::to_string(size) +
                " bytes, more than the " + std::to_string(kMaxBytes) + " it may have");
  }
  // At most kMaxBytes + 1 bytes are read, whatever the file is (a pipe or /dev/zero too).
  std::string text;
  char buffer[65536];
  while (in && text.size() <= kMaxBytes) {
    in.read(buffer, sizeof buffer);
    text.append(buffer, static_cast<std::size_t>(in.gcount()));
  }
  if (in.bad()) throw Error("cannot read configuration file '" + path + "'");
  return parse(text, path);
}

ConfigNode ConfigFile::root() const { return ConfigAccess::make(tree_, tree_->root.get(), ""); }

const std::string& ConfigFile::source() const { return tree_->sources.front(); }

void ConfigFile::applyOverride(const std::string& assignment) {
  const std::string what = "command-line override '" + assignment + "'";
  const auto eq = assignment.find('=');
  if (eq == std::string::npos) throw Error(what + ": expected key.path=value");
  const std::string key_path = trim(assignment.substr(0, eq));
  const std::string text = trim(assignment.substr(eq + 1));
  const std::vector<PathToken> tokens = parseKeyPath(key_path, what);
  if (text.empty()) throw Error(what + ": empty value for '" + key_path + "'");

  const int source = static_cast<int>(tree_->sources.size());
  std::unique_ptr<ConfigValue> value = parseDocument(text, what, source, key_path, true);
  forgetPositions(*value);
  tree_->sources.push_back(what);

  ConfigValue* cur = tree_->root.get();
  std::string path;
  for (std::size_t k = 0; k < tokens.size(); ++k) {
    const PathToken& t = tokens[k];
    const bool last = k + 1 == tokens.size();
    std::unique_ptr<ConfigValue>* slot = nullptr;
    if (!t.is_index) {
      if (cur->kind == ConfigNode::Kind::Null) cur->kind = ConfigNode::Kind::Map;
      if (cur->kind != ConfigNode::Kind::Map) {
        throw Error(what + ": cannot set '" + key_path + "': " +
                    (path.empty() ? std::string("the document root") : "'" + path + "'") +
                    " is " + kindWords(*cur) + ", not a map");
      }
      ConfigEntry* e = cur->find(t.key);
      if (e == nullptr) {
        ConfigEntry created;
        created.key = t.key;
        created.value = std::make_unique<ConfigValue>();
        created.value->source = source;
        cur->entries.push_back(std::move(created));
        e = &cur->entries.back();
      }
      if (last) e->line = e->column = -1;
      slot = &e->value;
      path = joinPath(path, t.key);
    } else {
      if (cur->kind != ConfigNode::Kind::Sequence) {
        throw Error(what + ": cannot set '" + key_path + "': '" + path + "' is " +
                    kindWords(*cur) + ", not a list");
      }
      if (t.index >= cur->items.size()) {
        throw Error(what + ": cannot set '" + key_path + "': index " + std::to_string(t.index) +
                    " out of range, '" + path + "' has " + std::to_string(cur->items.size()) +
                    " elements");
      }
      slot = &cur->items[t.index];
      path.append("[").append(std::to_string(t.index)).append("]");
    }
    if (last) {
      tree_->retired.push_back(std::move(*slot));
      *slot = std::move(value);
    }
    cur = slot->get();
  }
}

bool ConfigFile::isOverride(const std::string& argument) {
  const auto eq = argument.find('=');
  if (eq == std::string::npos || eq == 0 || argument[0] == '-') return false;
  try {
    parseKeyPath(trim(argument.substr(0, eq)), "");
  } catch (const Error&) {
    return false;
  }
  return true;
}

void ConfigFile::applyOverrides(const std::vector<std::string>& assignments) {
  for (const auto& a : assignments) applyOverride(a);
}

void ConfigFile::finish() const { root().finish(); }

std::string ConfigFile::toYaml() const { return detail::emitYaml(*tree_->root); }

}  // namespace walk
