// What GpuScene draws with, compiled as C++ (engine) and as GLSL (shaders): the view a pass draws
// from, and a material's parameters. Only vec4/mat4/ivec4 members, so std140 lays them out as C++.
#ifdef __cplusplus
#pragma once
#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>
namespace illum::gpu {
using glm::ivec4;
using glm::mat4;
using glm::vec4;
#endif

// The projection of the pass that draws (the camera's, or a light's for a shadow map): uniform
// block at BINDING_VIEW, set by GpuScene::draw. The model-view matrix is per draw (uModelView).
struct ViewData {
  mat4 projection;
};

// One material, uploaded once per scene (uniform block at BINDING_MATERIAL, bound per draw).
struct GpuMaterial {
  vec4 baseColor;         // baseColorFactor, rgb replaced by kd when given
  vec4 emissiveMetallic;  // rgb: emissiveFactor; w: metallicFactor
  vec4 ka;                // rgb: ka; w: 1 where given (else rho_a = rho_d)
  vec4 ks;                // rgb: ks; w: 1 where given (else from rho_d and metallic)
  vec4
      shading;  // x: shininess in [1, 10000], y: toon bands, z: normal scale, w: occlusion strength
  // x: alpha cutoff (< 0: no alpha test); y: roughnessFactor; z: 1 where the shininess is given
  // (else derived from the roughness, per pixel where a texture varies it)
  vec4 alphaRoughness;
  ivec4 flags;           // x: MODEL_*, y: double-sided
  mat4 uvTransforms[5];  // per SLOT_*: KHR_texture_transform, in the upper-left 3x3
};

#ifdef __cplusplus
static_assert(sizeof(ViewData) == 64);
static_assert(sizeof(GpuMaterial) == 7 * 16 + 5 * 64);
}  // namespace illum::gpu
#endif
