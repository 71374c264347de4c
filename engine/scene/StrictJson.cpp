#include "scene/StrictJson.hpp"

#include "scene/SceneLimits.hpp"
#include "util/Errors.hpp"

#include <set>
#include <vector>

namespace illum {

namespace {

void checkDepth(const std::string& text) {
  int depth = 0;
  bool inString = false, escaped = false;
  for (const char c : text) {
    if (inString) {
      if (escaped)
        escaped = false;
      else if (c == '\\')
        escaped = true;
      else if (c == '"')
        inString = false;
    } else if (c == '"') {
      inString = true;
    } else if (c == '[' || c == '{') {
      if (++depth > limits::kJsonDepth)
        throw Error("JSON nested deeper than " + std::to_string(limits::kJsonDepth) + " levels");
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
}

// A SAX pass that refuses a key given twice in one object. nlohmann's parser callback would do it
// in the same pass, but its DOM builder then scans the parent for discarded values at every
// closing brace: quadratic in an array's length (400,000 `{}` took 30 s).
struct NoKeyTwice : nlohmann::json_sax<nlohmann::json> {
  std::vector<std::set<std::string>> keys;  // of each open object (an empty set per open array)
  std::string error;

  bool start_object(std::size_t) override { return keys.emplace_back(), true; }
  bool start_array(std::size_t) override { return keys.emplace_back(), true; }
  bool end_object() override { return keys.pop_back(), true; }
  bool end_array() override { return keys.pop_back(), true; }
  bool key(string_t& k) override {
    if (keys.back().insert(k).second) return true;
    error = "key " + excerpt(k) + " is given twice in one object";
    return false;
  }
  bool null() override { return true; }
  bool boolean(bool) override { return true; }
  bool number_integer(number_integer_t) override { return true; }
  bool number_unsigned(number_unsigned_t) override { return true; }
  bool number_float(number_float_t, const string_t&) override { return true; }
  bool string(string_t&) override { return true; }
  bool binary(binary_t&) override { return true; }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception& e) override {
    // "[json.exception.parse_error.101] parse error at line 1, ..."
    const std::string what = e.what();
    error = "not valid JSON: " +
            what.substr(what.find("] ") == std::string::npos ? 0 : what.find("] ") + 2);
    return false;
  }
};

}  // namespace

nlohmann::json parseStrictJson(const std::string& text) {
  using nlohmann::json;
  // A parsed DOM takes several times its text, and a .gltf's binary data belongs in its buffers.
  if (text.size() > limits::kJsonBytes)
    throw Error("JSON text of " + std::to_string(text.size()) + " bytes, over the limit of " +
                std::to_string(limits::kJsonBytes));
  checkDepth(text);
  NoKeyTwice check;
  if (!json::sax_parse(text, &check)) throw Error(check.error);
  return json::parse(text);  // valid, as the pass above found
}

}  // namespace illum
