// The glTF material features beyond colour factors (normal maps, vertex colours, occlusion), each
// against the double-precision reference of docs/lighting.md on a plane facing the camera.
#include "support/Analytic.hpp"
#include "support/GlEnvironment.hpp"
#include "support/ImageCompare.hpp"
#include "support/Scenes.hpp"

#include <glm/geometric.hpp>

namespace illum::test {
namespace {

const PlaneGeometry kFacing{glm::dvec3(0, 0, -kPlaneDistance), glm::dvec3(0, 0, 1)};

// A 4x4 texture of one texel value.
TextureImage constantTexture(std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  std::vector<std::uint8_t> rgba;
  for (int i = 0; i < 16; ++i) rgba.insert(rgba.end(), {r, g, b, 255});
  return {"constant", 4, 4, std::make_shared<const std::vector<std::uint8_t>>(rgba), 0, 0, 0, 0};
}

double worstError(const Scene& scene, RenderSettings settings, const PlaneGeometry& plane,
                  RenderPath path) {
  settings.path = path;
  return relativeError(renderHdr(scene, settings), referenceImage(scene, settings, plane), 1e-3)
      .worst;
}

// Both per-pixel paths render `scene` as the reference renders `expected` (the same scene with the
// feature written out as plain factors), and the feature changes the image.
void expectRenderedAs(const Scene& scene, const Scene& expected, RenderSettings settings,
                      const char* what) {
  for (const RenderPath path : {RenderPath::Deferred, RenderPath::Forward}) {
    settings.path = path;
    const RelativeError e = relativeError(renderHdr(scene, settings),
                                          referenceImage(expected, settings, kFacing), 1e-3);
    EXPECT_LE(e.worst, referenceTolerance(path))
        << what << ", " << toString(path) << " at " << e.x << "," << e.y;
  }
  EXPECT_GT(worstError(scene, settings, kFacing, RenderPath::Forward), 0.05)
      << what << " must change the image";
}

class MaterialFeaturesGLTest : public GLTest {};

// A flat quad whose normal map holds one tilted normal shades like a quad tilted that way: the
// texel is linear (not sRGB), the scale tilts x and y, and the tangent's w flips the bitangent.
TEST_F(MaterialFeaturesGLTest, ConstantNormalMapEqualsATiltedPlane) {
  const std::uint8_t r = 170, g = 90, b = 220;
  for (const float w : {1.0f, -1.0f})
    for (const float scale : {0.5f, 1.0f}) {
      Material m = shinyMaterial();
      m.normalTexture.texture = 0;
      m.normalScale = scale;
      Scene scene = facingPlane(m, kPlaneDistance);
      Primitive& p = scene.meshes[0].primitives[0];
      p.hasTexcoords = true;
      p.tangents.assign(p.vertices.size(), glm::vec4(1, 0, 0, w));
      scene.textures.push_back(constantTexture(r, g, b));
      scene.lights.push_back(standardLight(LIGHT_POINT));
      scene.lights.push_back(
          {"key", directionalLight(glm::normalize(glm::vec3(0.4f, -0.3f, -1.0f)), 0.8f)});
      // m in tangent space, then t = +x, b = cross(n0, t) w = +y w, n0 = +z (the view is the world)
      const glm::dvec3 c = glm::dvec3(r, g, b) / 255.0;
      const glm::dvec3 mapped = glm::normalize(
          glm::dvec3((2.0 * c.x - 1.0) * scale, (2.0 * c.y - 1.0) * scale, 2.0 * c.z - 1.0));
      PlaneGeometry tilted = kFacing;
      tilted.shading = glm::normalize(glm::dvec3(mapped.x, mapped.y * w, mapped.z));
      const RenderSettings settings = exactSettings(64, 48);
      for (const RenderPath path : {RenderPath::Deferred, RenderPath::Forward})
        EXPECT_LE(worstError(scene, settings, tilted, path), referenceTolerance(path))
            << toString(path) << " w " << w << " scale " << scale;
      // Not vacuous: the untilted plane is far from this image.
      EXPECT_GT(worstError(scene, settings, kFacing, RenderPath::Forward), 0.05);
    }
}

// COLOR_0 multiplies the base colour (and so rho_a and the derived rho_s with it).
TEST_F(MaterialFeaturesGLTest, VertexColoursMultiplyTheBaseColour) {
  Material m = shinyMaterial();
  m.kd.reset();  // rho_d from the base colour, and rho_s derived from it
  m.ks.reset();
  m.baseColor = glm::vec4(0.8f, 0.6f, 0.5f, 1.0f);
  Scene scene = facingPlane(m, kPlaneDistance);
  const glm::vec4 color(0.25f, 0.5f, 0.9f, 1.0f);
  Primitive& p = scene.meshes[0].primitives[0];
  p.colors.assign(p.vertices.size(), color);
  scene.lights.push_back(standardLight(LIGHT_SPOT));
  Scene expected = scene;
  expected.materials[0].baseColor *= color;
  RenderSettings settings = exactSettings(64, 48);
  settings.ambient = glm::vec3(0.2f);
  expectRenderedAs(scene, expected, settings, "the colour");
}

// Occlusion (red channel o, strength k) scales the ambient term only: rho_a (1 + k (o - 1)).
TEST_F(MaterialFeaturesGLTest, OcclusionScalesOnlyTheAmbientTerm) {
  const std::uint8_t o = 64;
  const float strength = 0.75f;
  Material m = shinyMaterial();
  m.occlusionTexture.texture = 0;
  m.occlusionStrength = strength;
  Scene scene = facingPlane(m, kPlaneDistance);
  scene.meshes[0].primitives[0].hasTexcoords = true;
  scene.textures.push_back(constantTexture(o, 255, 255));
  scene.lights.push_back(standardLight(LIGHT_POINT));
  Scene expected = scene;
  const float factor = 1.0f + strength * (static_cast<float>(o) / 255.0f - 1.0f);
  expected.materials[0].ka = m.diffuseFactor() * factor;
  RenderSettings settings = exactSettings(64, 48);
  settings.ambient = glm::vec3(0.5f);
  expectRenderedAs(scene, expected, settings, "occlusion");
}

// metallicRoughnessTexture scales metallic by its blue and roughness by its green, for every
// model: pbr's F0, c_diff and alpha, and the Phong family's default rho_s and shininess, per pixel
// as the reference derives them from the factors (a swapped channel or an sRGB decode would miss).
TEST_F(MaterialFeaturesGLTest, MetallicRoughnessTextureScalesTheFactors) {
  const std::uint8_t g = 128, b = 64;
  for (const ShadingModel model : {ShadingModel::Pbr, ShadingModel::Phong}) {
    Material m;
    m.model = model;
    m.baseColor = {0.7f, 0.5f, 0.3f, 1.0f};
    m.metallic = 0.8f;
    m.roughness = 0.9f;
    m.metallicRoughnessTexture.texture = 0;
    Scene scene = facingPlane(m, kPlaneDistance);
    scene.meshes[0].primitives[0].hasTexcoords = true;
    scene.textures.push_back(constantTexture(255, g, b));
    scene.lights.push_back(standardLight(LIGHT_POINT));
    Scene expected = scene;
    expected.materials[0].metallic = m.metallic * static_cast<float>(b) / 255.0f;
    expected.materials[0].roughness = m.roughness * static_cast<float>(g) / 255.0f;
    expectRenderedAs(scene, expected, exactSettings(64, 48), toString(model));
  }
}

// A 2x2 texture (nearest) of four values, linear (an occlusion map); texel (1, 0), the top
// right, holds 120 in red, the others 250, 20 and 200.
TextureImage quadrants() {
  return {"quadrants",
          2,
          2,
          std::make_shared<const std::vector<std::uint8_t>>(std::vector<std::uint8_t>{
              250, 0, 0, 255, 120, 0, 0, 255, 20, 0, 0, 255, 200, 0, 0, 255}),
          GL_NEAREST,
          GL_NEAREST,
          0,
          0};
}

// The UVs a texture reads, after KHR_texture_transform or from TEXCOORD_1: each case maps the whole
// quad onto texel (1, 0), so the ambient term is occluded by exactly that texel.
TEST_F(MaterialFeaturesGLTest, TextureTransformsAndTheSecondUvSetChooseTheTexel) {
  Material m = shinyMaterial();
  m.occlusionTexture.texture = 0;
  Scene expected = facingPlane(m, kPlaneDistance);
  expected.materials[0].occlusionTexture = {};
  expected.materials[0].ka = m.diffuseFactor() * (120.0f / 255.0f);
  expected.lights.push_back(standardLight(LIGHT_POINT));
  RenderSettings settings = exactSettings(48, 32);
  settings.ambient = glm::vec3(0.6f);
  for (const bool secondSet : {false, true}) {
    Material textured = m;
    if (secondSet)
      textured.occlusionTexture.texCoord = 1;
    else  // scale 0, then an offset into the texel
      textured.occlusionTexture.uvTransform = glm::mat3(0, 0, 0, 0, 0, 0, 0.75f, 0.25f, 1);
    Scene scene = facingPlane(textured, kPlaneDistance);
    Primitive& p = scene.meshes[0].primitives[0];
    p.hasTexcoords = true;
    if (secondSet) p.texcoords1.assign(p.vertices.size(), glm::vec2(0.75f, 0.25f));
    scene.textures.push_back(quadrants());
    scene.lights = expected.lights;
    expectRenderedAs(scene, expected, settings, secondSet ? "TEXCOORD_1" : "the transform");
  }
}

}  // namespace
}  // namespace illum::test
