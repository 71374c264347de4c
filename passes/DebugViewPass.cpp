#include "passes/DebugViewPass.hpp"

#include "shared/bindings.h"

#include <algorithm>

namespace illum {

namespace {
int shaderView(View v) {
  switch (v) {
    case View::Albedo: return DEBUG_VIEW_ALBEDO;
    case View::Normal: return DEBUG_VIEW_NORMAL;
    case View::Depth: return DEBUG_VIEW_DEPTH;
    case View::Position: return DEBUG_VIEW_POSITION;
    case View::Material: return DEBUG_VIEW_MATERIAL;
    case View::Shadows: return DEBUG_VIEW_SHADOWS;
    case View::ShadowMaps: return DEBUG_VIEW_SHADOW_MAPS;
    default: return DEBUG_VIEW_LIGHT_COUNT;
  }
}
}  // namespace

void DebugViewPass::declare(const FrameSetup& setup, PassBuilder& io) const {
  for (const auto& c : setup.layout.channels) io.read(resource::gbuffer(c.name));
  io.read(resource::kDepth);
  if (setup.settings.view == View::LightCount) {
    io.read(resource::kHdr);
    io.read(resource::kLights);  // their number tops the heat ramp
  }
  if (setup.settings.view == View::Shadows || setup.settings.view == View::ShadowMaps)
    io.readLights();  // and their maps
  io.createTexture(resource::kLdr, GL_RGBA8);
}

void drawChannelView(const FrameContext& frame, View view, glm::vec2 origin, float scale) {
  const bool lightCount = view == View::LightCount;
  const auto& program = frame.shaders.program("fullscreen.vert", "debug_view.frag");
  program.use();
  program.set("uView", shaderView(view));
  program.set("uDepthRange", frame.depthRange);
  program.set("uExtent", frame.extent);
  program.set("uMaxCount",
              lightCount ? static_cast<float>(std::max(frame.lights().size(), 1)) : 1.0f);
  program.set("uTileOrigin", origin);
  program.set("uTileScale", scale);
  if (view == View::Shadows || view == View::ShadowMaps) {
    frame.bindLights();
    program.set("uLights", frame.lights().size());
  }
  frame.drawFullscreen();
}

void DebugViewPass::execute(const FrameContext& frame) {
  frame.target({resource::kLdr}).bind();
  gl::RenderState{}.apply();
  frame.bindGBuffer();
  if (frame.settings.view == View::LightCount) frame.texture(resource::kHdr).bind(UNIT_HDR);
  if (frame.settings.view == View::ShadowMaps && frame.has(resource::kShadowMaps)) {
    if (!texels_)  // the depths themselves, without the lookups' compare
      texels_.emplace(gl::SamplerDesc{.minFilter = GL_NEAREST,
                                      .magFilter = GL_NEAREST,
                                      .wrapS = GL_CLAMP_TO_EDGE,
                                      .wrapT = GL_CLAMP_TO_EDGE});
    frame.texture(resource::kShadowMaps).bind(UNIT_SHADOW_TEXELS);
    texels_->bind(UNIT_SHADOW_TEXELS);
  }
  drawChannelView(frame, frame.settings.view, glm::vec2(0.0f), 1.0f);
}

}  // namespace illum
