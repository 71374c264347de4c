#pragma once
#include "gl/Handle.hpp"

#include <cstdint>

namespace illum::gl {

struct SamplerDesc {
  GLenum minFilter = GL_LINEAR_MIPMAP_LINEAR;
  GLenum magFilter = GL_LINEAR;
  GLenum wrapS = GL_REPEAT;
  GLenum wrapT = GL_REPEAT;
};

// A 2D texture with immutable storage: a render target (one level) or an RGBA8 image with mipmaps.
class Texture2D {
public:
  Texture2D() = default;
  static Texture2D renderTarget(GLenum internalFormat, int width, int height);
  static Texture2D image(const std::uint8_t* rgba8, int width, int height, bool srgb,
                         const SamplerDesc&);

  void bind(GLuint unit) const { glBindTextureUnit(unit, handle_.id()); }
  GLuint id() const { return handle_.id(); }
  GLenum format() const { return format_; }
  int width() const { return width_; }
  int height() const { return height_; }

private:
  TextureHandle handle_;
  GLenum format_ = 0;
  int width_ = 0, height_ = 0;
};

}  // namespace illum::gl
