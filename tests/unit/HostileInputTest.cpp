// Generated bad glTF input, beyond the shared broken files: each mutation of a valid model is
// refused with an illum::Error that names the file and the fault (never a crash, a std::bad_alloc
// or a silent empty scene). The same files through `illum render` are in CliTest.
#include "scene/SceneFile.hpp"
#include "scene/SceneLimits.hpp"
#include "scene/StrictJson.hpp"
#include "support/Hostile.hpp"
#include "support/Models.hpp"
#include "util/Errors.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <chrono>
#include <fstream>

namespace illum::test {
namespace {

TEST(HostileInputTest, EveryGeneratedBadFileIsRefusedByName) {
  const auto cases = hostileGltfCases();
  ASSERT_GE(cases.size(), 10u);
  for (const HostileCase& c : cases) {
    SCOPED_TRACE(c.name);
    try {
      const Scene scene = loadScene(c.file);
      ADD_FAILURE() << c.file << " loaded (" << scene.meshes.size() << " meshes)";
    } catch (const Error& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find(c.file.filename().string()), std::string::npos) << message;
      EXPECT_NE(message.find(c.fault), std::string::npos)
          << "expected '" << c.fault << "' in: " << message;
    }
  }
}

// nlohmann's parser callback (which refused a key given twice) scanned the parent at every closing
// brace: 400,000 `{}` in a glTF's extras took 26-45 s, 800,000 over 120 s. Parsing is linear now,
// and a key given twice is still refused.
// The clock covers the loads and parses alone, not the writing of the inputs: 2.9 s of the 13 s the
// whole test takes under the sanitizers, which had come within 0.1 s of the bound.
TEST(HostileInputTest, LongFlatArraysParseInLinearTime) {
  const auto file = mutatedBox("flat-extras", [](nlohmann::json& j) {
    j["asset"]["extras"] = nlohmann::json::array();
    for (int i = 0; i < 400000; ++i) j["asset"]["extras"].push_back(nlohmann::json::object());
  });
  // A 1 MB key over 2,000 objects: the extensions walk built every path (11 s and 2.1 GB).
  const auto longKey = mutatedBox("long-key", [](nlohmann::json& j) {
    j[std::string(1 << 20, 'k')] = nlohmann::json::array();
    for (int i = 0; i < 2000; ++i) j[std::string(1 << 20, 'k')].push_back({{"a", {{"b", 1}}}});
  });
  std::string many = "[";
  for (int i = 0; i < 800000; ++i) many += i ? ",{}" : "{}";
  const auto start = std::chrono::steady_clock::now();
  EXPECT_FALSE(loadScene(file).meshes.empty());
  EXPECT_FALSE(loadScene(longKey).meshes.empty());
  EXPECT_EQ(parseStrictJson(many + "]").size(), 800000u);
  EXPECT_THROW(parseStrictJson(many + R"(,{"a": 1, "a": 2}])"), Error);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(seconds, 15.0);
}

// An image that no texture samples is neither judged nor kept: an EXT_texture_webp source beside
// its PNG fallback loads (the WebP is never read).
TEST(HostileInputTest, AnImageNoTextureSamplesIsNotRead) {
  const auto file = mutatedBox("webp-fallback", [](nlohmann::json& j) {
    j["extensionsUsed"] = {"EXT_texture_webp"};
    j["images"].push_back({{"uri", "fallback.webp"}, {"mimeType", "image/webp"}});
    j["textures"][0]["extensions"] = {{"EXT_texture_webp", {{"source", 1}}}};
  });
  std::ofstream(file.parent_path() / "fallback.webp") << "RIFF\x10\0\0\0WEBPVP8 junk";
  EXPECT_EQ(loadScene(file).textures.size(), 1u);
}

// The valid original loads: the failures above come from the mutations alone.
TEST(HostileInputTest, TheUnmutatedModelLoads) {
  EXPECT_FALSE(loadScene(hostileBase()).meshes.empty());
}

std::string errorOf(const std::filesystem::path& file, const LoadOptions& options = {}) {
  try {
    loadScene(file, options);
  } catch (const Error& e) {
    return e.what();
  }
  return "(loaded)";
}

// A hierarchy 10,000 deep is valid glTF: walked without recursion, it loads (it overflowed the
// stack).
TEST(HostileInputTest, ADeepNodeHierarchyLoads) {
  const auto file = mutatedBox("deep-hierarchy", [](nlohmann::json& j) {
    const int depth = 10000;
    j["nodes"] = nlohmann::json::array();
    for (int i = 0; i < depth; ++i)
      j["nodes"].push_back(
          i + 1 < depth ? nlohmann::json{{"children", {i + 1}}, {"translation", {0.001, 0, 0}}}
                        : nlohmann::json{{"mesh", 0}});
  });
  const Scene scene = loadScene(file);
  ASSERT_EQ(scene.instances.size(), 1u);
  EXPECT_NEAR(scene.instances[0].world[3].x, 9.999, 1e-3);  // every level's transform applied
}

// A far plane beyond float range is the infinite projection (it became +Inf, and a black image).
TEST(HostileInputTest, AFarPlaneBeyondFloatRangeIsInfinite) {
  const Scene scene =
      loadScene(mutatedBox("camera-zfar", [](nlohmann::json& j) { withCamera(j, 0.1, 1e39); }));
  ASSERT_TRUE(scene.camera);
  EXPECT_FALSE(scene.camera->zfar);
  EXPECT_FLOAT_EQ(scene.camera->znear, 0.1f);
}

// Sizes are known before reading: a 3 GB (sparse) file as the glTF, or as a buffer whose byteLength
// is 60, is refused in well under the time reading it would take (58 s measured before).
TEST(HostileInputTest, LargeFilesAreRefusedBeforeTheyAreRead) {
  const auto dir = hostileBase().parent_path().parent_path() / "large";
  std::filesystem::create_directories(dir);
  const auto big = dir / "big.gltf";
  std::ofstream(big).close();
  std::filesystem::resize_file(big, 3ull << 30);
  const auto buffer = mutatedBox("large-buffer", [](nlohmann::json& j) {
    j["buffers"][0]["byteLength"] = 60;
    j["bufferViews"] = nlohmann::json::array();
  });
  std::filesystem::resize_file(buffer.parent_path() / "BoxTextured0.bin", 2ull << 30);
  const auto start = std::chrono::steady_clock::now();
  EXPECT_NE(errorOf(big).find("3221225472 bytes, over the limit of 2147483648"), std::string::npos)
      << errorOf(big);
  EXPECT_NE(errorOf(buffer).find("2147483648 bytes, but its buffer's byteLength is 60"),
            std::string::npos)
      << errorOf(buffer);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 2.0);
  std::filesystem::remove(big);
  std::filesystem::remove(buffer.parent_path() / "BoxTextured0.bin");
}

// A relative URI may leave the model's folder ("../textures/x.png", as exporters and asset
// libraries write them) but never reach a file of /proc, /sys or /dev, which read as regular files.
TEST(HostileInputTest, RelativeUrisBesideTheFolderLoadButNotSystemFiles) {
  const auto original = hostileBase();
  const auto file = mutatedBox("outside-buffer", [](nlohmann::json& j) {
    j["buffers"][0]["uri"] = "../original/BoxTextured0.bin";
  });
  EXPECT_EQ(loadScene(file).triangleCount(), loadScene(original).triangleCount());
  std::string climb;
  for (int i = 0; i < 40; ++i) climb += "../";
  for (const char* system : {"proc/self/status", "sys/kernel/hostname", "dev/null"}) {
    const auto reaching = mutatedBox(
        "system-uri", [&](nlohmann::json& j) { j["images"][0]["uri"] = climb + system; });
    EXPECT_NE(errorOf(reaching).find(", not a scene's"), std::string::npos) << errorOf(reaching);
  }
}

// A FIFO named by a URI blocked forever: in the folder or beside it, it is refused as not a file,
// and never opened.
TEST(HostileInputTest, UrisNamingFifosAreRefusedWithoutOpeningThem) {
  const auto inside =
      mutatedBox("fifo-buffer", [](nlohmann::json& j) { j["buffers"][0]["uri"] = "fifo.bin"; });
  std::filesystem::remove(inside.parent_path() / "fifo.bin");
  ASSERT_EQ(::mkfifo((inside.parent_path() / "fifo.bin").c_str(), 0600), 0);
  EXPECT_NE(errorOf(inside).find("fifo.bin': not a regular file"), std::string::npos)
      << errorOf(inside);
  const auto outside = mutatedBox(
      "fifo-image", [](nlohmann::json& j) { j["images"][0]["uri"] = "../fifo-buffer/fifo.bin"; });
  EXPECT_NE(errorOf(outside).find("fifo.bin': not a regular file"), std::string::npos)
      << errorOf(outside);
}

// URIs resolve as RFC 3986 says (dot segments removed, so "sub/../x" needs no "sub"), against the
// folder of the file itself when the glTF is reached through a symbolic link.
TEST(HostileInputTest, UrisResolveLikeUrisAndAgainstALinkedFilesTarget) {
  const auto dotted = mutatedBox("dot-segments", [](nlohmann::json& j) {
    j["buffers"][0]["uri"] = "missing/../BoxTextured0.bin";
  });
  EXPECT_EQ(loadScene(dotted).triangleCount(), 12u);
  const auto dir = hostileBase().parent_path().parent_path() / "linked";
  std::filesystem::create_directories(dir);
  std::filesystem::remove(dir / "box.gltf");
  std::filesystem::create_symlink(hostileBase(), dir / "box.gltf");
  EXPECT_EQ(loadScene(dir / "box.gltf").triangleCount(), 12u);
}

// A zero (or denormal) scale hides a node, as glTF animations use it; its normals would have been
// NaN.
TEST(HostileInputTest, ANodeWithASingularTransformIsNotDrawn) {
  const Scene scene = loadScene(mutatedBox("zero-scale", [](nlohmann::json& j) {
    j["nodes"][1]["scale"] = {1, 1e-39, 1};
  }));
  EXPECT_TRUE(scene.instances.empty());
}

// The texel, vertex, triangle and byte budgets are per scene: the last unit that fits, then one
// more.
TEST(HostileInputTest, BudgetsHoldToTheirLimitAndRefuseOneMore) {
  SceneBudget budget;
  budget.texels(limits::kTexels - 1, "texels");
  budget.texels(1, "texels");
  EXPECT_THROW(budget.texels(1, "texels"), Error);
  budget.vertices(limits::kVertices, "vertices");
  EXPECT_THROW(budget.vertices(1, "vertices"), Error);
  EXPECT_THROW(budget.triangles(limits::kTriangles + 1, "triangles"), Error);
  try {
    budget.bytes(~std::uint64_t{0}, "'x.bin'");
    ADD_FAILURE() << "2^64 - 1 bytes passed";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "'x.bin': 18446744073709551615 more would pass the limit of 4294967296"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace illum::test
