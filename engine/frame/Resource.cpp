#include "frame/Resource.hpp"

namespace illum {

int bytesPerTexel(GLenum format) {
  switch (format) {
    case GL_RGBA32F: return 16;
    case GL_RGBA16F: return 8;
    default:
      return 4;  // RGBA8, RG16, R11F_G11F_B10F, DEPTH_COMPONENT24 (padded), DEPTH_COMPONENT32F
  }
}

std::size_t ResourceDesc::size(int width, int height) const {
  if (kind == Kind::Data) return 0;
  if (kind != Kind::Texture) return bytes;
  return static_cast<std::size_t>(bytesPerTexel(format)) * static_cast<std::size_t>(width) *
         static_cast<std::size_t>(height);
}

}  // namespace illum
