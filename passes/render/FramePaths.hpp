#pragma once
#include "frame/FramePlan.hpp"
#include "frame/ShaderVariants.hpp"
#include "scene/Scene.hpp"

#include <limits>
#include <memory>
#include <string_view>
#include <vector>

namespace illum {

// One frame as data: its G-buffer layout, its passes in order, and the plan they make. Built
// without a GL context, so `illum info` shows the same frame the renderer runs.
struct Frame {
  // what the frame runs at (frameSettings): its passes see these, not the command line's
  RenderSettings settings;
  FrameNeeds needs;  // what the scene uses, and why (`illum info`)
  GBufferLayout layout;
  ShaderVariants variants;  // what the shaders compile in, from `needs`
  ShadowLayout shadows;     // the lights that cast, and their maps
  Lighting lighting;        // the deferred technique, Auto resolved
  std::vector<std::unique_ptr<Pass>> passes;
  FramePlan plan;
};

// Where Auto changes technique, by point and spot light count, on one renderer (GL_RENDERER).
struct Crossovers {
  std::size_t tiledFrom, clusteredFrom;
  bool measured;  // on this renderer; else another's numbers stand in
};
// Measured on llvmpipe: volumes below 128 lights, tiles from there; clustered never won (its
// depth-free bins list 2-3x the pairs of the tiles' depth-bounded ones on many_lights).
inline constexpr Crossovers kLlvmpipeCrossovers{128, std::numeric_limits<std::size_t>::max(), true};
// Any renderer but llvmpipe gets llvmpipe's numbers, marked unmeasured: a GPU's are not known yet.
Crossovers crossoversOn(std::string_view renderer);
// The technique Lighting::Auto stands for with this many point and spot lights; others are kept.
// What a scene's frame lights with: lightingFor its bounded lights, except that the screen-tile
// techniques (tiled, clustered) need a perspective camera, their tile frusta meeting at the eye:
// under an orthographic one the frame lights by volumes.
Lighting sceneLighting(const Scene& scene, const RenderSettings& settings,
                       const Crossovers& at = kLlvmpipeCrossovers);
Lighting lightingFor(Lighting requested, std::size_t boundedLights,
                     const Crossovers& at = kLlvmpipeCrossovers);

// The settings a frame runs at, from the command line's: K times the output's size for
// --supersample K, and `--hdr auto` resolved: RGBA32F where light volumes add more than one light
// into the target, after the ambient term (each addition rounds to 11 bits in a half float: 16
// lights cost 15 dB against the reference, TechniquePrecisionGLTest), RGBA16F otherwise.
RenderSettings frameSettings(const Scene& scene, const RenderSettings& settings,
                             const Crossovers& at = kLlvmpipeCrossovers);

// The frame of the command line's settings. Auto picks by `crossovers` (the context's renderer's;
// llvmpipe's where there is no context, as for `illum info`).
Frame buildFrame(const Scene& scene, const RenderSettings& settings,
                 const Crossovers& crossovers = kLlvmpipeCrossovers);
// point and spot lights, which the volumes and tiles bound
std::size_t boundedLights(const Scene& scene);

}  // namespace illum
