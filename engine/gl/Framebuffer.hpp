#pragma once
#include "gl/Handle.hpp"
#include "gl/Texture.hpp"

#include <initializer_list>
#include <vector>

namespace illum::gl {

// A framebuffer over textures owned elsewhere (the frame's resources); colour i goes to draw buffer
// i. Of layered textures it draws into one layer (`layer`); with no colour it writes depth alone.
class Framebuffer {
public:
  Framebuffer() = default;
  Framebuffer(const std::vector<const Texture*>& colors, const Texture* depth, int layer = 0);

  void bind() const;
  GLuint id() const { return handle_.id(); }

private:
  FramebufferHandle handle_;
  int width_ = 0, height_ = 0;
};

}  // namespace illum::gl
