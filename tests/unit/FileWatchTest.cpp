// The viewer's reload trigger (tools/viewer/FileWatch): an edit, a file that goes or comes back is
// seen once; nothing else is.
#include "support/Files.hpp"
#include "viewer/FileWatch.hpp"

#include <gtest/gtest.h>
#include <fstream>

namespace illum::viewer {
namespace {

namespace fs = std::filesystem;

TEST(FileWatchTest, SeesEachChangeOnce) {
  const fs::path dir = test::freshFolder("file-watch");
  const fs::path a = dir / "a.scene.json", b = dir / "b.bin";
  std::ofstream(a) << "{}";
  std::ofstream(b) << "1234";
  FileWatch watch({a, b});
  EXPECT_FALSE(watch.changed());
  std::ofstream(b) << "12345";  // a different size
  EXPECT_TRUE(watch.changed());
  EXPECT_FALSE(watch.changed());
  // the same size, a later time (as an editor's save within the same second may leave it)
  fs::last_write_time(a, fs::last_write_time(a) + std::chrono::seconds(2));
  EXPECT_TRUE(watch.changed());
  fs::remove(a);
  EXPECT_TRUE(watch.changed());
  EXPECT_FALSE(watch.changed());
  std::ofstream(a) << "{}";
  EXPECT_TRUE(watch.changed());
}

TEST(FileWatchTest, ShaderFilesAreTheSourcesUnderAFolder) {
  const auto files = FileWatch::shaderFiles(fs::path(ILLUM_SOURCE_DIR) / "shaders");
  const auto has = [&](const char* name) {
    return std::find(files.begin(), files.end(), fs::path(ILLUM_SOURCE_DIR) / "shaders" / name) !=
           files.end();
  };
  EXPECT_TRUE(has("tonemap.frag"));
  EXPECT_TRUE(has("common/material.glsl"));
  EXPECT_TRUE(has("shared/bindings.h"));
  EXPECT_TRUE(FileWatch::shaderFiles("/no/such/folder").empty());
}

}  // namespace
}  // namespace illum::viewer
