#include "render/FramePaths.hpp"

#include "gpu/LightList.hpp"
#include "passes/ClusteredLightingPass.hpp"
#include "passes/DebugViewPass.hpp"
#include "passes/EdgeFilterPass.hpp"
#include "passes/ExposurePass.hpp"
#include "passes/ForwardGouraudPass.hpp"
#include "passes/ForwardPhongPass.hpp"
#include "passes/FullscreenLightingPass.hpp"
#include "passes/GBufferPass.hpp"
#include "passes/LightBinPass.hpp"
#include "passes/LightingPass.hpp"
#include "passes/ShadowPass.hpp"
#include "passes/SupersamplePass.hpp"
#include "passes/ThumbnailPass.hpp"
#include "passes/TiledLightingPass.hpp"
#include "passes/ToneMapPass.hpp"
#include "passes/TransparentPass.hpp"

#include <fmt/format.h>
#include <set>

namespace illum {

namespace {

using Passes = std::vector<std::unique_ptr<Pass>>;

template <class... P>
void append(Passes& frame) {
  (frame.push_back(std::make_unique<P>()), ...);
}

// The frame of every path, in execution order: the one place a pass joins a frame.
Passes passesOf(const RenderSettings& s, Lighting lighting, const FrameNeeds& needs) {
  Passes frame;
  if (needs.shadows) append<ShadowPass>(frame);
  switch (s.path) {
    case RenderPath::Deferred:
      if (lighting == Lighting::Tiled || lighting == Lighting::Clustered) {
        const bool tiled = lighting == Lighting::Tiled;
        append<GBufferPass>(frame);
        frame.push_back(std::make_unique<LightBinPass>(tiled ? kTileBins : kClusterBins));
        if (tiled)
          append<TiledLightingPass>(frame);
        else
          append<ClusteredLightingPass>(frame);
      } else if (lighting == Lighting::Fullscreen)
        append<GBufferPass, FullscreenLightingPass>(frame);
      else
        append<GBufferPass, LightingPass>(frame);
      break;
    case RenderPath::Forward: append<ForwardPhongPass>(frame); break;
    case RenderPath::Gouraud:
    case RenderPath::GouraudFlat: append<ForwardGouraudPass>(frame); break;
  }
  // Blended surfaces are radiance over the lit image: not in the G-buffer, so in no channel view.
  if (needs.transparent && !s.gbufferView()) append<TransparentPass>(frame);
  if (s.gbufferView()) {
    append<DebugViewPass>(frame);
  } else {
    if (s.supersample > 1) append<SupersamplePass>(frame);
    if (s.autoExposure) append<ExposurePass>(frame);
    append<ToneMapPass>(frame);
  }
  if (s.edgeFiltered()) append<EdgeFilterPass>(frame);
  if (s.thumbnails && s.path == RenderPath::Deferred) append<ThumbnailPass>(frame);
  return frame;
}

FrameNeeds needsOf(const Scene& scene, const RenderSettings& s, const ShadowLayout& shadows) {
  const auto model = s.model ? std::optional<int>(static_cast<int>(*s.model)) : std::nullopt;
  FrameNeeds needs = FrameNeeds::of(scene, model);
  if (s.fullGBuffer) {
    // Every channel and variant, but a pass only for what the scene draws.
    const bool transparent = needs.transparent, unit = needs.unitMaterials;
    needs = FrameNeeds::all();
    needs.transparent = transparent;
    needs.unitMaterials = unit;  // a property of the values, not a channel
  }
  needs.shadows = !shadows.casters.empty();
  needs.reasons.push_back(needs.shadows ? fmt::format("ShadowPass: {} lights cast ({} map layers)",
                                                      shadows.casters.size(), shadows.layers)
                          : s.shadows.enabled ? std::string("no ShadowPass: no light casts shadows")
                                              : std::string("no ShadowPass: --shadows off"));
  for (const auto& d : shadows.dropped) needs.reasons.push_back(d);
  return needs;
}

std::size_t sceneBytes(const Scene& scene) {
  std::size_t bytes = 0;
  for (const auto& m : scene.meshes)
    for (const auto& p : m.primitives)
      bytes += p.vertices.size() * sizeof(Vertex) + p.indices.size() * sizeof(std::uint32_t);
  std::set<const void*> images;  // textures may share one
  for (const auto& t : scene.textures)
    if (t.rgba && images.insert(t.rgba.get()).second) bytes += t.rgba->size() * 4 / 3;  // mipmaps
  return bytes;
}

}  // namespace

Crossovers crossoversOn(std::string_view renderer) {
  Crossovers c = kLlvmpipeCrossovers;
  c.measured = renderer.find("llvmpipe") != std::string_view::npos;
  return c;
}

// Volumes win with a few lights, tiles once their fixed cost (depth bounds, culling) is repaid.
Lighting lightingFor(Lighting requested, std::size_t boundedLights, const Crossovers& at) {
  if (requested != Lighting::Auto) return requested;
  if (boundedLights >= at.clusteredFrom) return Lighting::Clustered;
  return boundedLights >= at.tiledFrom ? Lighting::Tiled : Lighting::Volumes;
}

std::size_t boundedLights(const Scene& scene) {
  std::size_t n = 0;
  for (const auto& l : scene.lights) n += LightList::volumeOf(l) != LightList::Volume::Fullscreen;
  return n;
}

Lighting sceneLighting(const Scene& scene, const RenderSettings& settings, const Crossovers& at) {
  const Lighting l = lightingFor(settings.lighting, boundedLights(scene), at);
  const bool orthographic = scene.camera && scene.camera->ymag;
  return orthographic && (l == Lighting::Tiled || l == Lighting::Clustered) ? Lighting::Volumes : l;
}

RenderSettings frameSettings(const Scene& scene, const RenderSettings& settings,
                             const Crossovers& at) {
  RenderSettings s = settings;
  s.width *= s.supersample;
  s.height *= s.supersample;
  if (s.hdrFormat == kHdrAuto) {
    const bool volumes = s.path == RenderPath::Deferred && !s.gbufferView() &&
                         sceneLighting(scene, s, at) == Lighting::Volumes;
    // each light is one more addition into the target, after the ambient term's write
    s.hdrFormat = volumes && scene.lights.size() > 1 ? GL_RGBA32F : GL_RGBA16F;
  }
  return s;
}

Frame buildFrame(const Scene& scene, const RenderSettings& commandLine,
                 const Crossovers& crossovers) {
  Frame f;
  f.settings = frameSettings(scene, commandLine, crossovers);
  const RenderSettings& settings = f.settings;
  f.shadows = ShadowLayout::of(scene.lights, settings.shadows);
  f.needs = needsOf(scene, settings, f.shadows);
  f.lighting = sceneLighting(scene, settings, crossovers);
  f.layout = GBufferLayout::make(settings.normals, settings.positions, f.needs);
  f.variants = ShaderVariants::of(f.needs);
  f.passes = passesOf(settings, f.lighting, f.needs);
  // The frame delivers the 8-bit image, and the radiance (or light counts) where the view shows
  // them.
  const bool channelView = settings.gbufferView() && settings.view != View::LightCount;
  std::vector<std::string> outputs{resource::ldrOutput(settings.edgeFiltered())};
  if (!channelView) outputs.push_back(resource::hdrOutput(settings.supersample));
  if (settings.thumbnails && settings.path == RenderPath::Deferred)
    outputs.push_back(resource::kThumbnails);
  const std::vector<std::pair<std::string, ResourceDesc>> imports{
      {resource::kScene, {ResourceDesc::Kind::Imported, 0, sceneBytes(scene)}},
      {resource::kLights,
       {ResourceDesc::Kind::Imported, 0, scene.lights.size() * sizeof(gpu::GpuLight)}}};
  f.plan = FramePlan(f.passes, FrameSetup{settings, f.layout, f.shadows}, imports, outputs);
  return f;
}

}  // namespace illum
