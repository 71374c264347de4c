// Every model in shared/assets/gltf loads and renders on both paths without a GL error or a non-finite pixel.
#include "scene/GltfLoader.hpp"
#include "support/Analytic.hpp"
#include "support/GlEnvironment.hpp"
#include "support/ImageCompare.hpp"
#include "support/Models.hpp"

namespace illum::test {
namespace {

class ModelsGLTest : public GLTest, public ::testing::WithParamInterface<std::filesystem::path> {};

TEST_P(ModelsGLTest, RendersFinite) {
  Scene scene = loadGltf(GetParam());
  if (scene.lights.empty()) addTestLights(scene);
  for (const RenderPath path : {RenderPath::Deferred, RenderPath::Forward}) {
    RenderSettings s;
    s.width = 64;
    s.height = 48;
    s.path = path;
    const HdrImage hdr = renderHdr(scene, s);
    EXPECT_TRUE(allFinite(hdr)) << toString(path);
    // Geometry was drawn: some pixel holds more than the black background.
    EXPECT_GT(*std::max_element(hdr.rgb.begin(), hdr.rgb.end()), 0.0f) << toString(path);
  }
}

INSTANTIATE_TEST_SUITE_P(SharedAssets, ModelsGLTest, ::testing::ValuesIn(allModels()), [](const auto& info) {
  std::string name = info.param.parent_path().parent_path().filename().string() + "_" + info.param.parent_path().filename().string();
  for (char& ch : name) if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return name;
});

}  // namespace
}  // namespace illum::test
