#include "gl/Framebuffer.hpp"

#include "util/Errors.hpp"

#include <fmt/format.h>

namespace illum::gl {

Framebuffer::Framebuffer(const std::vector<const Texture*>& colors, const Texture* depth,
                         int layer) {
  GLuint id = 0;
  glCreateFramebuffers(1, &id);
  handle_ = FramebufferHandle(id);
  const auto attach = [&](GLenum attachment, const Texture& t) {
    if (t.layers() > 0)
      glNamedFramebufferTextureLayer(id, attachment, t.id(), 0, layer);
    else
      glNamedFramebufferTexture(id, attachment, t.id(), 0);
  };
  std::vector<GLenum> drawBuffers;
  for (std::size_t i = 0; i < colors.size(); ++i) {
    const GLenum attachment = GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(i);
    attach(attachment, *colors[i]);
    drawBuffers.push_back(attachment);
    width_ = colors[i]->width();
    height_ = colors[i]->height();
  }
  if (depth) {
    attach(GL_DEPTH_ATTACHMENT, *depth);
    width_ = depth->width();
    height_ = depth->height();
  }
  if (drawBuffers.empty())
    glNamedFramebufferDrawBuffer(id, GL_NONE);
  else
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
