// The sweep over the optional corpus (-DILLUM_ASSETS): every model in its gltf/ loads and renders
// on every path (and lighting technique), an animated one posed mid-motion, without a GL error or a
// non-finite pixel. Without a corpus, one case skips and says so.
#include "scene/GltfLoader.hpp"
#include "support/Analytic.hpp"
#include "support/GlEnvironment.hpp"
#include "support/ImageCompare.hpp"
#include "support/Models.hpp"

namespace illum::test {
namespace {

class ModelsGLTest : public GLTest, public ::testing::WithParamInterface<std::filesystem::path> {};

// One empty path stands for the missing corpus, so the suite has a case to skip with the reason.
std::vector<std::filesystem::path> corpusModels() {
  std::vector<std::filesystem::path> models = allModels();
  if (models.empty()) models.emplace_back();
  return models;
}

TEST_P(ModelsGLTest, RendersFinite) {
  if (GetParam().empty()) GTEST_SKIP() << kNoCorpus;
  Scene scene = loadGltf(GetParam());
  if (scene.lights.empty()) addTestLights(scene);
  // An animated model mid-motion: skins, morph targets and moving nodes on every path.
  double longest = 0.0;
  for (const Clip& clip : scene.animation.clips) longest = std::max(longest, clip.duration);
  animate(scene, static_cast<float>(0.37 * longest));
  const std::pair<RenderPath, Lighting> ways[] = {
      {RenderPath::Deferred, Lighting::Auto},      {RenderPath::Deferred, Lighting::Tiled},
      {RenderPath::Deferred, Lighting::Clustered}, {RenderPath::Forward, Lighting::Auto},
      {RenderPath::Gouraud, Lighting::Auto},       {RenderPath::GouraudFlat, Lighting::Auto}};
  for (const auto& [path, lighting] : ways) {
    RenderSettings s;
    s.width = 64;
    s.height = 48;
    s.path = path;
    s.lighting = lighting;
    const HdrImage hdr = renderHdr(scene, s);
    EXPECT_TRUE(allFinite(hdr)) << toString(path) << " " << toString(lighting);
    // Geometry was drawn: some pixel holds more than the black background.
    EXPECT_GT(*std::max_element(hdr.rgb.begin(), hdr.rgb.end()), 0.0f)
        << toString(path) << " " << toString(lighting);
  }
}

INSTANTIATE_TEST_SUITE_P(Corpus, ModelsGLTest, ::testing::ValuesIn(corpusModels()),
                         [](const auto& info) {
                           if (info.param.empty()) return std::string("NoCorpus");
                           std::string name =
                               info.param.parent_path().parent_path().filename().string() + "_" +
                               info.param.parent_path().filename().string();
                           for (char& ch : name)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return name;
                         });

}  // namespace
}  // namespace illum::test
