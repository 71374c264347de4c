#pragma once
#include <filesystem>
#include <string>

namespace illum::test {

// An empty folder under the test output folder (made anew each call).
std::filesystem::path freshFolder(const std::filesystem::path& relative);
// The bytes of `file` ("" if it cannot be read).
std::string contents(const std::filesystem::path& file);

}  // namespace illum::test
