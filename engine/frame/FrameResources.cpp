#include "frame/FrameResources.hpp"

#include "util/Errors.hpp"

#include <fmt/format.h>
#include <stdexcept>

namespace illum {

void FrameResources::allocate(const FramePlan& plan, int width, int height) {
  const bool resized = width != width_ || height != height_;
  const auto unchanged = [&](const auto& entries, const FramePlan::Resource& r) {
    const auto it = entries.find(r.name);
    // A fixed-size texture (a shadow map's) and a buffer of the same bytes (the exposure, which the
    // viewer adapts from frame to frame) outlive a resize of the output.
    const bool sized =
        !resized || r.desc.extent.width > 0 || r.desc.kind == ResourceDesc::Kind::Buffer;
    return sized && it != entries.end() && it->second.desc == r.desc;
  };
  // What is new is made first; only once all of it exists are the old objects given up, so a
  // failure leaves the frame as it was.
  std::map<std::string, Texture> textures;
  std::map<std::string, Buffer> buffers;
  while (glGetError() != GL_NO_ERROR) {
  }
  try {
    for (const auto& r : plan.resources()) {
      if (r.desc.kind == ResourceDesc::Kind::Texture && !unchanged(textures_, r))
        textures.emplace(r.name, Texture{r.desc, gl::Texture::renderTarget(
                                                     r.desc.format, r.desc.extent.widthAt(width),
                                                     r.desc.extent.heightAt(height),
                                                     r.desc.extent.layers, r.desc.extent.cube)});
      if (r.desc.kind == ResourceDesc::Kind::Buffer && !unchanged(buffers_, r)) {
        gl::Buffer buffer;
        buffer.upload(nullptr, r.desc.bytes);
        // zeroed: a pass that reads the last frame's contents (ExposurePass) sees none at first
        glClearNamedBufferData(buffer.id(), GL_R8, GL_RED, GL_UNSIGNED_BYTE, nullptr);
        buffers.emplace(r.name, Buffer{r.desc, std::move(buffer)});
      }
    }
    // Storage fails without throwing: the GL records GL_OUT_OF_MEMORY (logged as it happens).
    if (glGetError() == GL_OUT_OF_MEMORY) throw Error("the GL is out of memory");
  } catch (const Error& e) {
    throw Error(fmt::format("cannot make the {}x{} frame resources ({:.0f} MiB): {}", width, height,
                            static_cast<double>(plan.frameBytes(width, height)) / (1 << 20),
                            e.what()));
  }
  bool changed = !textures.empty() || !buffers.empty();
  for (const auto& r : plan.resources()) {
    if (r.desc.kind == ResourceDesc::Kind::Texture && !textures.count(r.name))
      textures.emplace(r.name, std::move(textures_.at(r.name)));
    if (r.desc.kind == ResourceDesc::Kind::Buffer && !buffers.count(r.name))
      buffers.emplace(r.name, std::move(buffers_.at(r.name)));
  }
  changed = changed || textures.size() != textures_.size();
  textures_ = std::move(textures);
  buffers_ = std::move(buffers);
  width_ = width, height_ = height;
  if (changed) framebuffers_.clear();
}

const gl::Texture& FrameResources::texture(const std::string& name) const {
  const auto it = textures_.find(name);
  if (it == textures_.end()) throw std::logic_error("the frame has no texture '" + name + "'");
  return it->second.texture;
}

const gl::Buffer& FrameResources::buffer(const std::string& name) const {
  const auto it = buffers_.find(name);
  if (it == buffers_.end()) throw std::logic_error("the frame has no buffer '" + name + "'");
  return it->second.buffer;
}

const gl::Framebuffer& FrameResources::framebuffer(const std::vector<std::string>& colors,
                                                   const std::string& depth, int layer) const {
  std::string key;
  for (const auto& c : colors) key += c + ",";
  key += "|" + depth + "@" + std::to_string(layer);
  auto it = framebuffers_.find(key);
  if (it == framebuffers_.end()) {
    std::vector<const gl::Texture*> attachments;
    for (const auto& c : colors) attachments.push_back(&texture(c));
    it = framebuffers_
             .emplace(key, gl::Framebuffer(attachments, depth.empty() ? nullptr : &texture(depth),
                                           layer))
             .first;
  }
  return it->second;
}

std::size_t FrameResources::bytes() const {
  std::size_t total = 0;
  for (const auto& [name, e] : textures_) total += e.desc.size(width_, height_);
  for (const auto& [name, b] : buffers_) total += b.desc.bytes;
  return total;
}

}  // namespace illum
