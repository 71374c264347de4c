#include "frame/FrameResources.hpp"

#include "util/Errors.hpp"

#include <fmt/format.h>
#include <stdexcept>

namespace illum {

void FrameResources::allocate(const FramePlan& plan, int width, int height) {
  const bool resized = width != width_ || height != height_;
  width_ = width, height_ = height;
  std::map<std::string, Entry> textures;
  std::map<std::string, std::pair<ResourceDesc, gl::Buffer>> buffers;
  bool changed = resized;
  while (glGetError() != GL_NO_ERROR) {
  }
  try {
    for (const auto& r : plan.resources()) {
      if (r.desc.kind == ResourceDesc::Kind::Texture) {
        auto old = textures_.find(r.name);
        const bool keep =
            !resized && old != textures_.end() && old->second.desc.format == r.desc.format;
        changed = changed || !keep;
        textures.emplace(r.name, keep ? std::move(old->second)
                                      : Entry{r.desc, gl::Texture2D::renderTarget(r.desc.format,
                                                                                  width, height)});
      } else if (r.desc.kind == ResourceDesc::Kind::Buffer) {
        auto& [desc, buffer] = buffers[r.name];
        desc = r.desc;
        buffer.upload(nullptr, r.desc.bytes);
      }
    }
    // Texture storage fails without throwing: the GL records GL_OUT_OF_MEMORY (logged as it
    // happens).
    if (glGetError() == GL_OUT_OF_MEMORY) throw Error("the GL is out of memory");
  } catch (const Error& e) {
    throw Error(fmt::format("cannot make the {}x{} frame resources ({:.0f} MiB): {}", width, height,
                            static_cast<double>(plan.frameBytes(width, height)) / (1 << 20),
                            e.what()));
  }
  changed = changed || textures.size() != textures_.size();
  textures_ = std::move(textures);
  buffers_ = std::move(buffers);
  if (changed) framebuffers_.clear();
}

const gl::Texture2D& FrameResources::texture(const std::string& name) const {
  const auto it = textures_.find(name);
  if (it == textures_.end()) throw std::logic_error("the frame has no texture '" + name + "'");
  return it->second.texture;
}

const gl::Buffer& FrameResources::buffer(const std::string& name) const {
  const auto it = buffers_.find(name);
  if (it == buffers_.end()) throw std::logic_error("the frame has no buffer '" + name + "'");
  return it->second.second;
}

const gl::Framebuffer& FrameResources::framebuffer(const std::vector<std::string>& colors,
                                                   const std::string& depth) const {
  std::string key;
  for (const auto& c : colors) key += c + ",";
  key += "|" + depth;
  auto it = framebuffers_.find(key);
  if (it == framebuffers_.end()) {
    std::vector<const gl::Texture2D*> attachments;
    for (const auto& c : colors) attachments.push_back(&texture(c));
    it = framebuffers_
             .emplace(key, gl::Framebuffer(attachments, depth.empty() ? nullptr : &texture(depth)))
             .first;
  }
  return it->second;
}

std::size_t FrameResources::bytes() const {
  std::size_t total = 0;
  for (const auto& [name, e] : textures_) total += e.desc.size(width_, height_);
  for (const auto& [name, b] : buffers_) total += b.first.bytes;
  return total;
}

}  // namespace illum
