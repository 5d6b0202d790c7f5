#include "walk/core/config/config_writer.hpp"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include "config_tree.hpp"
#include "walk/core/error.hpp"

namespace walk {

using detail::ConfigEntry;
using detail::ConfigValue;
using Kind = ConfigNode::Kind;

std::string formatConfigDouble(double v) {
  if (std::isnan(v)) return ".nan";
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  char buf[64];
  // Shortest representation that parses back to exactly v ...
  const auto r = std::to_chars(buf, buf + sizeof(buf), v);
  std::string s(buf, r.ptr);
  // ... with a decimal point, so that YAML 1.1 readers (PyYAML) also see a float: "9.0",
  // "1.0e-06" (to_chars already writes the exponent with its sign).
  const auto e = s.find('e');
  if (s.find('.') == std::string::npos) s.insert(e == std::string::npos ? s.size() : e, ".0");
  return s;
}

namespace detail {

namespace {

bool isDigit(char c) { return c >= '0' && c <= '9'; }

// Plain-scalar syntax only: can the text be written unquoted and read back verbatim?
bool plainSyntaxOk(const std::string& s) {
  if (s.empty()) return false;
  if (s.front() == ' ' || s.back() == ' ' || s.front() == '\t' || s.back() == '\t') return false;
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) return false;
    // Flow indicators break the flow lists the writer uses for lists of scalars.
    if (c == ',' || c == '[' || c == ']' || c == '{' || c == '}') return false;
  }
  const char f = s.front();
  if (f == '-' || f == '?' || f == ':') {
    if (s.size() == 1 || s[1] == ' ') return false;
  } else if (f == '#' || f == '&' || f == '*' || f == '!' || f == '|' || f == '>' || f == '\'' ||
             f == '"' || f == '%' || f == '@' || f == '`') {
    return false;
  }
  if (s.back() == ':') return false;
  if (s.find(": ") != std::string::npos || s.find(" #") != std::string::npos) return false;
  return true;
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// Would a YAML reader (1.2 or 1.1) take this plain text for a number, boolean or null?
bool looksTyped(const std::string& s) {
  const std::string l = lower(s);
  static const char* const kWords[] = {"~",   "null", "true", "false", "yes", "no", "on",
                                       "off", "y",    "n",    ".inf",  "+.inf", "-.inf",
                                       ".nan"};
  for (const char* w : kWords)
    if (l == w) return true;
  std::size_t i = 0;
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
  if (i < s.size() && s[i] == '.') ++i;
  return i < s.size() && isDigit(s[i]);
}

std::string doubleQuoted(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\r':
        out += "\\r";
        break;
      default:
        if (u < 0x20 || u == 0x7f) {
          static const char* hex = "0123456789abcdef";
          out += "\\x";
          out += hex[u >> 4];
          out += hex[u & 15];
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

std::string scalarText(const ConfigValue& v) {
  if (v.kind == Kind::Null) return "null";
  if (v.quoted || !plainSyntaxOk(v.scalar)) return doubleQuoted(v.scalar);
  return v.scalar;
}

std::string keyText(const std::string& key) {
  return isPlainSafeString(key) ? key : doubleQuoted(key);
}

bool isFlowList(const ConfigValue& v) {
  if (v.kind != Kind::Sequence) return false;
  for (const auto& i : v.items)
    if (i->kind != Kind::Scalar && i->kind != Kind::Null) return false;
  return true;
}

bool isInline(const ConfigValue& v) {
  return v.kind == Kind::Scalar || v.kind == Kind::Null ||
         (v.kind == Kind::Map && v.entries.empty()) || isFlowList(v);
}

std::string flowText(const ConfigValue& v) {
  if (v.kind == Kind::Map) return "{}";
  if (v.kind == Kind::Sequence) {
    std::string s = "[";
    for (std::size_t i = 0; i < v.items.size(); ++i) {
      if (i > 0) s += ", ";
      s += scalarText(*v.items[i]);
    }
    return s + "]";
  }
  return scalarText(v);
}

void emitList(const ConfigValue& v, int indent, std::string& out);

void emitMap(const ConfigValue& v, int indent, std::string& out) {
  const std::string pad(static_cast<std::size_t>(indent), ' ');
  for (const auto& e : v.entries) {
    if (!e.comment.empty()) {
      std::size_t start = 0;
      while (start <= e.comment.size()) {
        const std::size_t nl = e.comment.find('\n', start);
        const std::string line =
            e.comment.substr(start, nl == std::string::npos ? std::string::npos : nl - start);
        out.append(pad).append("#");
        if (!line.empty()) out.append(" ").append(line);
        out.append("\n");
        if (nl == std::string::npos) break;
        start = nl + 1;
      }
    }
    out.append(pad).append(keyText(e.key)).append(":");
    const ConfigValue& c = *e.value;
    if (isInline(c)) {
      out.append(" ").append(flowText(c)).append("\n");
    } else if (c.kind == Kind::Map) {
      out += "\n";
      emitMap(c, indent + 2, out);
    } else {
      out += "\n";
      emitList(c, indent + 2, out);
    }
  }
}

void emitList(const ConfigValue& v, int indent, std::string& out) {
  const std::string pad(static_cast<std::size_t>(indent), ' ');
  for (const auto& item : v.items) {
    if (isInline(*item)) {
      out.append(pad).append("- ").append(flowText(*item)).append("\n");
    } else if (item->kind == Kind::Map) {
      // The first key goes on the line of the dash: "- key: value".
      std::string body;
      emitMap(*item, indent + 2, body);
      body.replace(static_cast<std::size_t>(indent), 2, "- ");
      out += body;
    } else {
      out.append(pad).append("-\n");
      emitList(*item, indent + 2, out);
    }
  }
}

}  // namespace

bool isPlainSafeString(const std::string& text) {
  return plainSyntaxOk(text) && !looksTyped(text);
}

std::unique_ptr<ConfigValue> cloneValue(const ConfigValue& value, int source_offset) {
  auto v = std::make_unique<ConfigValue>();
  v->kind = value.kind;
  v->scalar = value.scalar;
  v->quoted = value.quoted;
  v->source = value.source + source_offset;
  v->line = value.line;
  v->column = value.column;
  for (const auto& e : value.entries) {
    ConfigEntry c;
    c.key = e.key;
    c.line = e.line;
    c.column = e.column;
    c.comment = e.comment;
    c.value = cloneValue(*e.value, source_offset);
    v->entries.push_back(std::move(c));
  }
  for (const auto& i : value.items) v->items.push_back(cloneValue(*i, source_offset));
  return v;
}

std::string emitYaml(const ConfigValue& value) {
  std::string out;
  if (value.kind == Kind::Map && !value.entries.empty()) {
    emitMap(value, 0, out);
  } else if (value.kind == Kind::Sequence && !isFlowList(value)) {
    emitList(value, 0, out);
  } else {
    out = flowText(value) + "\n";
  }
  return out;
}

}  // namespace detail

// ---- ConfigWriter ----------------------------------------------------------------------------

struct ConfigWriter::Impl {
  std::unique_ptr<ConfigValue> root;
  std::vector<ConfigValue*> open;  // open containers, open[0] = root
  bool pending_key = false;        // the last entry of the innermost map awaits its value
  std::string comment;             // comment for the next key

  Impl() : root(std::make_unique<ConfigValue>()) {
    root->kind = Kind::Map;
    open.push_back(root.get());
  }

  // Where the next value goes: the pending key of the innermost map, or a new list element.
  ConfigValue* slot() {
    ConfigValue* top = open.back();
    if (top->kind == Kind::Map) {
      if (!pending_key) {
        throw std::logic_error("ConfigWriter: a value inside a map needs a key (write(key, v))");
      }
      pending_key = false;
      return top->entries.back().value.get();
    }
    top->items.push_back(std::make_unique<ConfigValue>());
    return top->items.back().get();
  }

  void scalar(std::string text, bool quoted) {
    ConfigValue* s = slot();
    s->kind = Kind::Scalar;
    s->scalar = std::move(text);
    s->quoted = quoted;
  }
};

ConfigWriter::ConfigWriter() : impl_(std::make_unique<Impl>()) {}
ConfigWriter::~ConfigWriter() = default;
ConfigWriter::ConfigWriter(ConfigWriter&&) noexcept = default;
ConfigWriter& ConfigWriter::operator=(ConfigWriter&&) noexcept = default;

void ConfigWriter::key_(const std::string& key) {
  ConfigValue* top = impl_->open.back();
  if (top->kind != Kind::Map) {
    throw std::logic_error("ConfigWriter: key '" + key + "' inside a list (use item(v))");
  }
  if (impl_->pending_key) {
    throw std::logic_error("ConfigWriter: key '" + top->entries.back().key + "' has no value");
  }
  if (top->find(key) != nullptr) {
    throw std::logic_error("ConfigWriter: duplicate key '" + key + "'");
  }
  ConfigEntry e;
  e.key = key;
  e.value = std::make_unique<ConfigValue>();
  e.comment = std::move(impl_->comment);
  impl_->comment.clear();
  top->entries.push_back(std::move(e));
  impl_->pending_key = true;
}

void ConfigWriter::valueDouble(double v) { impl_->scalar(formatConfigDouble(v), false); }

void ConfigWriter::valueInteger(long long v) { impl_->scalar(std::to_string(v), false); }

void ConfigWriter::valueUnsigned(unsigned long long v) {
  impl_->scalar(std::to_string(v), false);
}

void ConfigWriter::valueBool(bool v) { impl_->scalar(v ? "true" : "false", false); }

void ConfigWriter::valueString(std::string_view v) {
  std::string s(v);
  const bool quoted = !detail::isPlainSafeString(s);
  impl_->scalar(std::move(s), quoted);
}

void ConfigWriter::valueNode(const ConfigNode& node) {
  ConfigValue* s = impl_->slot();
  *s = std::move(*detail::cloneValue(*detail::ConfigAccess::value(node)));
}

void ConfigWriter::valueNull() { impl_->slot()->kind = Kind::Null; }

ConfigWriter& ConfigWriter::beginMap(const std::string& key) {
  key_(key);
  return beginMap();
}

ConfigWriter& ConfigWriter::beginList(const std::string& key) {
  key_(key);
  return beginList();
}

ConfigWriter& ConfigWriter::beginMap() {
  ConfigValue* s = impl_->slot();
  s->kind = Kind::Map;
  impl_->open.push_back(s);
  return *this;
}

ConfigWriter& ConfigWriter::beginList() {
  ConfigValue* s = impl_->slot();
  s->kind = Kind::Sequence;
  impl_->open.push_back(s);
  return *this;
}

ConfigWriter& ConfigWriter::end() {
  if (impl_->open.size() == 1) throw std::logic_error("ConfigWriter: end() with nothing open");
  if (impl_->pending_key) {
    throw std::logic_error("ConfigWriter: key '" + impl_->open.back()->entries.back().key +
                           "' has no value");
  }
  impl_->open.pop_back();
  return *this;
}

ConfigWriter& ConfigWriter::comment(const std::string& text) {
  if (!impl_->comment.empty()) impl_->comment += "\n";
  impl_->comment += text;
  return *this;
}

std::string ConfigWriter::str() const {
  if (impl_->open.size() != 1) {
    throw std::logic_error("ConfigWriter: " + std::to_string(impl_->open.size() - 1) +
                           " map(s)/list(s) still open");
  }
  if (impl_->pending_key) {
    throw std::logic_error("ConfigWriter: key '" + impl_->root->entries.back().key +
                           "' has no value");
  }
  return detail::emitYaml(*impl_->root);
}

void ConfigWriter::save(const std::string& path) const {
  const std::string text = str();
  std::ofstream out(path, std::ios::binary);
  if (!out) {
    throw Error("cannot write configuration file '" + path + "': " + std::strerror(errno));
  }
  out << text;
  out.flush();
  if (!out) throw Error("cannot write configuration file '" + path + "'");
}

}  // namespace walk
