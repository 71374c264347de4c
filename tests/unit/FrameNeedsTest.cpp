#include "frame/GBufferLayout.hpp"
#include "frame/ShaderVariants.hpp"
#include "render/Renderer.hpp"
#include "scene/Shapes.hpp"

#include <gtest/gtest.h>

namespace illum {
namespace {

// The needs follow the materials the primitives draw with: a primitive without a material uses the
// glTF default one (pbr, metallic 1: F0 = rho, and rho_a = rho where its diffuse is 0), even when
// every named material has ks = 0.
TEST(FrameNeedsTest, CountsTheMaterialsActuallyDrawn) {
  Material matte;
  matte.model = ShadingModel::Phong;
  matte.ks = glm::vec3(0.0f);
  Scene scene = shapeScene(makeSphere(4, 8, 0), matte, 3.0f);
  EXPECT_FALSE(FrameNeeds::of(scene).specular);
  EXPECT_FALSE(FrameNeeds::of(scene).ambient);
  EXPECT_FALSE(FrameNeeds::of(scene).emissive);
  // An unused material asks for nothing.
  Material glowing;
  glowing.emissive = glm::vec3(1.0f);
  glowing.ka = glm::vec3(0.5f);
  scene.materials.push_back(glowing);
  EXPECT_FALSE(FrameNeeds::of(scene).emissive);
  EXPECT_FALSE(FrameNeeds::of(scene).ambient);
  // pbr always reflects (F0 >= 0.04); a dielectric's rho_a is its diffuse colour, a metal's not.
  Material dielectric;
  dielectric.metallic = 0.0f;
  scene.materials[0] = dielectric;
  EXPECT_TRUE(FrameNeeds::of(scene).specular);
  EXPECT_FALSE(FrameNeeds::of(scene).ambient);
  scene.materials[0] = matte;
  scene.meshes[0].primitives.push_back(makeBox(-1));
  EXPECT_TRUE(FrameNeeds::of(scene).specular);
  EXPECT_TRUE(FrameNeeds::of(scene).ambient);
  // The model override decides the shading-model variants.
  EXPECT_EQ(FrameNeeds::of(scene, MODEL_TOON).models, 1u << MODEL_TOON);
}

// The variants are the scene's needs through the registry: a toon sphere under the default light
// compiles in toon and directional lights alone; the full set is every row.
// The G-buffer holds colours as 16-bit unorm square roots only where every colour a drawn material
// gives lies in [0, 1]; a scene-file kd past 1, or a metallic past 1 (rho_s past 1), keeps half
// floats.
TEST(FrameNeedsTest, UnormColoursOnlyWhereEveryColourIsInZeroToOne) {
  Material m;
  m.model = ShadingModel::Phong;
  m.kd = glm::vec3(0.2f, 1.0f, 0.5f);
  Scene scene = shapeScene(makeSphere(4, 8, 0), m, 3.0f);
  EXPECT_TRUE(FrameNeeds::of(scene).unitMaterials);
  const auto layout = [&] {
    return GBufferLayout::make(NormalEncoding::Octahedral16, PositionEncoding::Rgba32f,
                               FrameNeeds::of(scene));
  };
  EXPECT_EQ(layout().channels[0].format, static_cast<GLenum>(GL_RGBA16));
  EXPECT_NE(layout().defines().find("UNIT_MATERIALS"), std::string::npos);
  scene.materials[0].kd = glm::vec3(0.2f, 1.5f, 0.5f);
  EXPECT_FALSE(FrameNeeds::of(scene).unitMaterials);
  EXPECT_EQ(layout().channels[0].format, static_cast<GLenum>(GL_RGBA16F));
  EXPECT_EQ(layout().defines().find("UNIT_MATERIALS"), std::string::npos);
  scene.materials[0].kd.reset();
  scene.materials[0].metallic = 1.5f;
  EXPECT_FALSE(FrameNeeds::of(scene).unitMaterials);
  scene.materials[0].metallic = 0.5f;
  scene.materials[0].ka = glm::vec3(-0.1f);
  EXPECT_FALSE(FrameNeeds::of(scene).unitMaterials);
  EXPECT_FALSE(FrameNeeds::all().unitMaterials);
}

TEST(FrameNeedsTest, ShaderVariantsAreWhatTheSceneUses) {
  Material toon;
  toon.model = ShadingModel::Toon;
  Scene scene = shapeScene(makeSphere(4, 8, 0), toon, 3.0f);
  scene.lights = {Light{"sun", DirectionalLight{}}};
  const ShaderVariants v = ShaderVariants::of(FrameNeeds::of(scene));
  EXPECT_EQ(v.defines, (std::vector<std::string>{"HAS_TOON", "HAS_DIRECTIONAL"}));
  EXPECT_EQ(v.source(), "#define HAS_TOON\n#define HAS_DIRECTIONAL\n");
  const ShaderVariants all = ShaderVariants::of(FrameNeeds::all());
  EXPECT_EQ(all.defines.size(), ShaderVariants::registry().size());
  EXPECT_TRUE(all.has("HAS_NORMAL_MAPS"));
  EXPECT_FALSE(v.has("HAS_NORMAL_MAPS"));
}

// The default technique follows the light count: volumes for a few lights, tiles for many; a
// technique asked for by name is kept.
TEST(FrameNeedsTest, AutoLightingPicksTilesForManyLights) {
  constexpr std::size_t k = kLlvmpipeCrossovers.tiledFrom;
  EXPECT_EQ(lightingFor(Lighting::Auto, 0), Lighting::Volumes);
  EXPECT_EQ(lightingFor(Lighting::Auto, k - 1), Lighting::Volumes);
  EXPECT_EQ(lightingFor(Lighting::Auto, k), Lighting::Tiled);
  EXPECT_EQ(lightingFor(Lighting::Auto, 32 * k), Lighting::Tiled);
  for (const Lighting requested :
       {Lighting::Volumes, Lighting::Fullscreen, Lighting::Tiled, Lighting::Clustered})
    for (const std::size_t lights : {std::size_t{0}, k - 1, k, 32 * k})
      EXPECT_EQ(lightingFor(requested, lights), requested) << toString(requested) << " " << lights;
}

// The crossovers are the renderer's: llvmpipe's are measured, another's are llvmpipe's, said to be
// unmeasured; where a renderer's clustered crossover is set, Auto picks it from there.
TEST(FrameNeedsTest, AutoLightingFollowsTheRenderersCrossovers) {
  const Crossovers llvmpipe = crossoversOn("llvmpipe (LLVM 15.0.6, 256 bits)");
  EXPECT_TRUE(llvmpipe.measured);
  const Crossovers gpu = crossoversOn("NVIDIA H100/PCIe/SSE2");
  EXPECT_FALSE(gpu.measured);
  EXPECT_EQ(gpu.tiledFrom, llvmpipe.tiledFrom);
  const Crossovers clustered{16, 512, true};
  EXPECT_EQ(lightingFor(Lighting::Auto, 15, clustered), Lighting::Volumes);
  EXPECT_EQ(lightingFor(Lighting::Auto, 16, clustered), Lighting::Tiled);
  EXPECT_EQ(lightingFor(Lighting::Auto, 512, clustered), Lighting::Clustered);
}

// Volumes into a half-float target lose light where many overlap (ShadingExtremesGLTest): that, and
// only that, is warned about; `--hdr auto` (the default) sums volumes in fp32.
TEST(FrameNeedsTest, WarnsWhereHalfFloatVolumeSumsStall) {
  RenderSettings s;
  s.lighting = Lighting::Volumes;
  EXPECT_EQ(Renderer::accuracyWarning(s, 5000), nullptr);
  s.hdrFormat = GL_RGBA16F;
  EXPECT_NE(Renderer::accuracyWarning(s, Renderer::kHalfFloatVolumesLimit), nullptr);
  EXPECT_EQ(Renderer::accuracyWarning(s, Renderer::kHalfFloatVolumesLimit - 1), nullptr);
  s.hdrFormat = GL_RGBA32F;
  EXPECT_EQ(Renderer::accuracyWarning(s, 5000), nullptr);
  s.hdrFormat = GL_RGBA16F;
  s.lighting = Lighting::Auto;  // tiles at that count: fp32 sums
  EXPECT_EQ(Renderer::accuracyWarning(s, 5000), nullptr);
  s.lighting = Lighting::Volumes;
  s.path = RenderPath::Forward;
  EXPECT_EQ(Renderer::accuracyWarning(s, 5000), nullptr);
}

}  // namespace
}  // namespace illum
