#include "gl/Framebuffer.hpp"

#include "util/Errors.hpp"

#include <fmt/format.h>

namespace illum::gl {

Framebuffer::Framebuffer(const std::vector<const Texture2D*>& colors, const Texture2D* depth) {
  GLuint id = 0;
  glCreateFramebuffers(1, &id);
  handle_ = FramebufferHandle(id);
  std::vector<GLenum> drawBuffers;
  for (std::size_t i = 0; i < colors.size(); ++i) {
    const GLenum attachment = GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(i);
    glNamedFramebufferTexture(id, attachment, colors[i]->id(), 0);
    drawBuffers.push_back(attachment);
    width_ = colors[i]->width();
    height_ = colors[i]->height();
  }
  if (depth) {
    glNamedFramebufferTexture(id, GL_DEPTH_ATTACHMENT, depth->id(), 0);
    width_ = depth->width();
    height_ = depth->height();
  }
  glNamedFramebufferDrawBuffers(id, static_cast<GLsizei>(drawBuffers.size()), drawBuffers.data());
  const GLenum status = glCheckNamedFramebufferStatus(id, GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE)
    throw Error(fmt::format("framebuffer incomplete (status 0x{:04X})", status));
}

void Framebuffer::bind() const {
  glBindFramebuffer(GL_FRAMEBUFFER, handle_.id());
  glViewport(0, 0, width_, height_);
}

}  // namespace illum::gl
