#include "walk/runner/pass_rule.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace walk::runner {

namespace {

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// A YAML scalar as a field value: true/false, a finite number, else a string.
FieldValue scalarValue(const ConfigNode& node) {
  const std::string text = node.as<std::string>();
  if (text == "true") return true;
  if (text == "false") return false;
  double v = 0.0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  if (r.ec == std::errc() && r.ptr == text.data() + text.size() && std::isfinite(v)) return v;
  return text;
}

bool equal(const FieldValue& a, const FieldValue& b) {
  if (a.index() != b.index()) return false;
  return a == b;
}

}  // namespace

std::string fieldText(const FieldValue& value) {
  if (std::holds_alternative<std::monostate>(value)) return "missing";
  if (const bool* b = std::get_if<bool>(&value)) return *b ? "true" : "false";
  if (const double* d = std::get_if<double>(&value)) return number(*d);
  return std::get<std::string>(value);
}

std::string PassCondition::describe() const {
  if (!std::holds_alternative<std::monostate>(equals)) return field + " = " + fieldText(equals);
  if (min && max) return number(*min) + " <= " + field + " <= " + number(*max);
  if (min) return field + " >= " + number(*min);
  return field + " <= " + number(max.value_or(0.0));
}

PassVerdict PassRule::evaluate(const FieldLookup& lookup) const {
  for (const PassCondition& c : conditions) {
    const FieldValue v = lookup(c.field);
    if (std::holds_alternative<std::monostate>(v)) {
      return {false, c.field + " missing from the result"};
    }
    if (!std::holds_alternative<std::monostate>(c.equals)) {
      if (!equal(v, c.equals)) {
        return {false, c.field + " is " + fieldText(v) + " (expected " + fieldText(c.equals) + ")"};
      }
      continue;
    }
    const double* d = std::get_if<double>(&v);
    if (d == nullptr) return {false, c.field + " is " + fieldText(v) + ", not a number"};
    if ((c.min && !(*d >= *c.min)) || (c.max && !(*d <= *c.max))) {
      return {false, c.field + " is " + number(*d) + " (expected " + c.describe() + ")"};
    }
  }
  return {};
}

std::string PassRule::describe() const {
  std::string s;
  for (const PassCondition& c : conditions) s.append(s.empty() ? "" : ", ").append(c.describe());
  return s;
}

void load(const ConfigNode& node, PassRule& rule) {
  node.expectMap();
  rule.conditions.clear();
  for (const std::string& key : node.keys()) {
    const ConfigNode value = node.child(key);
    PassCondition c;
    c.field = key;
    if (value.isMap()) {
      value.optional("min", c.min);
      value.optional("max", c.max);
      if (!c.min && !c.max) value.fail("expected a map with min and/or max");
      if (c.min && c.max && *c.min > *c.max) value.fail("min is larger than max");
    } else if (value.isScalar()) {
      c.equals = scalarValue(value);
    } else {
      value.failExpected("true, false, a number, a string or {min, max}");
    }
    rule.conditions.push_back(std::move(c));
  }
}

}  // namespace walk::runner
