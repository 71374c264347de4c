// The deferred image equals the per-pixel forward image on real models: the two paths share the
// vertex shader, material code and lighting functions, and differ only in the G-buffer's precision
// (RGBA16F).
#include "scene/GltfLoader.hpp"
#include "support/Analytic.hpp"
#include "support/GlEnvironment.hpp"
#include "support/ImageCompare.hpp"
#include "support/Models.hpp"

namespace illum::test {
namespace {

enum class From {
  TestData,
  Samples,
  Corpus
};  // Corpus: only with -DILLUM_ASSETS (too large for tests/data)

struct Case {
  const char* name;
  From from;
  const char* file;
  bool ownLights;
  float exposure;
};

// Test listings (and so ctest's names and its list of skipped tests) show the file, not the
// struct's bytes.
void PrintTo(const Case& c, std::ostream* os) { *os << c.file; }

std::filesystem::path pathOf(const Case& c) {
  switch (c.from) {
    case From::TestData: return testData(c.file);
    case From::Samples: return sample(c.file);
    case From::Corpus: break;
  }
  return corpus() / c.file;
}

class DeferredForwardGLTest : public GLTest, public ::testing::WithParamInterface<Case> {};

LdrImage renderWith(const Scene& scene, RenderPath path, float exposure) {
  RenderSettings s;
  s.width = 192;
  s.height = 144;
  s.path = path;
  s.exposure = exposure;
  s.tonemap = ToneMap::Aces;
  return renderLdr(scene, s);
}

TEST_P(DeferredForwardGLTest, ImagesAgree) {
  const Case c = GetParam();
  if (c.from == From::Corpus && corpus().empty()) GTEST_SKIP() << kNoCorpus;
  Scene scene = loadGltf(pathOf(c));
  if (!c.ownLights) addTestLights(scene);
  const LdrImage deferred = renderWith(scene, RenderPath::Deferred, c.exposure);
  const LdrImage forward = renderWith(scene, RenderPath::Forward, c.exposure);
  const Difference d = compare(deferred, forward, 2);
  const Difference large = compare(deferred, forward, 8);
  // Half-float G-buffer rounding (normal, albedo, shininess: 2^-11 relative) moves a channel by a
  // level or two in 8 bits. Near a very bright light the terminator amplifies it: n·l off by 5e-4
  // times a radiance of 1e4 is visible, so a handful of pixels may differ more. Tolerance: at most
  // 0.5% of pixels off by more than 2 levels, at most 0.05% off by more than 8, mean difference
  // under 0.1 level.
  EXPECT_LE(d.fractionOver, 0.005) << "diff: " << writeDiff(deferred, forward, c.name);
  EXPECT_LE(large.fractionOver, 0.0005)
      << "worst " << d.maxAbs << " at " << d.worstX << "," << d.worstY
      << "; diff: " << writeDiff(deferred, forward, c.name);
  EXPECT_LE(d.meanAbs, 0.1);
  // Something was drawn and lit.
  EXPECT_GT(*std::max_element(forward.rgb.begin(), forward.rgb.end()), 100);
}

INSTANTIATE_TEST_SUITE_P(
    RealModels, DeferredForwardGLTest,
    ::testing::Values(Case{"Box", From::TestData, "gltf/Box/glTF/Box.gltf", false, 1.0f},
                      Case{"Duck", From::TestData, "gltf/Duck/glTF/Duck.gltf", false, 1.0f},
                      Case{"Suzanne", From::Corpus, "gltf/Suzanne/glTF/Suzanne.gltf", false, 1.0f},
                      Case{"LightsPunctualLamp", From::TestData,
                           "gltf/LightsPunctualLamp/glTF/LightsPunctualLamp.gltf", true, 0.03f},
                      Case{"NegativeScaleTest", From::TestData,
                           "gltf/NegativeScaleTest/glTF/NegativeScaleTest.gltf", false, 1.0f},
                      Case{"IridescenceSuzanne", From::TestData,
                           "gltf/IridescenceSuzanne/glTF/IridescenceSuzanne.gltf", true, 1.0f},
                      Case{"SpotAndSun", From::Samples, "spot_and_sun.gltf", true, 1.0f}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace illum::test
