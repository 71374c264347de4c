// The debug views show what they name: G-buffer channels decode to the material and geometry that
// were written, and the ambient, diffuse and specular views add up to the final image.
#include "gl/ReadPixels.hpp"
#include "passes/ThumbnailPass.hpp"
#include "render/Renderer.hpp"
#include "scene/SceneFile.hpp"
#include "support/Analytic.hpp"
#include "support/GlEnvironment.hpp"
#include "support/ImageCompare.hpp"
#include "support/Models.hpp"
#include "support/Scenes.hpp"

#include <cmath>

namespace illum::test {
namespace {

const Material kMaterial = glowingMaterial();  // kd (0.6, 0.5, 0.4), emissive (0.01, 0, 0.02)

class DebugViewGLTest : public GLTest {};

TEST_F(DebugViewGLTest, TermViewsSumToTheFinalImage) {
  const Scene scene = litPlane(kMaterial);
  auto hdr = [&](View v) { return renderHdr(scene, exactSettings(64, 48, v)); };
  const HdrImage final = hdr(View::Final), ambient = hdr(View::Ambient),
                 diffuse = hdr(View::Diffuse), specular = hdr(View::Specular);
  HdrImage sum = ambient;
  double specularEnergy = 0.0;
  for (std::size_t i = 0; i < sum.rgb.size(); ++i) {
    sum.rgb[i] += diffuse.rgb[i] + specular.rgb[i] + kMaterial.emissive[static_cast<int>(i % 3)];
    specularEnergy += specular.rgb[i];
  }
  EXPECT_GT(specularEnergy, 1.0);  // each view holds its own term, not nothing
  // Exact up to the emissive constant, which the G-buffer stores in half precision (0.02 ->
  // 0.020004).
  EXPECT_LE(compare(final, sum, 1e-4).maxAbs, 1e-4);
  // The ambient view is rho_a · La alone: kd (rho_a defaults to it) times the default 0.03 grey.
  EXPECT_NEAR(ambient.at(10, 10)[0], 0.6f * 0.03f, 1e-4);
  EXPECT_NEAR(ambient.at(10, 10)[1], 0.5f * 0.03f, 1e-4);
}

TEST_F(DebugViewGLTest, GBufferViewsDecodeTheirChannels) {
  const Scene scene = litPlane(kMaterial);
  auto ldr = [&](View v) { return renderLdr(scene, exactSettings(64, 48, v)); };
  // Normal (0, 0, 1) shown as n * 0.5 + 0.5.
  const auto normal = ldr(View::Normal);
  EXPECT_NEAR(normal.at(32, 24)[0], 128, 1);
  EXPECT_NEAR(normal.at(32, 24)[1], 128, 1);
  EXPECT_EQ(normal.at(32, 24)[2], 255);
  // Albedo shown with a 2.2 display gamma.
  const auto albedo = ldr(View::Albedo);
  EXPECT_NEAR(albedo.at(5, 5)[0], 255.0 * std::pow(0.6, 1 / 2.2), 1.5);
  EXPECT_NEAR(albedo.at(5, 5)[2], 255.0 * std::pow(0.4, 1 / 2.2), 1.5);
  // Every other view renders something without a GL error.
  for (View v : {View::Depth, View::Position, View::Material}) {
    const auto image = ldr(v);
    EXPECT_GT(*std::max_element(image.rgb.begin(), image.rgb.end()), 0) << toString(v);
  }
}

// The viewer's G-buffer strip (ThumbnailPass): tile k is channel view k read at every sixth pixel
// (the centre of each 6x6 block), and the frame around it is unchanged.
TEST_F(DebugViewGLTest, ThumbnailsAreTheChannelViewsAtASixthOfTheSize) {
  const Scene scene = loadScene(sample("spots.scene.json"));
  const int width = 120, height = 72;
  RenderSettings s = exactSettings(width, height);
  s.thumbnails = true;
  Renderer r(scene, s);
  r.render();
  const LdrImage strip = gl::readPixels<std::uint8_t>(
      r.resources().framebuffer({resource::kThumbnails}).id(), GL_COLOR_ATTACHMENT0, width, height);
  RenderSettings plain = s;
  plain.thumbnails = false;
  EXPECT_EQ(compare(r.readLdr(), renderLdr(scene, plain), 0).maxAbs, 0.0);
  for (std::size_t k = 0; k < ThumbnailPass::kViews.size(); ++k) {
    plain.view = ThumbnailPass::kViews[k];
    const LdrImage full = renderLdr(scene, plain);
    const auto tile = ThumbnailPass::tile(k, width, height);
    ASSERT_EQ(tile.width, width / ThumbnailPass::kScale);
    int worst = 0, lit = 0;
    for (int y = 0; y < tile.height; ++y)  // GL rows up from the bottom; image rows down
      for (int x = 0; x < tile.width; ++x) {
        const auto* t = strip.at(tile.x + x, height - 1 - (tile.y + y));
        const int fx = x * ThumbnailPass::kScale + 3, fy = y * ThumbnailPass::kScale + 3;
        const auto* f = full.at(fx, height - 1 - fy);
        for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(int(t[c]) - int(f[c])));
        lit += f[0] + f[1] + f[2] > 0;
      }
    EXPECT_EQ(worst, 0) << toString(plain.view);
    EXPECT_GT(lit, tile.width * tile.height / 4) << toString(plain.view) << " shows nothing";
  }
}

TEST_F(DebugViewGLTest, LightCountCountsOverlappingLights) {
  Scene scene = facingPlane(kMaterial, kPlaneDistance);
  // Three point lights that each cover the whole plane, and a directional light.
  for (int i = 0; i < 3; ++i)
    scene.lights.push_back({"p", pointLight({0.0f, 0.0f, -3.0f}, 1.0f, 100.0f)});
  scene.lights.push_back({"d", DirectionalLight{}});
  const HdrImage counts = renderHdr(scene, exactSettings(64, 48, View::LightCount));
  EXPECT_FLOAT_EQ(counts.at(32, 24)[0], 4.0f);
  const LdrImage heat = renderLdr(scene, exactSettings(64, 48, View::LightCount));
  EXPECT_GT(heat.at(32, 24)[0] + heat.at(32, 24)[1] + heat.at(32, 24)[2], 0);
}

}  // namespace
}  // namespace illum::test
