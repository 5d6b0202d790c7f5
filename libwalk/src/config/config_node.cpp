#include "walk/core/config/config_node.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

#include "config_tree.hpp"
#include "walk/core/config/config_writer.hpp"
#include "walk/core/error.hpp"

namespace walk {

using detail::ConfigEntry;
using detail::ConfigTree;
using detail::ConfigValue;

// ---- NumberCheck -----------------------------------------------------------------------------

namespace {
// Shortest text of a bound for messages ("0", "1.5").
std::string boundText(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof(buf), v);
  return std::string(buf, r.ptr);
}
}  // namespace

bool NumberCheck::accepts(double value) const {
  if (std::isnan(value)) return allow_nan;
  if (std::isinf(value) && !allow_infinity) return false;
  if (lower_strict ? !(value > lower) : !(value >= lower)) return false;
  if (upper_strict ? !(value < upper) : !(value <= upper)) return false;
  return true;
}

std::string NumberCheck::describe(const std::string& noun) const {
  const bool integer = noun == "integer";
  std::string s;
  if (integer) {
    s = "an integer";
  } else {
    s = allow_infinity ? "a " + noun : "a finite " + noun;
  }
  const bool has_lower = std::isfinite(lower);
  const bool has_upper = std::isfinite(upper);
  if (has_lower && has_upper) {
    s += std::string(" in ") + (lower_strict ? "(" : "[") + boundText(lower) + ", " +
         boundText(upper) + (upper_strict ? ")" : "]");
  } else if (has_lower) {
    s += (lower_strict ? " > " : " >= ") + boundText(lower);
  } else if (has_upper) {
    s += (upper_strict ? " < " : " <= ") + boundText(upper);
  }
  if (allow_infinity && !integer) {
    const bool pos = accepts(std::numeric_limits<double>::infinity());
    const bool neg = accepts(-std::numeric_limits<double>::infinity());
    if (pos && neg) {
      s += " (or +-.inf)";
    } else if (pos) {
      s += " (or .inf)";
    } else if (neg) {
      s += " (or -.inf)";
    }
  }
  if (allow_nan && !integer) s += " (or .nan)";
  return s;
}

// ---- helpers ---------------------------------------------------------------------------------

namespace {

std::string locate(const ConfigTree& tree, int source, int line, int column) {
  std::string s = tree.sources.at(static_cast<std::size_t>(source));
  if (line >= 0) {
    s += ":" + std::to_string(line + 1);
    if (column >= 0) s += ":" + std::to_string(column + 1);
  }
  return s;
}

std::string locate(const ConfigTree& tree, const ConfigValue& v) {
  return locate(tree, v.source, v.line, v.column);
}

std::string shown(const std::string& text) {
  constexpr std::size_t kMax = 60;
  if (text.size() <= kMax) return text;
  return text.substr(0, kMax) + "...";
}

// What a value holds, in words, for "expected X, got Y".
std::string describeGot(const ConfigValue& v) {
  switch (v.kind) {
    case ConfigNode::Kind::Null:
      return "nothing (an empty value)";
    case ConfigNode::Kind::Scalar:
      if (v.quoted) return "the quoted string \"" + shown(v.scalar) + "\"";
      return "'" + shown(v.scalar) + "'";
    case ConfigNode::Kind::Sequence:
      return "a list of " + std::to_string(v.items.size()) +
             (v.items.size() == 1 ? " element" : " elements");
    case ConfigNode::Kind::Map: {
      std::string s = "a map";
      if (!v.entries.empty()) {
        s += " (keys:";
        std::size_t n = 0;
        for (const auto& e : v.entries) {
          if (n++ == 5) {
            s += " ...";
            break;
          }
          s += " " + e.key;
        }
        s += ")";
      }
      return s;
    }
  }
  return "?";
}

std::string keyPhrase(const std::string& path) {
  return path.empty() ? "the document root" : "key '" + path + "'";
}

std::string joinPath(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

void markAll(const ConfigValue& v) {
  v.consumed = true;
  for (const auto& e : v.entries) markAll(*e.value);
  for (const auto& i : v.items) markAll(*i);
}

// Levenshtein distance, for "did you mean" hints.
std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t sub = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

void collectUnread(const ConfigTree& tree, const ConfigValue& v, const std::string& path,
                   std::vector<std::string>& problems) {
  if (v.kind == ConfigNode::Kind::Map) {
    for (const auto& e : v.entries) {
      const std::string child_path = joinPath(path, e.key);
      if (!e.value->consumed) {
        std::string msg = locate(tree, e.value->source, e.line, e.column) + ": unknown key '" +
                          child_path + "'";
        // The keys the loader asked for at this map, and the closest one.
        std::vector<std::string> accepted;
        for (const auto& q : v.queried)
          if (std::find(accepted.begin(), accepted.end(), q) == accepted.end())
            accepted.push_back(q);
        std::string best;
        std::size_t best_d = 3;
        for (const auto& q : accepted) {
          const std::size_t d = editDistance(q, e.key);
          if (d < best_d) {
            best_d = d;
            best = q;
          }
        }
        if (!best.empty()) msg += " (did you mean '" + best + "'?)";
        if (!accepted.empty()) {
          msg += "; keys read here:";
          for (const auto& q : accepted) msg += " " + q;
        } else {
          msg += "; no key is read here";
        }
        problems.push_back(msg);
      } else {
        collectUnread(tree, *e.value, child_path, problems);
      }
    }
  } else if (v.kind == ConfigNode::Kind::Sequence) {
    for (std::size_t i = 0; i < v.items.size(); ++i) {
      const std::string child_path = path + "[" + std::to_string(i) + "]";
      if (!v.items[i]->consumed) {
        problems.push_back(locate(tree, *v.items[i]) + ": list element '" + child_path +
                           "' was not read");
      } else {
        collectUnread(tree, *v.items[i], child_path, problems);
      }
    }
  }
}

// YAML 1.2 core-schema integer: [-+]?[0-9]+
bool parseInteger(const std::string& s, long long& out, bool& overflow) {
  overflow = false;
  std::size_t i = 0;
  bool negative = false;
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) negative = s[i++] == '-';
  if (i == s.size()) return false;
  for (std::size_t j = i; j < s.size(); ++j)
    if (s[j] < '0' || s[j] > '9') return false;
  // from_chars takes a leading '-' but not '+'.
  const std::string digits = (negative ? "-" : "") + s.substr(i);
  const auto r = std::from_chars(digits.data(), digits.data() + digits.size(), out);
  if (r.ec == std::errc::result_out_of_range) {
    overflow = true;
    return false;
  }
  return r.ec == std::errc() && r.ptr == digits.data() + digits.size();
}

// YAML 1.2 core-schema float: [-+]?(\.[0-9]+|[0-9]+(\.[0-9]*)?)([eE][-+]?[0-9]+)?, .inf, .nan
bool parseFloat(const std::string& s, double& out, bool& overflow) {
  overflow = false;
  std::size_t i = 0;
  bool negative = false;
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) negative = s[i++] == '-';
  const std::string rest = s.substr(i);
  if (rest == ".inf" || rest == ".Inf" || rest == ".INF") {
    out = negative ? -std::numeric_limits<double>::infinity()
                   : std::numeric_limits<double>::infinity();
    return true;
  }
  if (i == 0 && (rest == ".nan" || rest == ".NaN" || rest == ".NAN")) {
    out = std::numeric_limits<double>::quiet_NaN();
    return true;
  }
  std::size_t j = 0;
  std::size_t mantissa_digits = 0;
  while (j < rest.size() && rest[j] >= '0' && rest[j] <= '9') ++j, ++mantissa_digits;
  if (j < rest.size() && rest[j] == '.') {
    ++j;
    while (j < rest.size() && rest[j] >= '0' && rest[j] <= '9') ++j, ++mantissa_digits;
  }
  if (mantissa_digits == 0) return false;
  if (j < rest.size() && (rest[j] == 'e' || rest[j] == 'E')) {
    ++j;
    if (j < rest.size() && (rest[j] == '+' || rest[j] == '-')) ++j;
    std::size_t exp_digits = 0;
    while (j < rest.size() && rest[j] >= '0' && rest[j] <= '9') ++j, ++exp_digits;
    if (exp_digits == 0) return false;
  }
  if (j != rest.size()) return false;
  const std::string text = (negative ? "-" : "") + rest;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), out);
  if (r.ec == std::errc::result_out_of_range) {
    // Underflow to a denormal/zero is harmless; overflow is an error.
    std::istringstream is(text);
    double v = 0.0;
    is >> v;
    if (std::isinf(v) || std::abs(v) > 1.0) {
      overflow = true;
      return false;
    }
    out = v;
    return true;
  }
  return r.ec == std::errc() && r.ptr == text.data() + text.size();
}

std::string lowered(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// A hint for common spellings YAML does not take as numbers.
std::string numberHint(const std::string& text) {
  const std::string l = lowered(text);
  if (l == "inf" || l == "+inf" || l == "infinity" || l == "+infinity") return " (write .inf)";
  if (l == "-inf" || l == "-infinity") return " (write -.inf)";
  if (l == "nan") return " (write .nan)";
  return "";
}

}  // namespace

// ---- ConfigNode: structure -------------------------------------------------------------------

ConfigNode::ConfigNode(std::shared_ptr<ConfigTree> tree, const ConfigValue* value,
                       std::string path)
    : tree_(std::move(tree)), value_(value), path_(std::move(path)) {}

ConfigNode::Kind ConfigNode::kind() const { return value_->kind; }

const std::string& ConfigNode::source() const {
  return tree_->sources.at(static_cast<std::size_t>(value_->source));
}

int ConfigNode::line() const { return value_->line + 1; }

int ConfigNode::column() const { return value_->column + 1; }

std::string ConfigNode::location() const { return locate(*tree_, *value_); }

void ConfigNode::touch() const { value_->consumed = true; }

bool ConfigNode::has(const std::string& key) const {
  value_->queried.push_back(key);
  return value_->kind == Kind::Map && value_->find(key) != nullptr;
}

std::vector<std::string> ConfigNode::keys() const {
  if (value_->kind == Kind::Null) return {};
  if (value_->kind != Kind::Map) failExpected("a map");
  std::vector<std::string> k;
  k.reserve(value_->entries.size());
  for (const auto& e : value_->entries) k.push_back(e.key);
  return k;
}

std::size_t ConfigNode::size() const {
  switch (value_->kind) {
    case Kind::Null:
      return 0;
    case Kind::Sequence:
      return value_->items.size();
    case Kind::Map:
      return value_->entries.size();
    case Kind::Scalar:
      break;
  }
  failExpected("a list or a map");
}

std::optional<ConfigNode> ConfigNode::optionalChild(const std::string& key) const {
  if (value_->kind != Kind::Map && value_->kind != Kind::Null) {
    failExpected("a map (with key '" + key + "')");
  }
  value_->queried.push_back(key);
  touch();
  const ConfigEntry* e = value_->find(key);
  if (e == nullptr) return std::nullopt;
  e->value->consumed = true;
  return ConfigNode(tree_, e->value.get(), joinPath(path_, key));
}

ConfigNode ConfigNode::requiredChild(const std::string& key, const std::string& expected) const {
  if (auto c = optionalChild(key)) return *c;
  throw Error(location() + ": missing required key '" + joinPath(path_, key) + "' (expected " +
              expected + ")");
}

ConfigNode ConfigNode::child(const std::string& key) const {
  return requiredChild(key, "a value");
}

ConfigNode ConfigNode::operator[](std::size_t i) const {
  if (value_->kind != Kind::Sequence) failExpected("a list");
  touch();
  if (i >= value_->items.size()) {
    fail("index " + std::to_string(i) + " out of range for a list of " +
         std::to_string(value_->items.size()) + " elements");
  }
  const ConfigValue* v = value_->items[i].get();
  v->consumed = true;
  return ConfigNode(tree_, v, path_ + "[" + std::to_string(i) + "]");
}

ConfigNode ConfigNode::at(const std::string& key_path) const {
  ConfigNode node = *this;
  for (const auto& t : detail::parseKeyPath(key_path, location())) {
    node = t.is_index ? node[t.index] : node.child(t.key);
  }
  return node;
}

std::optional<ConfigNode> ConfigNode::find(const std::string& key_path) const {
  ConfigNode node = *this;
  for (const auto& t : detail::parseKeyPath(key_path, location())) {
    if (t.is_index) {
      if (!node.isSequence() || t.index >= node.size()) return std::nullopt;
      node = node[t.index];
    } else {
      if (!node.isMap() || !node.has(t.key)) return std::nullopt;
      node = node.child(t.key);
    }
  }
  return node;
}

std::vector<ConfigNode> ConfigNode::elements() const {
  expectSequence();
  std::vector<ConfigNode> out;
  out.reserve(value_->items.size());
  for (std::size_t i = 0; i < value_->items.size(); ++i) out.push_back((*this)[i]);
  return out;
}

void ConfigNode::ignore(const std::string& key) const {
  value_->queried.push_back(key);
  if (value_->kind != Kind::Map) return;
  if (const ConfigEntry* e = value_->find(key)) markAll(*e->value);
}

void ConfigNode::ignoreAll() const { markAll(*value_); }

// ---- ConfigNode: errors ----------------------------------------------------------------------

void ConfigNode::fail(const std::string& message) const {
  throw Error(location() + ": " + keyPhrase(path_) + ": " + message);
}

void ConfigNode::fail(const std::string& key, const std::string& message) const {
  if (value_->kind == Kind::Map) {
    if (const ConfigEntry* e = value_->find(key)) {
      ConfigNode(tree_, e->value.get(), joinPath(path_, key)).fail(message);
    }
  }
  throw Error(location() + ": " + keyPhrase(joinPath(path_, key)) + ": " + message);
}

void ConfigNode::failExpected(const std::string& expected) const {
  fail("expected " + expected + ", got " + describeGot(*value_));
}

void ConfigNode::expectMap() const {
  if (value_->kind != Kind::Map && value_->kind != Kind::Null) failExpected("a map");
  touch();
}

void ConfigNode::expectSequence(std::ptrdiff_t expected_size) const {
  const std::string expected =
      expected_size >= 0 ? "a list of " + std::to_string(expected_size) + " elements" : "a list";
  if (value_->kind != Kind::Sequence) failExpected(expected);
  if (expected_size >= 0 && value_->items.size() != static_cast<std::size_t>(expected_size)) {
    failExpected(expected);
  }
  touch();
}

void ConfigNode::finish() const {
  std::vector<std::string> problems;
  collectUnread(*tree_, *value_, path_, problems);
  if (problems.empty()) return;
  if (problems.size() == 1) throw Error(problems.front());
  std::string msg = source() + ": " + std::to_string(problems.size()) +
                    " entries were not read by the loader (unknown keys):";
  for (const auto& p : problems) msg += "\n  " + p;
  throw Error(msg);
}

std::string ConfigNode::toYaml() const { return detail::emitYaml(*value_); }

// ---- ConfigNode: scalars ---------------------------------------------------------------------

void ConfigNode::readScalar(double& out, const NumberCheck& check) const {
  const std::string expected = check.describe("number");
  if (value_->kind != Kind::Scalar || value_->quoted) failExpected(expected);
  touch();
  bool overflow = false;
  double v = 0.0;
  if (!parseFloat(value_->scalar, v, overflow)) {
    if (overflow) fail("expected " + expected + ", got " + value_->scalar + " (out of range)");
    fail("expected " + expected + ", got " + describeGot(*value_) + numberHint(value_->scalar));
  }
  if (!check.accepts(v)) fail("expected " + expected + ", got " + value_->scalar);
  out = v;
}

void ConfigNode::readScalar(long long& out, const NumberCheck& check, long long min,
                            long long max) const {
  std::string expected = check.describe("integer");
  if (value_->kind != Kind::Scalar || value_->quoted) failExpected(expected);
  touch();
  bool overflow = false;
  long long v = 0;
  const bool ok = parseInteger(value_->scalar, v, overflow);
  if (!ok && !overflow) failExpected(expected);
  if (overflow || v < min || v > max) {
    fail("expected " + expected + " in [" + std::to_string(min) + ", " + std::to_string(max) +
         "], got " + value_->scalar);
  }
  if (!check.accepts(static_cast<double>(v))) fail("expected " + expected + ", got " + value_->scalar);
  out = v;
}

void ConfigNode::readScalar(unsigned long long& out, const NumberCheck& check,
                            unsigned long long max) const {
  std::string expected = check.describe("integer");
  if (value_->kind != Kind::Scalar || value_->quoted) failExpected(expected);
  touch();
  const std::string& s = value_->scalar;
  const std::string digits = (!s.empty() && s[0] == '+') ? s.substr(1) : s;
  const bool all_digits = !digits.empty() && std::all_of(digits.begin(), digits.end(), [](char c) {
    return c >= '0' && c <= '9';
  });
  unsigned long long v = 0;
  if (!all_digits) {
    bool overflow = false;
    long long negative = 0;
    if (parseInteger(s, negative, overflow) || overflow) {
      fail("expected " + expected + " >= 0, got " + s);
    }
    failExpected(expected);
  }
  const auto r = std::from_chars(digits.data(), digits.data() + digits.size(), v);
  if (r.ec != std::errc() || v > max) {
    fail("expected " + expected + " in [0, " + std::to_string(max) + "], got " + s);
  }
  if (!check.accepts(static_cast<double>(v))) fail("expected " + expected + ", got " + s);
  out = v;
}

void ConfigNode::readScalar(bool& out) const {
  const std::string expected = "true or false";
  if (value_->kind != Kind::Scalar || value_->quoted) failExpected(expected);
  touch();
  const std::string& s = value_->scalar;
  if (s == "true" || s == "True" || s == "TRUE") {
    out = true;
  } else if (s == "false" || s == "False" || s == "FALSE") {
    out = false;
  } else {
    failExpected(expected);
  }
}

void ConfigNode::readScalar(std::string& out) const {
  if (value_->kind != Kind::Scalar) failExpected("a string");
  touch();
  out = value_->scalar;
}

void ConfigNode::readNumbers(std::vector<double>& out, std::ptrdiff_t expected_size,
                             const NumberCheck& check) const {
  const std::string what = check.allow_infinity ? "numbers" : "finite numbers";
  const std::string expected =
      expected_size >= 0 ? "a list of " + std::to_string(expected_size) + " " + what
                         : "a list of " + what;
  if (value_->kind != Kind::Sequence) failExpected(expected);
  if (expected_size >= 0 && value_->items.size() != static_cast<std::size_t>(expected_size)) {
    failExpected(expected);
  }
  touch();
  out.resize(value_->items.size());
  for (std::size_t i = 0; i < out.size(); ++i) (*this)[i].readScalar(out[i], check);
}

void ConfigNode::readNumberRows(std::vector<double>& out, std::ptrdiff_t& rows,
                                std::ptrdiff_t& cols, std::ptrdiff_t expected_rows,
                                std::ptrdiff_t expected_cols, const NumberCheck& check) const {
  const std::string expected =
      "a list of " + (expected_rows >= 0 ? std::to_string(expected_rows) + " " : std::string()) +
      "rows of " + (expected_cols >= 0 ? std::to_string(expected_cols) + " " : std::string()) +
      "numbers";
  if (value_->kind != Kind::Sequence) failExpected(expected);
  if (expected_rows >= 0 && value_->items.size() != static_cast<std::size_t>(expected_rows)) {
    failExpected(expected);
  }
  touch();
  rows = static_cast<std::ptrdiff_t>(value_->items.size());
  cols = expected_cols;
  out.clear();
  for (std::ptrdiff_t r = 0; r < rows; ++r) {
    const ConfigNode row = (*this)[static_cast<std::size_t>(r)];
    if (cols < 0 && row.isSequence()) cols = static_cast<std::ptrdiff_t>(row.size());
    std::vector<double> values;
    row.readNumbers(values, cols, check);
    out.insert(out.end(), values.begin(), values.end());
  }
  if (cols < 0) cols = 0;
}

// ---- ConfigNode: choices ---------------------------------------------------------------------

std::string ConfigNode::describeChoice(const std::vector<std::string>& allowed) {
  std::string expected = "one of";
  for (std::size_t i = 0; i < allowed.size(); ++i) {
    expected += (i == 0 ? " '" : ", '") + allowed[i] + "'";
  }
  return expected;
}

std::size_t ConfigNode::readChoice(const std::vector<std::string>& allowed) const {
  const std::string expected = describeChoice(allowed);
  if (value_->kind != Kind::Scalar) failExpected(expected);
  touch();
  for (std::size_t i = 0; i < allowed.size(); ++i)
    if (value_->scalar == allowed[i]) return i;
  failExpected(expected);
}

std::string ConfigNode::choice(const std::string& key,
                               const std::vector<std::string>& allowed) const {
  return allowed[requiredChild(key, describeChoice(allowed)).readChoice(allowed)];
}

void ConfigNode::optionalChoice(const std::string& key, std::string& value,
                                const std::vector<std::string>& allowed) const {
  if (const auto c = optionalChild(key)) value = allowed[c->readChoice(allowed)];
}

}  // namespace walk
