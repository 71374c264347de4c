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

}  // namespace

nlohmann::json parseStrictJson(const std::string& text) {
  using nlohmann::json;
  // A parsed DOM takes several times its text, and a .gltf's binary data belongs in its buffers.
  if (text.size() > limits::kJsonBytes)
    throw Error("JSON text of " + std::to_string(text.size()) + " bytes, over the limit of " +
                std::to_string(limits::kJsonBytes));
  checkDepth(text);
  std::vector<std::set<std::string>> keys;  // of each open object (and an empty set per open array)
  const json::parser_callback_t noKeyTwice = [&](int, json::parse_event_t event, json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start:
      case json::parse_event_t::array_start: keys.emplace_back(); break;
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end: keys.pop_back(); break;
      case json::parse_event_t::key:
        if (!keys.back().insert(parsed.get<std::string>()).second)
          throw Error("key \"" + parsed.get<std::string>() + "\" is given twice in one object");
        break;
      case json::parse_event_t::value: break;
    }
    return true;
  };
  try {
    return json::parse(text, noKeyTwice);
  } catch (const json::exception& e) {
    // "[json.exception.parse_error.101] parse error at line 1, ..."
    const std::string what = e.what();
    throw Error("not valid JSON: " +
                what.substr(what.find("] ") == std::string::npos ? 0 : what.find("] ") + 2));
  }
}

}  // namespace illum
