#include "gl/Texture.hpp"

#include "image/Srgb.hpp"

#include <algorithm>
#include <bit>

namespace illum::gl {

namespace {
TextureHandle create(GLenum target) {
  GLuint id = 0;
  glCreateTextures(target, 1, &id);
  return TextureHandle(id);
}
}  // namespace

Texture Texture::renderTarget(GLenum internalFormat, int width, int height, int layers, bool cube) {
  Texture t;
  t.handle_ = create(layers == 0 ? GL_TEXTURE_2D
                     : cube      ? GL_TEXTURE_CUBE_MAP_ARRAY
                                 : GL_TEXTURE_2D_ARRAY);
  t.format_ = internalFormat;
  t.width_ = width;
  t.height_ = height;
  t.layers_ = layers * (cube ? 6 : 1);
  const GLuint id = t.handle_.id();
  if (layers == 0)
    glTextureStorage2D(id, 1, internalFormat, width, height);
  else
    glTextureStorage3D(id, 1, internalFormat, width, height, t.layers_);
  // Targets are read with texelFetch, one texel per pixel: no filtering, no wrap.
  glTextureParameteri(id, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTextureParameteri(id, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTextureParameteri(id, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTextureParameteri(id, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  return t;
}

Texture Texture::image(const std::uint8_t* rgba8, int width, int height, ImageEncoding encoding) {
  Texture t;
  t.handle_ = create(GL_TEXTURE_2D);
  t.format_ = encoding == ImageEncoding::Data               ? GL_RGBA8
              : encoding == ImageEncoding::SrgbDecodedByGpu ? GL_SRGB8_ALPHA8
                                                            : GL_RGBA16F;
  t.width_ = width;
  t.height_ = height;
  const GLuint id = t.handle_.id();
  const int levels = 1 + std::bit_width(static_cast<unsigned>(std::max(width, height))) - 1;
  glTextureStorage2D(id, levels, t.format_, width, height);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  if (encoding == ImageEncoding::SrgbDecodedExactly)
    glTextureSubImage2D(
        id, 0, 0, 0, width, height, GL_RGBA, GL_HALF_FLOAT,
        linearHalfsFromSrgb(rgba8, static_cast<std::size_t>(width) * height).data());
  else
    glTextureSubImage2D(id, 0, 0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba8);
  glGenerateTextureMipmap(id);
  return t;
}

void Sampler::setMaxAnisotropy(float level) const {
  if (!GLAD_GL_ARB_texture_filter_anisotropic) return;
  GLfloat largest = 1.0f;
  glGetFloatv(GL_MAX_TEXTURE_MAX_ANISOTROPY, &largest);
  glSamplerParameterf(handle_.id(), GL_TEXTURE_MAX_ANISOTROPY, std::clamp(level, 1.0f, largest));
}

Sampler::Sampler(const SamplerDesc& s) {
  GLuint id = 0;
  glCreateSamplers(1, &id);
  handle_ = SamplerHandle(id);
  glSamplerParameteri(id, GL_TEXTURE_MIN_FILTER, static_cast<GLint>(s.minFilter));
  glSamplerParameteri(id, GL_TEXTURE_MAG_FILTER, static_cast<GLint>(s.magFilter));
  glSamplerParameteri(id, GL_TEXTURE_WRAP_S, static_cast<GLint>(s.wrapS));
  glSamplerParameteri(id, GL_TEXTURE_WRAP_T, static_cast<GLint>(s.wrapT));
  if (s.compare == GL_NONE) return;
  glSamplerParameteri(id, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
  glSamplerParameteri(id, GL_TEXTURE_COMPARE_FUNC, static_cast<GLint>(s.compare));
}

}  // namespace illum::gl
