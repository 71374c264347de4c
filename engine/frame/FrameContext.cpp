#include "frame/FrameContext.hpp"

#include "shared/bindings.h"

#include <algorithm>
#include <stdexcept>

namespace illum {

void FrameContext::check(const std::string& name) const {
  if (io && !io->uses(name))
    throw std::logic_error("a pass used the frame resource '" + name + "' without declaring it");
}

const GpuScene& FrameContext::scene() const {
  check(resource::kScene);
  return scene_;
}

const LightList& FrameContext::lights() const {
  check(resource::kLights);
  return lights_;
}

const gl::Texture& FrameContext::texture(const std::string& name) const {
  check(name);
  return resources_.texture(name);
}

const gl::Buffer& FrameContext::buffer(const std::string& name) const {
  check(name);
  return resources_.buffer(name);
}

void FrameContext::checkCreatesData(const std::string& name) const {
  if (io && std::none_of(io->creates.begin(), io->creates.end(), [&](const auto& c) {
        return c.first == name && c.second.kind == ResourceDesc::Kind::Data;
      }))
    throw std::logic_error("a pass published the frame data '" + name +
                           "' without creating it (PassBuilder::createData)");
}

bool FrameContext::has(const std::string& name) const {
  return io && std::find(io->reads.begin(), io->reads.end(), name) != io->reads.end();
}

const gl::Framebuffer& FrameContext::target(const std::vector<std::string>& colors,
                                            const std::string& depth, int layer) const {
  for (const auto& c : colors) check(c);
  if (!depth.empty()) check(depth);
  return resources_.framebuffer(colors, depth, layer);
}

void FrameContext::drawFullscreen(int instances) const {
  glBindVertexArray(emptyVao);
  glDrawArraysInstanced(GL_TRIANGLES, 0, 3, instances);
}

void FrameContext::bindGBuffer() const {
  for (std::size_t i = 0; i < layout.channels.size(); ++i)
    texture(resource::gbuffer(layout.channels[i].name)).bind(UNIT_GBUFFER + static_cast<GLuint>(i));
  texture(resource::kDepth).bind(UNIT_DEPTH);
}

void FrameContext::bindLights() const {
  lights().buffer().bindBase(GL_SHADER_STORAGE_BUFFER, BINDING_LIGHTS);
  if (!has(resource::kShadowMaps)) return;
  texture(resource::kShadowMaps).bind(UNIT_SHADOW_MAPS);
  buffer(resource::kShadowViews).bindBase(GL_UNIFORM_BUFFER, BINDING_SHADOW_MAPS);
}

void FrameContext::bindImage(GLuint unit, const std::string& name, GLenum access) const {
  const gl::Texture& t = texture(name);
  glBindImageTexture(unit, t.id(), 0, GL_FALSE, 0, access, t.format());
}

FrameContext::HdrImageFormat FrameContext::hdrImageFormat() const {
  switch (settings.hdrFormat) {  // the format every HDR target is made with
    case GL_RGBA32F: return {"HDR_IMAGE_FORMAT rgba32f", 3.4e38f};
    case GL_R11F_G11F_B10F:
      return {"HDR_IMAGE_FORMAT r11f_g11f_b10f", 64512.0f};  // blue's largest (red, green: 65024)
    default: return {"HDR_IMAGE_FORMAT rgba16f", 65504.0f};
  }
}

std::vector<std::string> FrameContext::viewDefines() const {
  return settings.view == View::LightCount ? std::vector<std::string>{"LIGHT_COUNT"}
                                           : std::vector<std::string>{};
}

}  // namespace illum
