#pragma once
#include "frame/FrameResources.hpp"
#include "frame/RenderSettings.hpp"
#include "gl/Handle.hpp"
#include "gpu/GpuScene.hpp"
#include "gpu/LightList.hpp"
#include "gpu/ShaderLibrary.hpp"
#include "image/Image.hpp"
#include "render/FramePaths.hpp"
#include "scene/Scene.hpp"

namespace illum {

// Runs the frame of one scene: owns its GPU scene, light list, shaders, the frame (passes and plan,
// render/FramePaths) and the frame's resources. Needs a current GL context (see Context). The scene
// must outlive the renderer.
class Renderer {
public:
  Renderer(const Scene& scene, const RenderSettings& settings);
  ~Renderer();

  void render();
  // Per-pass times of the last frame, in order. `Finish` brackets each pass with glFinish and a
  // steady clock (right on llvmpipe, whose timer queries under-read 100x); `TimerQuery` uses
  // GL_TIME_ELAPSED queries (right on a GPU, where glFinish stalls the pipeline).
  enum class PassClock { Off, Finish, TimerQuery };
  struct PassTime {
    const char* pass;
    double ms;
  };
  void setPassTiming(PassClock clock) { passClock_ = clock; }
  const std::vector<PassTime>& passTimes() const { return passTimes_; }
  void setCamera(const Camera& camera) { camera_ = camera; }
  // --exposure auto: the next frame's exposure moves toward the one it measures as an eye adapts,
  // `seconds` after the last frame (kAdaptationSeconds the time constant); without it, a frame is
  // exposed for itself
  void adaptExposure(double seconds);
  static constexpr double kAdaptationSeconds = 0.5;
  // the exposure the last frame applied: --exposure, or the one it measured
  float exposure() const;
  // new resources only where the plan's size or formats change
  void setSettings(const RenderSettings& settings);
  const RenderSettings& settings() const { return settings_; }
  // what the frame runs at: K times the size for --supersample K, --hdr auto resolved
  const RenderSettings& resolvedSettings() const { return frame_.settings; }
  const Camera& camera() const { return camera_; }
  // linear radiance of the last frame (throws for a G-buffer channel view)
  HdrImage readHdr() const;
  LdrImage readLdr() const;  // what a PNG holds
  const gl::Framebuffer& ldrFramebuffer() const;

  const FramePlan& plan() const { return frame_.plan; }
  const GBufferLayout& layout() const { return frame_.layout; }
  const FrameResources& resources() const { return resources_; }
  glm::vec3 ambient() const;  // La as docs/lighting.md resolves it

  static void validate(const RenderSettings& settings, int maxTextureSize);  // throws UsageError
  Lighting lighting() const;  // the deferred technique of the last frame, Auto resolved
  // Why these settings may give a visibly wrong image with this many point and spot lights, or
  // null: light volumes blending many lights into a half-float target (partial sums round to 11
  // bits).
  static const char* accuracyWarning(const RenderSettings& settings, std::size_t boundedLights);
  static constexpr std::size_t kHalfFloatVolumesLimit = 1024;

private:
  void rebuildFrame(const RenderSettings& settings);  // passes, plan, shader variants and
                                                      // resources, from the scene and settings
  const Scene& scene_;
  Crossovers crossovers_;  // of this context's renderer
  RenderSettings settings_;
  Camera camera_;
  glm::vec2 depthRange_{0.0f};  // debug views: nearest and farthest view distance of the scene
  float extent_ = 1.0f;         // debug views: scene radius
  Frame frame_;
  std::string shaderDefines_;
  ShaderFiles shaderFiles_ = readShaderFiles();  // every program's sources, read once
  ShaderLibrary shaders_;
  GpuScene gpuScene_;
  LightList lights_;
  FrameResources resources_;
  gl::Buffer frameData_;
  gl::VertexArrayHandle emptyVao_;
  PassClock passClock_ = PassClock::Off;
  std::vector<PassTime> passTimes_;
  float adaptation_ = 1.0f;       // the next frame's FrameContext::adaptation
  const char* warned_ = nullptr;  // the accuracy warning last logged, so a viewer logs it once
  std::vector<gl::QueryHandle> queries_;  // one per pass timed with PassClock::TimerQuery
};

}  // namespace illum
