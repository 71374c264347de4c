// A mesh material as per-draw uniforms, set by GpuScene::setMaterial (vertex and fragment stages).
#include "common/frame.glsl"

uniform vec4 uBaseColor;       // baseColorFactor, rgb replaced by kd when given
uniform vec3 uEmissive;
uniform float uMetallic;
uniform vec3 uKa;
uniform vec3 uKs;
uniform int uGiven;            // bit 0: ka given, bit 1: ks given
uniform float uShininess;      // clamped to [1, 10000]
uniform int uModel;
uniform float uToonBands;
uniform int uTextures;         // TEXTURE_* bits: what the draw samples (only with texcoords)
uniform int uVertexColors;     // the primitive has COLOR_0
uniform int uUvSets;           // TEXTURE_* bits: the slots that read TEXCOORD_1
uniform mat3 uUvTransforms[4];  // per SLOT_*: KHR_texture_transform
uniform float uNormalScale;    // normalTexture.scale
uniform float uOcclusionStrength;
uniform float uAlphaCutoff;    // < 0: no alpha test
uniform int uDoubleSided;

layout(binding = UNIT_BASE_COLOR) uniform sampler2D uBaseColorTexture;
layout(binding = UNIT_EMISSIVE) uniform sampler2D uEmissiveTexture;
layout(binding = UNIT_NORMAL_MAP) uniform sampler2D uNormalTexture;
layout(binding = UNIT_OCCLUSION) uniform sampler2D uOcclusionTexture;

// The material's shading model, unless the command line overrides it for the whole scene.
int shadingModel() { return frame.options.x >= 0 ? frame.options.x : uModel; }
