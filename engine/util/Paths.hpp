#pragma once
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string>

namespace illum {

// `file` absolute, with symbolic links and dot segments resolved as far as it exists (the rest
// lexically, as RFC 3986 removes dot segments).
inline std::filesystem::path canonicalPath(const std::filesystem::path& file) {
  std::error_code ec;
  const std::filesystem::path c =
      std::filesystem::weakly_canonical(std::filesystem::absolute(file, ec), ec);
  return ec ? file.lexically_normal() : c;
}

// A file name's extension in lower case, as the user means ".PNG" or ".Gltf": ".png", ".gltf".
inline std::string extensionOf(const std::filesystem::path& file) {
  std::string e = file.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
  return e;
}

// Whether canonical `file` lies in canonical `folder` or below it.
inline bool isInside(const std::filesystem::path& file, const std::filesystem::path& folder) {
  const std::filesystem::path relative = file.lexically_relative(folder);
  return !relative.empty() && *relative.begin() != "..";
}

}  // namespace illum
