#pragma once
#include "gl/Gl.hpp"

#include <utility>

namespace illum::gl {

// A move-only owner of one GL object name; Deleter frees it. Zero is the empty state.
template <void (*Deleter)(GLuint)>
class Handle {
public:
  Handle() = default;
  explicit Handle(GLuint id) : id_(id) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& other) noexcept : id_(std::exchange(other.id_, 0)) {}
  Handle& operator=(Handle&& other) noexcept {
    if (this != &other) {
      reset();
      id_ = std::exchange(other.id_, 0);
    }
    return *this;
  }
  ~Handle() { reset(); }

  GLuint id() const { return id_; }
  explicit operator bool() const { return id_ != 0; }
  void reset() {
    if (id_ != 0) Deleter(id_);
    id_ = 0;
  }

private:
  GLuint id_ = 0;
};

namespace detail {
inline void deleteBuffer(GLuint id) { glDeleteBuffers(1, &id); }
inline void deleteTexture(GLuint id) { glDeleteTextures(1, &id); }
inline void deleteFramebuffer(GLuint id) { glDeleteFramebuffers(1, &id); }
inline void deleteVertexArray(GLuint id) { glDeleteVertexArrays(1, &id); }
inline void deleteProgram(GLuint id) { glDeleteProgram(id); }
inline void deleteQuery(GLuint id) { glDeleteQueries(1, &id); }
inline void deleteSampler(GLuint id) { glDeleteSamplers(1, &id); }
}  // namespace detail

using BufferHandle = Handle<detail::deleteBuffer>;
using TextureHandle = Handle<detail::deleteTexture>;
using FramebufferHandle = Handle<detail::deleteFramebuffer>;
using VertexArrayHandle = Handle<detail::deleteVertexArray>;
using ProgramHandle = Handle<detail::deleteProgram>;
using QueryHandle = Handle<detail::deleteQuery>;
using SamplerHandle = Handle<detail::deleteSampler>;

}  // namespace illum::gl
