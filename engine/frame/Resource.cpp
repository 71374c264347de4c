#include "frame/Resource.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>

namespace illum {

namespace {
int scaled(double scale, int size) {
  return std::max(1, static_cast<int>(std::lround(scale * static_cast<double>(size))));
}
}  // namespace

int Extent::widthAt(int outputWidth) const {
  return width > 0 ? width : scaled(scale, outputWidth);
}
int Extent::heightAt(int outputHeight) const {
  return width > 0 ? height : scaled(scale, outputHeight);
}

std::string Extent::describe() const {
  std::string size = width > 0      ? fmt::format("{}x{}", width, height)
                     : scale == 1.0 ? std::string("output")
                                    : fmt::format("{:g} output", scale);
  if (layers == 0) return size;
  return cube ? fmt::format("{} cube x{}", size, layers) : fmt::format("{}x{}", size, layers);
}

int bytesPerTexel(GLenum format) {
  switch (format) {
    case GL_RGBA32F: return 16;
    case GL_RGBA16F:
    case GL_RGBA16: return 8;
    case GL_DEPTH_COMPONENT16: return 2;
    default:
      return 4;  // RGBA8, RG16, R11F_G11F_B10F, DEPTH_COMPONENT24 (padded), DEPTH_COMPONENT32F
  }
}

std::size_t ResourceDesc::size(int width, int height) const {
  if (kind == Kind::Data) return 0;
  if (kind != Kind::Texture) return bytes;
  return static_cast<std::size_t>(bytesPerTexel(format)) *
         static_cast<std::size_t>(extent.widthAt(width)) *
         static_cast<std::size_t>(extent.heightAt(height)) * extent.images();
}

}  // namespace illum
