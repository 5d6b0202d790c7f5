#include "walk/runner/summary_fields.hpp"

#include <fstream>
#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>

#include "walk/core/error.hpp"

namespace walk::runner {

struct SummaryFields::Json {
  nlohmann::json value;
};

namespace {

// The node at a key path ("a.b[2].c"), nullptr if any step is missing.
const nlohmann::json* at(const nlohmann::json& root, const std::string& key_path) {
  const nlohmann::json* cur = &root;
  std::size_t i = 0;
  while (i < key_path.size()) {
    if (key_path[i] == '[') {
      const std::size_t close = key_path.find(']', i);
      if (close == std::string::npos || !cur->is_array()) return nullptr;
      const std::string digits = key_path.substr(i + 1, close - i - 1);
      if (digits.empty() || digits.size() > 9 ||
          digits.find_first_not_of("0123456789") != std::string::npos) {
        return nullptr;
      }
      const std::size_t index = std::stoul(digits);
      if (index >= cur->size()) return nullptr;
      cur = &(*cur)[index];
      i = close + 1;
    } else {
      if (key_path[i] == '.') ++i;
      const std::size_t end = key_path.find_first_of(".[", i);
      const std::string key = key_path.substr(i, end == std::string::npos ? end : end - i);
      if (key.empty() || !cur->is_object()) return nullptr;
      const auto it = cur->find(key);
      if (it == cur->end()) return nullptr;
      cur = &*it;
      i = end == std::string::npos ? key_path.size() : end;
    }
  }
  return cur;
}

}  // namespace

SummaryFields SummaryFields::load(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot open run summary '" + path + "'");
  std::ostringstream s;
  s << in.rdbuf();
  return parse(s.str(), path);
}

SummaryFields SummaryFields::parse(const std::string& text, const std::string& source) {
  SummaryFields f;
  f.source_ = source;
  auto json = std::make_shared<Json>();
  try {
    json->value = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw Error("run summary '" + source + "': not JSON: " + e.what());
  }
  if (!json->value.is_object()) throw Error("run summary '" + source + "': not a JSON object");
  f.json_ = std::move(json);
  return f;
}

FieldValue SummaryFields::field(const std::string& key_path) const {
  const nlohmann::json* v = at(json_->value, key_path);
  if (v == nullptr) return std::monostate{};
  if (v->is_boolean()) return v->get<bool>();
  if (v->is_number()) return v->get<double>();
  if (v->is_string()) return v->get<std::string>();
  return std::monostate{};
}

bool SummaryFields::has(const std::string& key_path) const {
  return at(json_->value, key_path) != nullptr;
}

std::optional<Eigen::Vector3d> SummaryFields::vector3(const std::string& key_path) const {
  const nlohmann::json* v = at(json_->value, key_path);
  if (v == nullptr || !v->is_array() || v->size() != 3) return std::nullopt;
  Eigen::Vector3d out;
  for (int i = 0; i < 3; ++i) {
    if (!(*v)[static_cast<std::size_t>(i)].is_number()) return std::nullopt;
    out(i) = (*v)[static_cast<std::size_t>(i)].get<double>();
  }
  return out;
}

std::optional<Eigen::Matrix2Xd> SummaryFields::points2(const std::string& key_path) const {
  const nlohmann::json* v = at(json_->value, key_path);
  if (v == nullptr || !v->is_array()) return std::nullopt;
  Eigen::Matrix2Xd out(2, static_cast<Eigen::Index>(v->size()));
  for (std::size_t k = 0; k < v->size(); ++k) {
    const nlohmann::json& p = (*v)[k];
    if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number()) {
      return std::nullopt;
    }
    out(0, static_cast<Eigen::Index>(k)) = p[0].get<double>();
    out(1, static_cast<Eigen::Index>(k)) = p[1].get<double>();
  }
  return out;
}

std::string SummaryFields::status() const {
  const FieldValue v = field("status");
  const std::string* s = std::get_if<std::string>(&v);
  return s != nullptr ? *s : std::string();
}

bool SummaryFields::survived(bool* derived) const {
  const FieldValue v = field("survived");
  if (const bool* b = std::get_if<bool>(&v)) {
    if (derived != nullptr) *derived = false;
    return *b;
  }
  if (derived != nullptr) *derived = true;
  return status() == "completed";
}

}  // namespace walk::runner
