#pragma once
#include "gl/Framebuffer.hpp"
#include "gl/Texture.hpp"
#include "render/GBufferLayout.hpp"

#include <vector>

namespace illum {

// The textures a frame renders into, owned together and sized to the output.
// The G-buffer depth is shared with the HDR target: the lighting pass tests against it, never writes it.
struct FrameTargets {
  FrameTargets(int width, int height, GLenum hdrFormat, const GBufferLayout& layout);

  int width, height;
  GBufferLayout layout;
  std::vector<gl::Texture2D> gbuffer;  // one per layout channel
  gl::Texture2D depth;
  gl::Texture2D hdr;                   // linear radiance
  gl::Texture2D ldr;                   // 8-bit sRGB, what a PNG holds
  gl::Framebuffer gbufferFbo, hdrFbo, ldrFbo;
  gl::Framebuffer hdrColorFbo;         // hdr without the depth, for passes that read the depth as a texture

  std::size_t bytes() const;           // GPU memory of all targets
};

}  // namespace illum
