// Every input the fuzzer (tools/fuzz.sh) ever crashed on, kept in tests/fuzz/regressions: each must
// now load or be refused with an illum::Error naming the file. Under the sanitizer build a return
// of the old memory error fails the test.
#include "scene/SceneFile.hpp"
#include "util/Errors.hpp"

#include <gtest/gtest.h>
#include <filesystem>

namespace illum {
namespace {

TEST(FuzzRegressionTest, EveryFoundCrashLoadsOrFailsCleanly) {
  const std::filesystem::path dir =
      std::filesystem::path(ILLUM_SOURCE_DIR) / "tests/fuzz/regressions";
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() == ".md") continue;
    ++files;
    try {
      loadScene(entry.path());
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(entry.path().filename().string()), std::string::npos)
          << e.what();
    }
  }
  EXPECT_GT(files, 0);
}

}  // namespace
}  // namespace illum
