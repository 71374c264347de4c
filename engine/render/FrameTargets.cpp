#include "render/FrameTargets.hpp"

#include "util/Errors.hpp"

#include <fmt/format.h>

namespace illum {

namespace {
int bytesOf(GLenum format) {
  switch (format) {
    case GL_RGBA32F: return 16;
    case GL_RGBA16F: return 8;
    case GL_DEPTH_COMPONENT24: return 4;
    default: return 4;  // RGBA8, R11F_G11F_B10F, DEPTH_COMPONENT32F
  }
}
}  // namespace

FrameTargets::FrameTargets(int w, int h, GLenum hdrFormat, const GBufferLayout& l) : width(w), height(h), layout(l) {
  std::vector<const gl::Texture2D*> channels;
  gbuffer.reserve(layout.channels.size());
  for (const auto& c : layout.channels) gbuffer.push_back(gl::Texture2D::renderTarget(c.format, w, h));
  for (const auto& t : gbuffer) channels.push_back(&t);
  depth = gl::Texture2D::renderTarget(layout.depthFormat, w, h);
  hdr = gl::Texture2D::renderTarget(hdrFormat, w, h);
  ldr = gl::Texture2D::renderTarget(GL_RGBA8, w, h);
  try {
    gbufferFbo = gl::Framebuffer(channels, &depth);
    hdrFbo = gl::Framebuffer({&hdr}, &depth);
    hdrColorFbo = gl::Framebuffer({&hdr}, nullptr);
    ldrFbo = gl::Framebuffer({&ldr}, nullptr);
  } catch (const Error& e) {
    // Most often the GL ran out of memory for the textures (GL_OUT_OF_MEMORY is logged just before).
    throw Error(fmt::format("cannot make the {}x{} render targets ({:.0f} MiB): {}", w, h, static_cast<double>(bytes()) / (1 << 20), e.what()));
  }
}

std::size_t FrameTargets::bytes() const {
  std::size_t perPixel = 0;
  for (const auto& t : gbuffer) perPixel += bytesOf(t.format());
  perPixel += bytesOf(depth.format()) + bytesOf(hdr.format()) + bytesOf(ldr.format());
  return perPixel * static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
}

}  // namespace illum
