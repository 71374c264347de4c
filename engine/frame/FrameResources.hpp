#pragma once
#include "frame/FramePlan.hpp"
#include "gl/Buffer.hpp"
#include "gl/Framebuffer.hpp"
#include "gl/Texture.hpp"

#include <map>
#include <string>
#include <vector>

namespace illum {

// The GL objects behind a plan's resources, owned by the frame and sized to its output: textures
// and buffers by name, and the framebuffers passes draw into, made on first use. allocate() keeps
// what is unchanged and frees what the new plan no longer has.
class FrameResources {
public:
  void allocate(const FramePlan& plan, int width, int height);

  const gl::Texture& texture(const std::string& name) const;
  const gl::Buffer& buffer(const std::string& name) const;
  bool has(const std::string& name) const { return textures_.count(name) || buffers_.count(name); }
  // A framebuffer over these textures (colour i at attachment i; of layered ones, `layer`), made
  // once per combination.
  const gl::Framebuffer& framebuffer(const std::vector<std::string>& colors,
                                     const std::string& depth = {}, int layer = 0) const;

  int width() const { return width_; }
  int height() const { return height_; }
  std::size_t bytes() const;  // GPU memory of everything allocated

private:
  struct Texture {
    ResourceDesc desc;
    gl::Texture texture;
  };
  struct Buffer {
    ResourceDesc desc;
    gl::Buffer buffer;
  };
  int width_ = 0, height_ = 0;
  std::map<std::string, Texture> textures_;
  std::map<std::string, Buffer> buffers_;
  mutable std::map<std::string, gl::Framebuffer> framebuffers_;  // by "colour,colour|depth"
};

}  // namespace illum
