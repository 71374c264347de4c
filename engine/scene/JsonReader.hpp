#pragma once
#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace illum {

// Strict, typed reading of one JSON object of a scene file. Every error names the file, the key's
// path and what was expected; finish() rejects the keys nobody read (typos do not pass silently).
class JsonObject {
public:
  JsonObject(const nlohmann::json& value, std::string path, std::string file);

  bool has(const std::string& key) const { return value_.contains(key); }
  bool isObject(const std::string& key) const { return has(key) && value_[key].is_object(); }
  std::optional<double> number(const std::string& key, double min, double max) const;
  std::optional<int> integer(const std::string& key, int min, int max) const;
  std::optional<bool> boolean(const std::string& key) const;
  std::optional<std::string> string(const std::string& key,
                                    const std::vector<std::string>& allowed = {}) const;
  std::optional<glm::vec3> vec3(const std::string& key, float min = -1e30f,
                                float max = 1e30f) const;
  std::optional<JsonObject> object(const std::string& key) const;
  std::vector<JsonObject> objects(const std::string& key) const;  // an array of objects
  // an object of objects
  std::vector<std::pair<std::string, JsonObject>> members(const std::string& key) const;
  // A number or [x, y, z]: a uniform or per-axis scale, count, etc.
  std::optional<glm::vec3> scalarOrVec3(const std::string& key, float min, float max) const;

  void finish() const;
  [[noreturn]] void fail(const std::string& key, const std::string& what) const;
  const std::string& path() const { return path_; }
  const std::string& file() const { return file_; }

private:
  const nlohmann::json* get(const std::string& key) const;
  const nlohmann::json& value_;
  std::string path_, file_;
  mutable std::set<std::string> used_;
};

}  // namespace illum
