// Golden images: a change that alters what the engine draws shows up here, with a diff image
// written next to the test output. Regenerate on purpose with tools/update-goldens.sh, and look at
// the result.
#include "scene/GltfLoader.hpp"
#include "support/Analytic.hpp"
#include "support/GlEnvironment.hpp"
#include "support/ImageCompare.hpp"
#include "support/Models.hpp"

#include <cstdlib>

namespace illum::test {
namespace {

struct Golden {
  const char* name;
  std::filesystem::path scene;
  RenderSettings settings;
};

RenderSettings sized(int w, int h) {
  RenderSettings s;
  s.width = w;
  s.height = h;
  return s;
}

std::vector<Golden> goldens() {
  RenderSettings lamp = sized(128, 128);
  lamp.exposure = 0.03f;
  lamp.tonemap = ToneMap::Aces;
  RenderSettings toon = sized(192, 128);
  toon.model = ShadingModel::Toon;
  RenderSettings heat = sized(192, 128);
  heat.view = View::LightCount;
  return {
      {"spot_and_sun", sample("spot_and_sun.gltf"), sized(192, 128)},
      {"spot_and_sun_toon", sample("spot_and_sun.gltf"), toon},
      {"lamp_aces", testData("gltf/LightsPunctualLamp/glTF/LightsPunctualLamp.gltf"), lamp},
      {"lamp_light_count", testData("gltf/LightsPunctualLamp/glTF/LightsPunctualLamp.gltf"), [] {
         RenderSettings s = sized(128, 128);
         s.view = View::LightCount;
         return s;
       }()}};
}

class GoldenGLTest : public GLTest, public ::testing::WithParamInterface<Golden> {};

TEST_P(GoldenGLTest, MatchesGoldenImage) {
  const Golden& g = GetParam();
  const LdrImage actual = renderLdr(loadGltf(g.scene), g.settings);
  const std::filesystem::path file =
      std::filesystem::path(ILLUM_SOURCE_DIR) / "tests/golden" / (std::string(g.name) + ".png");
  if (std::getenv("ILLUM_UPDATE_GOLDENS")) {
    writePng(actual, file);
    GTEST_SKIP() << "wrote " << file;
  }
  ASSERT_TRUE(std::filesystem::exists(file)) << file << " is missing: run tools/update-goldens.sh";
  const LdrImage golden = readPng(file);
  // llvmpipe versions differ in the last bit of pow/exp2 and in texture filtering: allow 2 levels
  // on any pixel, and 0.2% of pixels beyond that (silhouettes and band edges).
  const Difference d = compare(actual, golden, 2);
  EXPECT_LE(d.fractionOver, 0.002) << "max " << d.maxAbs << " at " << d.worstX << "," << d.worstY
                                   << "; diff: " << writeDiff(actual, golden, g.name);
}

INSTANTIATE_TEST_SUITE_P(Images, GoldenGLTest, ::testing::ValuesIn(goldens()),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace illum::test
