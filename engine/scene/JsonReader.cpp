#include "scene/JsonReader.hpp"

#include "util/Errors.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>

namespace illum {

JsonObject::JsonObject(const nlohmann::json& value, std::string path, std::string file)
    : value_(value), path_(std::move(path)), file_(std::move(file)) {
  if (!value_.is_object())
    throw Error(file_ + ": " + (path_.empty() ? "the scene" : path_) + " must be an object");
}

namespace {
// A value as a message shows it: a 20 MB string is named by its start and size, not echoed.
std::string shown(const nlohmann::json& v) {
  const std::string text = v.dump();
  return text.size() <= 80 ? text
                           : text.substr(0, 80) + "... (" + std::to_string(text.size()) + " bytes)";
}
}  // namespace

void JsonObject::fail(const std::string& key, const std::string& what) const {
  const std::string name = key.size() <= 80 ? key : excerpt(key);
  throw Error(file_ + ": " + (path_.empty() ? "" : path_ + ".") + name + ": " + what);
}

const nlohmann::json* JsonObject::get(const std::string& key) const {
  used_.insert(key);
  const auto it = value_.find(key);
  return it == value_.end() ? nullptr : &*it;
}

std::optional<double> JsonObject::number(const std::string& key, double min, double max) const {
  const auto* v = get(key);
  if (!v) return std::nullopt;
  if (!v->is_number() || !std::isfinite(v->get<double>()) || v->get<double>() < min ||
      v->get<double>() > max)
    fail(key, fmt::format("expected a number in {}, got {}", rangeOf(min, max), shown(*v)));
  return v->get<double>();
}

std::optional<int> JsonObject::integer(const std::string& key, int min, int max) const {
  const auto* v = get(key);
  if (!v) return std::nullopt;
  if (!v->is_number_integer() || v->get<long long>() < min || v->get<long long>() > max)
    fail(key, fmt::format("expected a whole number in [{}, {}], got {}", min, max, shown(*v)));
  return v->get<int>();
}

std::optional<bool> JsonObject::boolean(const std::string& key) const {
  const auto* v = get(key);
  if (!v) return std::nullopt;
  if (!v->is_boolean()) fail(key, "expected true or false, got " + shown(*v));
  return v->get<bool>();
}

std::optional<std::string> JsonObject::string(const std::string& key,
                                              const std::vector<std::string>& allowed) const {
  const auto* v = get(key);
  if (!v) return std::nullopt;
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : "|") + a;
  if (!v->is_string())
    fail(key,
         "expected " + (allowed.empty() ? std::string("a string") : list) + ", got " + shown(*v));
  const auto s = v->get<std::string>();
  if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), s) == allowed.end())
    fail(key, "expected " + list + ", got " + shown(*v));
  return s;
}

std::optional<glm::vec3> JsonObject::vec3(const std::string& key, float min, float max) const {
  const auto* v = get(key);
  if (!v) return std::nullopt;
  bool ok = v->is_array() && v->size() == 3;
  glm::vec3 out(0.0f);
  for (std::size_t i = 0; ok && i < 3; ++i) {
    ok = (*v)[i].is_number() && std::isfinite((*v)[i].get<double>()) &&
         (*v)[i].get<double>() >= min && (*v)[i].get<double>() <= max;
    if (ok) out[static_cast<int>(i)] = (*v)[i].get<float>();
  }
  if (!ok)
    fail(key, fmt::format("expected [x, y, z] with numbers in {}, got {}", rangeOf(min, max),
                          shown(*v)));
  return out;
}

std::optional<glm::vec3> JsonObject::scalarOrVec3(const std::string& key, float min,
                                                  float max) const {
  if (const auto* v = get(key); v && v->is_number()) {
    const auto s = number(key, min, max);
    return glm::vec3(static_cast<float>(*s));
  }
  return vec3(key, min, max);
}

std::optional<JsonObject> JsonObject::object(const std::string& key) const {
  const auto* v = get(key);
  if (!v) return std::nullopt;
  return JsonObject(*v, (path_.empty() ? "" : path_ + ".") + key, file_);
}

std::vector<JsonObject> JsonObject::objects(const std::string& key) const {
  const auto* v = get(key);
  std::vector<JsonObject> out;
  if (!v) return out;
  if (!v->is_array()) fail(key, "expected an array of objects, got " + shown(*v));
  for (std::size_t i = 0; i < v->size(); ++i)
    out.emplace_back((*v)[i], fmt::format("{}{}[{}]", path_.empty() ? "" : path_ + ".", key, i),
                     file_);
  return out;
}

std::vector<std::pair<std::string, JsonObject>> JsonObject::members(const std::string& key) const {
  const auto* v = get(key);
  std::vector<std::pair<std::string, JsonObject>> out;
  if (!v) return out;
  if (!v->is_object()) fail(key, "expected an object of named objects");
  for (const auto& [name, value] : v->items())
    out.emplace_back(
        name, JsonObject(value, (path_.empty() ? "" : path_ + ".") + key + "." + name, file_));
  return out;
}

void JsonObject::finish() const {
  std::string known;
  for (const auto& k : used_) known += (known.empty() ? "" : ", ") + k;
  for (const auto& [key, value] : value_.items())
    if (!used_.count(key)) fail(key, "unknown key (expected one of: " + known + ")");
}

}  // namespace illum
