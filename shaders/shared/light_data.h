// One definition of the data the lighting shaders read, compiled as C++ (engine) and as GLSL
// (shaders). Only vec4/mat4/ivec4 members: std140 and std430 then lay them out exactly as C++ does.
#ifdef __cplusplus
#pragma once
#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>
namespace illum::gpu {
using glm::ivec4;
using glm::mat4;
using glm::vec4;
#endif

#define LIGHT_DIRECTIONAL 0
#define LIGHT_POINT 1
#define LIGHT_SPOT 2

#define MODEL_PHONG 0
#define MODEL_BLINN_PHONG 1
#define MODEL_TOON 2
#define MODEL_PBR 3

// One punctual light in view space (storage buffer, std430).
struct GpuLight {
  vec4 positionRange;  // xyz: position; w: range (attenuation window and light-volume radius)
  vec4 directionType;  // xyz: unit direction the light shines along; w: LIGHT_* type
  vec4 radiance;       // rgb: colour x intensity; w: its first shadow map (ShadowLayout), -1: none
  vec4 spot;  // x: cone scale, y: cone offset, z: exponent, w: tan(outer) for the cone volume
};

// One layer of the shadow-map array (uniform block at BINDING_SHADOW_MAPS, ShadowPass): a
// cascade of a directional light, a spot's map or a cube face.
struct GpuShadowMap {
  mat4 viewToMap;  // camera view space to the map's clip space (orthographic or perspective)
  // x: a map texel's size in the world at clip w = 1 (w is 1 for orthographic maps, the distance
  // along the light's axis for perspective ones); y: the PCF kernel's radius in texels; z: the
  // normal offset in texels; w: on a light's first layer, its number of layers
  vec4 info;
  // x: a cascade's farthest view depth (the last one's, and other maps': unbounded); y: a
  // perspective map's near / far (0: orthographic), to make its depths linear (the shadow-maps
  // view)
  vec4 reach;
};

// Per-frame constants (uniform buffer, std140).
struct FrameData {
  mat4 projection;
  mat4 inverseProjection;  // rebuilds view-space positions from depth
  vec4 ambient;            // rgb: scene ambient La
  vec4 terms;     // weights of emissive, ambient, diffuse, specular (debug views isolate one)
  ivec4 options;  // x: shading-model override (-1: per material), y: toon specular on
};

#ifdef __cplusplus
static_assert(sizeof(GpuLight) == 64);
static_assert(sizeof(GpuShadowMap) == 96);
static_assert(sizeof(FrameData) == 2 * 64 + 3 * 16);
}  // namespace illum::gpu
#endif
