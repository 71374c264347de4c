#pragma once
#include <optional>
#include <string>
#include <vector>

namespace illum {

struct Scene;

// What the scene uses: a G-buffer channel nothing reads is left out, and the shaders are compiled
// only for the shading models and light types present (the reasons go to `illum info`).
struct FrameNeeds {
  bool specular = true;      // some material has a non-zero specular colour
  bool ambient = true;       // some material's rho_a differs from rho_d (extras.illum.ka)
  bool emissive = true;      // some material emits
  unsigned models = 7;       // bit MODEL_*: the shading models in use
  unsigned lightTypes = 7;   // bit LIGHT_*: the light types in the scene
  bool normalMaps = true;    // some primitive has a normal map and the tangents to orient it
  bool vertexColors = true;  // some primitive has COLOR_0
  bool texcoords1 = true;    // some primitive has TEXCOORD_1 (kept only where a material reads it)
  bool textureTransforms = true;  // some material's texture has a KHR_texture_transform
  bool metallicRoughness = true;  // some material has a metallicRoughnessTexture
  bool transparent = true;  // some primitive's material is BLEND: a TransparentPass, not a layout
                            // matter (so the full layout keeps the scene's)
  bool shadows = false;     // some light casts (ShadowLayout, set by the frame): a ShadowPass
  // every rho_d, rho_s and rho_a the materials give lies in [0, 1]: the G-buffer holds their
  // square roots in 16-bit unorm (2e-5 a step) instead of half floats (11 bits)
  bool unitMaterials = false;
  std::vector<std::string> reasons;
  // `modelOverride`: --model, which replaces every material's model.
  static FrameNeeds of(const Scene& scene, std::optional<int> modelOverride = std::nullopt);
  static FrameNeeds all();
};

}  // namespace illum
