// Texture filtering on a floor seen at a grazing angle: --anisotropy keeps a checkerboard's
// contrast where isotropic trilinear filtering (the glTF sampler's default) blurs it to grey.
#include "support/Analytic.hpp"
#include "support/GlEnvironment.hpp"
#include "support/Scenes.hpp"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace illum::test {
namespace {

class TextureFilteringGLTest : public GLTest {};

// A 64x64 checkerboard of 8-texel squares, black and white.
TextureImage checkerboard() {
  std::vector<std::uint8_t> rgba;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      const std::uint8_t v = ((x / 8 + y / 8) % 2) ? 255 : 0;
      rgba.insert(rgba.end(), {v, v, v, 255});
    }
  return {"checks", 64, 64, std::make_shared<const std::vector<std::uint8_t>>(rgba), 0, 0, 0, 0};
}

// The first row (from the top) where the floor shows: its far edge.
int horizon(const HdrImage& image) {
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      if (image.at(x, y)[0] > 0.05f) return y;
  return image.height;
}

// The standard deviation of the red channel over the four rows below the far edge: the farthest
// floor, where a pixel spans the most texels along the view.
double farContrast(const HdrImage& image, int top) {
  double sum = 0.0, squares = 0.0;
  int n = 0;
  for (int y = top; y < std::min(image.height, top + 4); ++y)
    for (int x = 0; x < image.width; ++x) {
      const double v = image.at(x, y)[0];
      sum += v, squares += v * v, ++n;
    }
  const double mean = sum / n;
  return std::sqrt(std::max(0.0, squares / n - mean * mean));
}

TEST_F(TextureFilteringGLTest, AnisotropyKeepsAGrazingFloorsContrast) {
  if (!GLAD_GL_ARB_texture_filter_anisotropic)
    GTEST_SKIP() << "this context has no anisotropic filtering";
  Material m = shinyMaterial();  // unlit: the emission is the texel
  m.ks = glm::vec3(0.0f);
  m.emissive = glm::vec3(1.0f);
  m.emissiveTexture.texture = 0;
  m.emissiveTexture.uvTransform =
      glm::mat3(glm::vec3(6, 0, 0), glm::vec3(0, 6, 0), glm::vec3(0, 0, 1));
  Scene scene = facingPlane(m, kPlaneDistance, 3.0f * kPlaneDistance);
  scene.defaultLight = false;
  scene.meshes[0].primitives[0].hasTexcoords = true;
  scene.textures.push_back(checkerboard());
  // tilted 87 degrees back about its centre, below the eye: a floor running away from the camera
  const glm::vec3 centre(0, -kPlaneDistance, -kPlaneDistance);
  scene.instances[0].world =
      glm::translate(glm::mat4(1.0f), centre) *
      glm::rotate(glm::mat4(1.0f), glm::radians(-87.0f), glm::vec3(1, 0, 0)) *
      glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, kPlaneDistance));
  RenderSettings s = exactSettings(160, 120);
  s.ambient = glm::vec3(0.0f);
  const HdrImage plain = renderHdr(scene, s);
  const int top = horizon(plain);
  ASSERT_LT(top, s.height * 3 / 4) << "the far floor is not in the image";
  const double isotropic = farContrast(plain, top);
  s.anisotropy = 16;
  const double anisotropic = farContrast(renderHdr(scene, s), top);
  RecordProperty("isotropic", std::to_string(isotropic));
  RecordProperty("anisotropic", std::to_string(anisotropic));
  // measured on llvmpipe: 0.112 against 0.179 (1.6x), the rows further in alike
  EXPECT_GT(anisotropic, 1.3 * isotropic) << isotropic << " against " << anisotropic;
}

}  // namespace
}  // namespace illum::test
