#pragma once
#include "frame/FrameResources.hpp"
#include "frame/Pass.hpp"
#include "gl/Handle.hpp"
#include "gl/RenderState.hpp"
#include "gpu/GpuScene.hpp"
#include "gpu/LightList.hpp"
#include "gpu/ShaderLibrary.hpp"

#include <any>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec4.hpp>
#include <map>
#include <stdexcept>

namespace illum {

// What a pass sees while it executes: built by the frame runner, which sets `io` to the executing
// pass's declaration. The scene, the lights and the frame resources are reached through it, and
// only those the pass declared.
class FrameContext {
public:
  FrameContext(const RenderSettings& settings, const GBufferLayout& layout,
               const ShadowLayout& shadows, const GpuScene& scene, const LightList& lights,
               const FrameResources& resources, ShaderLibrary& shaders)
      : settings(settings),
        layout(layout),
        shadows(shadows),
        shaders(shaders),
        scene_(scene),
        lights_(lights),
        resources_(resources) {}

  const RenderSettings& settings;
  const GBufferLayout& layout;
  const ShadowLayout& shadows;  // which lights cast, and their layers in the shadow maps
  ShaderLibrary& shaders;
  glm::dmat4 view{1.0};
  glm::mat4 projection{1.0f};
  glm::vec4 background{0.0f};  // the HDR clear colour: the scene's sky in the final view, else 0
  glm::vec2 depthRange{
      0.0f};            // nearest and farthest view distance of the scene bounds (debug views)
  float extent = 1.0f;  // scene radius (debug views)
  GLuint emptyVao = 0;  // core profile needs a VAO bound even for attribute-less draws
  // --exposure auto: the share of the way from the last frame's exposure to this frame's measured
  // one that this frame goes (1: all of it, a frame exposed for itself)
  float adaptation = 1.0f;
  const PassBuilder* io = nullptr;

  // Each throws if the executing pass did not declare what it reaches.
  const GpuScene& scene() const;
  const LightList& lights() const;
  const gl::Texture& texture(const std::string& name) const;
  const gl::Buffer& buffer(const std::string& name) const;
  // Whether the executing pass reads `name`: an optional read (PassBuilder::readIfPresent) that
  // this frame satisfies.
  bool has(const std::string& name) const;
  // The frame's blackboard: a value the executing pass created (PassBuilder::createData) for later
  // passes, and one an earlier pass published that the executing pass reads.
  template <class T>
  void publish(const std::string& name, T value) const {
    checkCreatesData(name);
    data_[name] = std::move(value);
  }
  template <class T>
  const T& data(const std::string& name) const {
    check(name);
    const auto it = data_.find(name);
    if (it == data_.end())
      throw std::logic_error("no pass published the frame data '" + name + "' before it was read");
    if (const T* value = std::any_cast<T>(&it->second)) return *value;
    throw std::logic_error("the frame data '" + name + "' was read as another type than published");
  }
  int width() const { return resources_.width(); }
  int height() const { return resources_.height(); }
  // The framebuffer a pass draws into; of layered textures (a shadow map array), one layer.
  const gl::Framebuffer& target(const std::vector<std::string>& colors,
                                const std::string& depth = {}, int layer = 0) const;
  void drawFullscreen(int instances = 1) const;
  void bindGBuffer() const;  // every channel at UNIT_GBUFFER + its index, the depth at UNIT_DEPTH
  // the light list at BINDING_LIGHTS, and the shadow maps where the pass reads them
  // (PassBuilder::readLights)
  void bindLights() const;
  void bindImage(GLuint unit, const std::string& name, GLenum access) const;
  // The HDR target as shaders that load or store it as an image see it: the "HDR_IMAGE_FORMAT
  // <layout qualifier>" define, and the largest finite value it holds (sums beyond it saturate
  // there, ToneMapPass).
  struct HdrImageFormat {
    std::string define;
    float largest;
  };
  HdrImageFormat hdrImageFormat() const;
  // The shader variant of the current view: the light-count view counts instead of shading.
  std::vector<std::string> viewDefines() const;

private:
  void check(const std::string& name) const;
  void checkCreatesData(const std::string& name) const;  // only its creator publishes it
  const GpuScene& scene_;
  const LightList& lights_;
  const FrameResources& resources_;
  mutable std::map<std::string, std::any> data_;  // the blackboard, by name
};

}  // namespace illum
