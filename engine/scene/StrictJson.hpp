#pragma once
#include <nlohmann/json.hpp>
#include <string>

namespace illum {

// Parses JSON text the way illum reads every JSON file (glTF and scene files). Refused with an
// Error: text over limits::kJsonBytes; nesting deeper than limits::kJsonDepth, found by a scan
// before any parser runs (tinygltf converts JSON recursively, and 100,000 levels overflow the
// stack), and a key given twice in one object (the parser would keep the last one silently), and
// text that is not JSON ("not valid JSON: " and where).
nlohmann::json parseStrictJson(const std::string& text);

}  // namespace illum
