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
uniform int uTextures;         // bit 0: base colour, bit 1: emissive (only with texcoords)
uniform float uAlphaCutoff;    // < 0: no alpha test
uniform int uDoubleSided;

layout(binding = UNIT_BASE_COLOR) uniform sampler2D uBaseColorTexture;
layout(binding = UNIT_EMISSIVE) uniform sampler2D uEmissiveTexture;

// The material's shading model, unless the command line overrides it for the whole scene.
int shadingModel() { return frame.options.x >= 0 ? frame.options.x : uModel; }
