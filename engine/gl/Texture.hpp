#pragma once
#include "gl/Handle.hpp"

#include <cstdint>

namespace illum::gl {

struct SamplerDesc {
  GLenum minFilter = GL_LINEAR_MIPMAP_LINEAR;
  GLenum magFilter = GL_LINEAR;
  GLenum wrapS = GL_REPEAT;
  GLenum wrapT = GL_REPEAT;
  GLenum compare = GL_NONE;  // a depth texture's compare function (GL_LEQUAL for shadow lookups)
  auto operator<=>(const SamplerDesc&) const = default;
};

// A sampler object: how a texture unit filters and wraps, apart from the texture's storage, so
// textures that share an image share its upload.
class Sampler {
public:
  explicit Sampler(const SamplerDesc&);
  void bind(GLuint unit) const { glBindSampler(unit, handle_.id()); }
  // Anisotropic filtering up to `level` samples (1: none), within what the context offers; a
  // context without ARB_texture_filter_anisotropic filters isotropically, as it must.
  void setMaxAnisotropy(float level) const;

private:
  SamplerHandle handle_;
};

// How an RGBA8 image's texels are stored: as data (GL_RGBA8, linear), as sRGB colour the GPU
// decodes when it samples (GL_SRGB8_ALPHA8, 4 bytes a texel), or as sRGB colour decoded exactly
// here, stored linear (GL_RGBA16F, 8 bytes a texel).
enum class ImageEncoding { Data, SrgbDecodedByGpu, SrgbDecodedExactly };

// A texture with immutable storage: a render target (one level; 2D, a 2D array or an array of
// cube maps) or a 2D image with mipmaps (made from linear values), sampled through a Sampler.
class Texture {
public:
  Texture() = default;
  // `layers` 0: a 2D texture; else a 2D array of that many layers, or with `cube` that many cube
  // maps (6 layers each, face f of cube c at layer 6c + f).
  static Texture renderTarget(GLenum internalFormat, int width, int height, int layers = 0,
                              bool cube = false);
  static Texture image(const std::uint8_t* rgba8, int width, int height, ImageEncoding encoding);

  void bind(GLuint unit) const { glBindTextureUnit(unit, handle_.id()); }
  GLuint id() const { return handle_.id(); }
  GLenum format() const { return format_; }
  int width() const { return width_; }
  int height() const { return height_; }
  int layers() const { return layers_; }  // 0: not layered

private:
  TextureHandle handle_;
  GLenum format_ = 0;
  int width_ = 0, height_ = 0, layers_ = 0;
};

}  // namespace illum::gl
