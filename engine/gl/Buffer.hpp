#pragma once
#include "gl/Handle.hpp"

#include <cstddef>
#include <span>

namespace illum::gl {

// An immutable-name GL buffer whose storage is re-specified as its content grows (lights, meshes).
class Buffer {
public:
  Buffer();

  void upload(const void* data, std::size_t bytes);
  template <class T>
  void upload(std::span<const T> data) {
    upload(data.data(), data.size_bytes());
  }

  void bindBase(GLenum target, GLuint index) const;
  GLuint id() const { return handle_.id(); }
  std::size_t size() const { return size_; }

private:
  BufferHandle handle_;
  std::size_t size_ = 0;
};

}  // namespace illum::gl
