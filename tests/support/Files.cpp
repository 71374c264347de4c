#include "support/Files.hpp"

#include <fstream>

namespace illum::test {

std::filesystem::path freshFolder(const std::filesystem::path& relative) {
  const auto dir = std::filesystem::path(ILLUM_TEST_OUTPUT) / relative;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::string contents(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

}  // namespace illum::test
