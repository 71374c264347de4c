#include "gl/Buffer.hpp"

namespace illum::gl {

Buffer::Buffer() {
  GLuint id = 0;
  glCreateBuffers(1, &id);
  handle_ = BufferHandle(id);
}

void Buffer::upload(const void* data, std::size_t bytes) {
  // An empty buffer still gets storage, so binding it is always valid.
  const std::size_t storage = bytes == 0 ? 16 : bytes;
  glNamedBufferData(handle_.id(), static_cast<GLsizeiptr>(storage), bytes == 0 ? nullptr : data,
                    GL_DYNAMIC_DRAW);
  size_ = bytes;
}

void Buffer::bindBase(GLenum target, GLuint index) const {
  glBindBufferBase(target, index, handle_.id());
}

}  // namespace illum::gl
