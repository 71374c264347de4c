// A mesh material: its parameters (GpuMaterial, uploaded once per scene, the block bound per draw
// by GpuScene::draw), what the draw's primitive brings (uDraw), and its textures.
#include "common/frame.glsl"
#include "shared/draw_data.h"

layout(std140, binding = BINDING_MATERIAL) uniform MaterialBlock { GpuMaterial material; };
// x: TEXTURE_* bits, what the draw samples (only with the UVs they read); y: the primitive has
// COLOR_0; z: TEXTURE_* bits, the slots that read TEXCOORD_1
uniform ivec4 uDraw;

layout(binding = UNIT_BASE_COLOR) uniform sampler2D uBaseColorTexture;
layout(binding = UNIT_EMISSIVE) uniform sampler2D uEmissiveTexture;
layout(binding = UNIT_NORMAL_MAP) uniform sampler2D uNormalTexture;
layout(binding = UNIT_OCCLUSION) uniform sampler2D uOcclusionTexture;
layout(binding = UNIT_METALLIC_ROUGHNESS) uniform sampler2D uMetallicRoughnessTexture;

// pbr's alpha: roughness clamped to [0.03, 1], squared (docs/lighting.md, "The glTF model").
float pbrAlpha(float roughness) {
  float r = clamp(roughness, 0.03, 1.0);
  return r * r;
}

// The Phong family's shininess from roughness, as Material::specularExponent.
float shininessFromRoughness(float roughness) {
  float a = pbrAlpha(roughness);
  return clamp(2.0 / (a * a) - 2.0, 1.0, 10000.0);
}

// The material's shading model, unless the command line overrides it for the whole scene.
int shadingModel() { return frame.options.x >= 0 ? frame.options.x : material.flags.x; }
bool doubleSided() { return material.flags.y != 0; }
bool vertexColors() { return uDraw.y != 0; }
