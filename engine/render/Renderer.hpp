#pragma once
#include "gl/Handle.hpp"
#include "image/Image.hpp"
#include "render/FrameTargets.hpp"
#include "render/GpuScene.hpp"
#include "render/LightList.hpp"
#include "render/RenderSettings.hpp"
#include "render/ShaderLibrary.hpp"
#include "scene/Scene.hpp"

#include <memory>

namespace illum {

class GBufferPass;
class LightingPass;
class FullscreenLightingPass;
class TiledLightingPass;
class ForwardPhongPass;
class ForwardGouraudPass;
class ToneMapPass;
class DebugViewPass;

// Owns one frame of one scene: its GPU resources, targets and passes, in the order the path needs.
// Needs a current GL context (see Context). The scene must outlive the renderer.
class Renderer {
public:
  Renderer(const Scene& scene, const RenderSettings& settings);
  ~Renderer();

  void render();
  // Per-pass times of the last frame, in order. `Finish` brackets each pass with glFinish and a steady
  // clock (right on llvmpipe, whose timer queries under-read 100x); `TimerQuery` uses GL_TIME_ELAPSED
  // queries (right on a GPU, where glFinish stalls the pipeline).
  enum class PassClock { Off, Finish, TimerQuery };
  struct PassTime {
    const char* pass;
    double ms;
  };
  void setPassTiming(PassClock clock) { passClock_ = clock; }
  const std::vector<PassTime>& passTimes() const { return passTimes_; }
  void setCamera(const Camera& camera) { camera_ = camera; }
  void setSettings(const RenderSettings& settings);  // new targets only when the size or format changes
  const RenderSettings& settings() const { return settings_; }
  const Camera& camera() const { return camera_; }
  HdrImage readHdr() const;  // linear radiance of the last frame
  LdrImage readLdr() const;  // what a PNG holds

  const FrameTargets& targets() const { return targets_; }
  glm::vec3 ambient() const;  // La as LIGHTING.md resolves it

  static void validate(const RenderSettings& settings, int maxTextureSize);  // throws UsageError
  // The technique Lighting::Auto stands for with this many point and spot lights; others are kept.
  static Lighting lightingFor(Lighting requested, std::size_t boundedLights);
  // The passes a frame runs, in order (`illum info` lists them without a GL context).
  static std::vector<const char*> framePasses(const RenderSettings& settings, std::size_t boundedLights);
  static constexpr std::size_t kTiledFromLights = 128;
  Lighting lighting() const;  // the deferred technique of the last frame, Auto resolved
  // Why these settings may give a visibly wrong image with this many point and spot lights, or null:
  // light volumes blending many lights into a half-float target (partial sums round to 11 bits).
  static const char* accuracyWarning(const RenderSettings& settings, std::size_t boundedLights);
  static constexpr std::size_t kHalfFloatVolumesLimit = 1024;

private:
  void rebuildLayout();  // G-buffer layout, shader variants and targets, from the scene and settings
  const Scene& scene_;
  RenderSettings settings_;
  Camera camera_;
  glm::vec2 depthRange_{0.0f};  // debug views: nearest and farthest view distance of the scene
  float extent_ = 1.0f;         // debug views: scene radius
  GBufferLayout layout_;
  ShaderLibrary shaders_;
  GpuScene gpuScene_;
  LightList lights_;
  FrameTargets targets_;
  gl::Buffer frameData_;
  gl::VertexArrayHandle emptyVao_;
  PassClock passClock_ = PassClock::Off;
  std::vector<PassTime> passTimes_;
  const char* warned_ = nullptr;  // the accuracy warning last logged, so a viewer logs it once
  std::vector<gl::QueryHandle> queries_;  // one per pass timed with PassClock::TimerQuery
  std::unique_ptr<GBufferPass> gbufferPass_;
  std::unique_ptr<LightingPass> lightingPass_;
  std::unique_ptr<FullscreenLightingPass> fullscreenPass_;
  std::unique_ptr<TiledLightingPass> tiledPass_;
  std::unique_ptr<ForwardPhongPass> forwardPass_;
  std::unique_ptr<ForwardGouraudPass> gouraudPass_;
  std::unique_ptr<ToneMapPass> toneMapPass_;
  std::unique_ptr<DebugViewPass> debugViewPass_;
};

}  // namespace illum
