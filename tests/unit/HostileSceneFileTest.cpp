// Scene files as an attacker writes them, beyond the table of bad keys in SceneFileTest: JSON too
// deep to parse safely, files that are not files, a glTF repeated to fill the memory.
#include "scene/SceneFile.hpp"
#include "scene/StrictJson.hpp"
#include "support/Hostile.hpp"
#include "util/Errors.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <chrono>
#include <fstream>

namespace illum::test {
namespace {

namespace fs = std::filesystem;

fs::path folder() {
  const auto dir = fs::path(ILLUM_TEST_OUTPUT) / "hostile-scenes";
  fs::create_directories(dir);
  return dir;
}

fs::path write(const fs::path& file, const std::string& text) {
  std::ofstream(file, std::ios::binary) << text;
  return file;
}

std::string failure(const fs::path& file) {
  try {
    loadScene(file);
  } catch (const Error& e) {
    return e.what();
  }
  return "(loaded)";
}

// An unknown key of 20 MB was echoed whole in a 20 MB error line: messages name a value from a
// file by its start and size.
TEST(HostileSceneFileTest, HugeKeysAndValuesAreNamedNotEchoed) {
  const std::string key(20 << 20, 'k');
  const std::string keyError =
      failure(write(folder() / "huge-key.scene.json", "{\"" + key + "\": 1}"));
  EXPECT_NE(keyError.find("'kkkk"), std::string::npos) << keyError.substr(0, 300);
  EXPECT_NE(keyError.find("(20971520 bytes)"), std::string::npos) << keyError.substr(0, 300);
  EXPECT_LT(keyError.size(), 2000u);
  const std::string valueError =
      failure(write(folder() / "huge-value.scene.json", R"({"ambient": ")" + key + R"("})"));
  EXPECT_NE(valueError.find("ambient"), std::string::npos) << valueError.substr(0, 300);
  EXPECT_LT(valueError.size(), 2000u);
}

// A spot whose inner cone equals its outer (a hard edge, as the docs allow) was refused: inner was
// compared with outer rounded to float (0.7 > 0.699999988).
TEST(HostileSceneFileTest, ASpotWithEqualConesLoads) {
  for (const char* light :
       {R"({"type": "spot", "inner": 0.7, "outer": 0.7})",
        R"({"generate": "grid", "type": "spot", "count": 2, "inner": 0.7, "outer": 0.7})"}) {
    SCOPED_TRACE(light);
    const auto file =
        write(folder() / "equal-cones.scene.json",
              std::string(R"({"objects": [{"shape": "box"}], "lights": [)") + light + "]}");
    EXPECT_EQ(failure(file), "(loaded)");
  }
}

// 100,000 levels crashed tinygltf's recursive conversion and nlohmann's recursive dump; both kinds
// of JSON file are refused by a scan before any parser runs, directly and through a scene file.
TEST(HostileSceneFileTest, JsonNestedTooDeepIsRefusedBeforeParsing) {
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  const auto scene =
      write(folder() / "deep.scene.json", R"({"objects": [], "extra": )" + deep + "}");
  EXPECT_NE(failure(scene).find("deep.scene.json: JSON nested deeper than 64 levels"),
            std::string::npos)
      << failure(scene);
  const auto gltf =
      mutatedBox("deep-asset", [](nlohmann::json& j) { j["asset"]["extras"] = "@deep-array@"; });
  const auto including = write(gltf.parent_path() / "including.scene.json",
                               R"({"objects": [{"gltf": "deep-asset.gltf"}]})");
  const std::string what = failure(including);
  EXPECT_NE(what.find("including.scene.json: objects[0].gltf:"), std::string::npos) << what;
  EXPECT_NE(what.find("deep-asset.gltf: JSON nested deeper than 64 levels"), std::string::npos)
      << what;
}

// The bound is exact: 64 levels parse, 65 do not (brackets inside strings do not count).
TEST(HostileSceneFileTest, SixtyFourLevelsOfJsonParse) {
  const auto nested = [](int depth) {
    return std::string(depth, '[') + "\"[[{{\"" + std::string(depth, ']');
  };
  EXPECT_EQ(parseStrictJson(nested(64))[0].size(), 1u);
  try {
    parseStrictJson(nested(65));
    ADD_FAILURE() << "65 levels parsed";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("nested deeper than 64 levels"), std::string::npos)
        << e.what();
  }
}

// A FIFO blocked forever, a directory gave "basic_filebuf::underflow"; a huge file was read whole.
TEST(HostileSceneFileTest, OnlyRegularFilesOfBoundedSizeAreRead) {
  const auto fifo = folder() / "fifo.scene.json";
  fs::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const auto dir = folder() / "dir.scene.json";
  fs::create_directories(dir);
  const auto big = folder() / "big.scene.json";
  std::ofstream(big).close();
  fs::resize_file(big, 100u << 20);
  const auto start = std::chrono::steady_clock::now();
  EXPECT_NE(failure(fifo).find("cannot read '" + fifo.string() + "': not a regular file"),
            std::string::npos)
      << failure(fifo);
  EXPECT_NE(failure(dir).find("cannot read '" + dir.string() + "': is a directory"),
            std::string::npos)
      << failure(dir);
  EXPECT_NE(failure(big).find("104857600 bytes, over the limit of 67108864"), std::string::npos)
      << failure(big);
  const auto gltfDir = folder() / "dir.gltf";
  fs::create_directories(gltfDir);
  EXPECT_NE(failure(gltfDir).find("is a directory"), std::string::npos) << failure(gltfDir);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 2.0);
  fs::remove(big);
}

// Copies of a glTF share its meshes and textures (20 copies of WaterBottle took 3.3 GB); each copy
// is an instance, with its own copy of the file's lights.
TEST(HostileSceneFileTest, CopiesOfAGltfShareItsMeshesAndTextures) {
  const auto base = hostileBase();
  const Scene one = loadScene(base);
  const auto scene = write(base.parent_path() / "copies.scene.json", R"({"objects": [
      {"gltf": "original.gltf", "repeat": {"count": [20, 1, 50], "spacing": [2, 2, 2]}},
      {"gltf": "./original.gltf", "position": [0, 5, 0]}]})");
  const Scene many = loadScene(scene);
  EXPECT_EQ(many.meshes.size(), one.meshes.size());
  EXPECT_EQ(many.textures.size(), one.textures.size());
  EXPECT_EQ(many.materials.size(), one.materials.size());
  EXPECT_EQ(many.instances.size(), 1001 * one.instances.size());
  EXPECT_EQ(many.triangleCount(), 1001 * one.triangleCount());  // drawn per instance
}

}  // namespace
}  // namespace illum::test
