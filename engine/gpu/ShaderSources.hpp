#pragma once
#include <map>
#include <string>
#include <string_view>

namespace illum {

// Every file under shaders/, by path relative to it; generated at build time
// (cmake/EmbedShaders.cmake).
const std::map<std::string, std::string_view>& shaderSources();

}  // namespace illum
