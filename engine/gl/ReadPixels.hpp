#pragma once
#include "gl/Gl.hpp"
#include "image/Image.hpp"

#include <algorithm>

namespace illum::gl {

// The RGB pixels of `buffer` of a framebuffer (0: the window's), rows flipped to file order (top
// first).
template <class T>
Image<T> readPixels(GLuint framebuffer, GLenum buffer, int width, int height) {
  constexpr GLenum type = sizeof(T) == 1 ? GL_UNSIGNED_BYTE : GL_FLOAT;
  Image<T> image{width, height, std::vector<T>(static_cast<std::size_t>(width) * height * 3)};
  std::vector<T> rows(image.rgb.size());
  glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer);
  glReadBuffer(buffer);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGB, type, rows.data());
  const std::size_t stride = static_cast<std::size_t>(width) * 3;
  for (int y = 0; y < height; ++y)  // GL's row 0 is the bottom
    std::copy_n(rows.begin() + static_cast<std::ptrdiff_t>((height - 1 - y) * stride), stride,
                image.rgb.begin() + static_cast<std::ptrdiff_t>(y * stride));
  return image;
}

}  // namespace illum::gl
