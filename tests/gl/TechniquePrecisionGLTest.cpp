// Every deferred technique as exact as forward: on a normal-mapped plane lit by 16 point lights,
// the image each technique writes to an .exr (half floats) against the double reference of
// docs/lighting.md, in PSNR, with the default settings. Half-float G-buffer colours (11 bits) had
// cost the deferred techniques 5 dB, and 16 half-float additions the light volumes 15 dB.
#include "image/ImageMetrics.hpp"
#include "render/Renderer.hpp"
#include "support/Analytic.hpp"
#include "support/GlEnvironment.hpp"
#include "support/Scenes.hpp"

#include <glm/geometric.hpp>
#include <glm/gtc/packing.hpp>

#include <algorithm>
#include <cmath>

namespace illum::test {
namespace {

class TechniquePrecisionGLTest : public GLTest {};

TextureImage constantTexture(std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  std::vector<std::uint8_t> rgba;
  for (int i = 0; i < 16; ++i) rgba.insert(rgba.end(), {r, g, b, 255});
  return {"constant", 4, 4, std::make_shared<const std::vector<std::uint8_t>>(rgba), 0, 0, 0, 0};
}

// What an .exr of the frame holds.
HdrImage asHalfFloats(HdrImage image) {
  for (float& v : image.rgb) v = glm::unpackHalf1x16(glm::packHalf1x16(v));
  return image;
}

TEST_F(TechniquePrecisionGLTest, EveryDeferredTechniqueIsWithinThreeDecibelsOfForward) {
  const std::uint8_t r = 150, g = 110, b = 230;  // one tilted normal, as a normal map holds it
  const glm::dvec3 c = glm::dvec3(r, g, b) / 255.0;
  PlaneGeometry plane{glm::dvec3(0, 0, -kPlaneDistance), glm::dvec3(0, 0, 1)};
  plane.shading = glm::normalize(glm::dvec3(2.0 * c.x - 1.0, 2.0 * c.y - 1.0, 2.0 * c.z - 1.0));
  for (const ShadingModel model : {ShadingModel::Phong, ShadingModel::Pbr}) {
    Material m = shinyMaterial();
    m.model = model;
    m.normalTexture.texture = 0;
    Scene scene = facingPlane(m, kPlaneDistance);
    Primitive& p = scene.meshes[0].primitives[0];
    p.hasTexcoords = true;
    p.tangents.assign(p.vertices.size(), glm::vec4(1, 0, 0, 1));
    scene.textures.push_back(constantTexture(r, g, b));
    for (int i = 0; i < 16; ++i) {
      const float t = static_cast<float>(i), a = 0.7f * t;
      const glm::vec3 at(1.6f * std::cos(a), 1.1f * std::sin(a),
                         -kPlaneDistance + 0.6f + 0.05f * t);
      scene.lights.push_back({"light", pointLight(at, 0.4f + 0.05f * t, 2.5f)});
    }
    RenderSettings s = exactSettings(96, 72);
    s.hdrFormat = RenderSettings{}.hdrFormat;  // the default: what a user's .exr is made from
    const HdrImage reference = referenceImage(scene, s, plane);
    const double peak = *std::max_element(reference.rgb.begin(), reference.rgb.end());
    const auto psnr = [&](RenderPath path, Lighting lighting) {
      RenderSettings t = s;
      t.path = path, t.lighting = lighting;
      return compareImages(asHalfFloats(renderHdr(scene, t)), reference, peak).psnr;
    };
    // measured: phong 76.2 dB forward, 76.0 every deferred technique; pbr 85.7 and 85.4
    const double forward = psnr(RenderPath::Forward, Lighting::Volumes);
    EXPECT_GT(forward, 70.0) << toString(model);
    for (const Lighting l :
         {Lighting::Volumes, Lighting::Fullscreen, Lighting::Tiled, Lighting::Clustered})
      EXPECT_GT(psnr(RenderPath::Deferred, l), forward - 3.0)
          << toString(model) << " " << toString(l);
  }
}

}  // namespace
}  // namespace illum::test
