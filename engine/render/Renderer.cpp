#include "render/Renderer.hpp"

#include "passes/DebugViewPass.hpp"
#include "passes/ForwardGouraudPass.hpp"
#include "passes/ForwardPhongPass.hpp"
#include "passes/FullscreenLightingPass.hpp"
#include "passes/GBufferPass.hpp"
#include "passes/LightingPass.hpp"
#include "passes/TiledLightingPass.hpp"
#include "passes/ToneMapPass.hpp"
#include "gl/ReadPixels.hpp"
#include "render/GBufferLayout.hpp"
#include "util/Errors.hpp"
#include "util/Log.hpp"

#include <algorithm>
#include <chrono>
#include <functional>
#include <cmath>
#include <glm/matrix.hpp>

namespace illum {

namespace {

glm::vec4 termWeights(View view) {
  switch (view) {
    case View::Ambient: return {0, 1, 0, 0};
    case View::Diffuse: return {0, 0, 1, 0};
    case View::Specular: return {0, 0, 0, 1};
    default: return {1, 1, 1, 1};  // emissive, ambient, diffuse, specular
  }
}

GLuint makeEmptyVao() {
  GLuint vao = 0;
  glCreateVertexArrays(1, &vao);
  return vao;
}

GBufferLayout layoutFor(const Scene& scene, const RenderSettings& s) {
  const auto model = s.model ? std::optional<int>(static_cast<int>(*s.model)) : std::nullopt;
  return GBufferLayout::make(s.normals, s.positions, s.fullGBuffer ? FrameNeeds::all() : FrameNeeds::of(scene, model));
}

RenderSettings checked(const RenderSettings& settings) {
  GLint maxSize = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxSize);
  Renderer::validate(settings, maxSize);
  return settings;
}

}  // namespace

// Measured on many_lights at 1280x720 (docs/bench): volumes beat tiles at 64 lights (86 against 104 ms)
// and lose from 256 (170 against 130), where the tiles' fixed cost (depth bounds, culling) is repaid.
Lighting Renderer::lightingFor(Lighting requested, std::size_t boundedLights) {
  if (requested != Lighting::Auto) return requested;
  return boundedLights >= kTiledFromLights ? Lighting::Tiled : Lighting::Volumes;
}

std::vector<const char*> Renderer::framePasses(const RenderSettings& s, std::size_t boundedLights) {
  std::vector<const char*> passes;
  switch (s.path) {
    case RenderPath::Deferred:
      passes.push_back("GBufferPass");
      switch (lightingFor(s.lighting, boundedLights)) {
        case Lighting::Auto:
        case Lighting::Volumes: passes.push_back("LightingPass"); break;
        case Lighting::Fullscreen: passes.push_back("FullscreenLightingPass"); break;
        case Lighting::Tiled: passes.push_back("TiledLightingPass"); break;
      }
      break;
    case RenderPath::Forward: passes.push_back("ForwardPhongPass"); break;
    case RenderPath::Gouraud:
    case RenderPath::GouraudFlat: passes.push_back("ForwardGouraudPass"); break;
  }
  passes.push_back(s.gbufferView() ? "DebugViewPass" : "ToneMapPass");
  return passes;
}

Lighting Renderer::lighting() const {
  return lightingFor(settings_.lighting, static_cast<std::size_t>(lights_.spheres.count + lights_.cones.count));
}

const char* Renderer::accuracyWarning(const RenderSettings& s, std::size_t boundedLights) {
  const bool volumes = s.path == RenderPath::Deferred && lightingFor(s.lighting, boundedLights) == Lighting::Volumes;
  if (volumes && s.hdrFormat != GL_RGBA32F && boundedLights >= kHalfFloatVolumesLimit)
    return "light volumes blend each light into a half-float HDR target, whose sums round to 11 bits: where "
           "many lights overlap, their small contributions are lost (4096 overlapping lights measured 62% dark); "
           "use --lighting tiled or --hdr rgba32f";
  return nullptr;
}

void Renderer::validate(const RenderSettings& s, int maxTextureSize) {
  const std::string size = std::to_string(s.width) + "x" + std::to_string(s.height);
  if (s.width < 1 || s.height < 1) throw UsageError("--size " + size + " must be at least 1x1");
  if (s.width > maxTextureSize || s.height > maxTextureSize)
    throw UsageError("--size " + size + " is larger than the context's largest texture, " + std::to_string(maxTextureSize) +
                     "x" + std::to_string(maxTextureSize));
  if (!(std::isfinite(s.exposure) && s.exposure >= 0.0f)) throw UsageError("--exposure must be a finite number >= 0");
  if (!(s.cutoff > 0.0f && s.cutoff <= 1.0f)) throw UsageError("--cutoff must be in (0, 1]");
  if (s.ambient && !(glm::all(glm::greaterThanEqual(*s.ambient, glm::vec3(0.0f))) &&
                     std::isfinite(s.ambient->r + s.ambient->g + s.ambient->b)))
    throw UsageError("--ambient must be three finite values >= 0");
  if (s.path != RenderPath::Deferred && s.gbufferView())
    throw UsageError(std::string("--view ") + toString(s.view) + " shows the G-buffer and needs --path deferred");
}

Renderer::Renderer(const Scene& scene, const RenderSettings& settings)
    : scene_(scene),
      settings_(checked(settings)),
      layout_(layoutFor(scene, settings_)),
      shaders_(layout_.defines()),
      gpuScene_(scene),
      targets_(settings.width, settings.height, settings.hdrFormat, layout_),
      emptyVao_(makeEmptyVao()),
      gbufferPass_(std::make_unique<GBufferPass>()),
      lightingPass_(std::make_unique<LightingPass>()),
      fullscreenPass_(std::make_unique<FullscreenLightingPass>()),
      tiledPass_(std::make_unique<TiledLightingPass>()),
      forwardPass_(std::make_unique<ForwardPhongPass>()),
      gouraudPass_(std::make_unique<ForwardGouraudPass>()),
      toneMapPass_(std::make_unique<ToneMapPass>()),
      debugViewPass_(std::make_unique<DebugViewPass>()) {
  const float aspect = static_cast<float>(settings.width) / static_cast<float>(settings.height);
  const Bounds bounds = scene.bounds();
  camera_ = scene.camera ? *scene.camera : Camera::framing(bounds, aspect);
  // The depth ramp and position scale of the debug views span the scene's bounds as the camera sees them.
  const float distance = bounds.valid() ? static_cast<float>(glm::length(glm::dvec3(camera_.view() * glm::dvec4(glm::dvec3(bounds.center()), 1.0)))) : 1.0f;
  extent_ = bounds.valid() ? std::max(bounds.radius(), 1e-6f) : 1.0f;
  depthRange_ = glm::vec2(std::max(distance - extent_, 0.0f), distance + extent_);
}

Renderer::~Renderer() = default;

void Renderer::setSettings(const RenderSettings& settings) {
  const bool relayout = settings.normals != settings_.normals || settings.positions != settings_.positions ||
                        settings.fullGBuffer != settings_.fullGBuffer || settings.model != settings_.model;
  const bool resize = relayout || settings.width != settings_.width || settings.height != settings_.height ||
                      settings.hdrFormat != settings_.hdrFormat;
  settings_ = checked(settings);
  if (relayout) rebuildLayout();
  else if (resize) targets_ = FrameTargets(settings.width, settings.height, settings.hdrFormat, layout_);
}

void Renderer::rebuildLayout() {
  layout_ = layoutFor(scene_, settings_);
  shaders_ = ShaderLibrary(layout_.defines());
  targets_ = FrameTargets(settings_.width, settings_.height, settings_.hdrFormat, layout_);
}

glm::vec3 Renderer::ambient() const { return settings_.ambient.value_or(scene_.ambient.value_or(glm::vec3(0.03f))); }

void Renderer::render() {
  // Lights may have been added since the shaders were built: a light type they lack means new variants.
  unsigned types = 0;
  for (const auto& light : scene_.lights) types |= 1u << light.type();
  if (types & ~layout_.lightTypes) rebuildLayout();
  const float aspect = static_cast<float>(settings_.width) / static_cast<float>(settings_.height);
  const glm::dmat4 view = camera_.view();
  const glm::mat4 projection = camera_.projection(aspect);
  const gpu::FrameData data{projection, glm::inverse(projection), glm::vec4(ambient(), 0.0f), termWeights(settings_.view),
                            glm::ivec4(settings_.model ? static_cast<int>(*settings_.model) : -1, settings_.toonSpecular, 0, 0)};
  frameData_.upload(&data, sizeof data);
  frameData_.bindBase(GL_UNIFORM_BUFFER, BINDING_FRAME);
  lights_.update(scene_.lights, view, settings_.cutoff);
  const char* warning = accuracyWarning(settings_, static_cast<std::size_t>(lights_.spheres.count + lights_.cones.count));
  if (warning && warning != warned_) log::warn("{}: {}", scene_.source, warning);
  warned_ = warning;

  const glm::vec4 background(settings_.view == View::Final ? scene_.background : glm::vec3(0.0f), 0.0f);
  const FrameContext frame{settings_, gpuScene_, lights_,   targets_, shaders_,        view,
                           projection, background, depthRange_, extent_, emptyVao_.id()};

  passTimes_.clear();
  auto run = [&](const char* name, const std::function<void()>& pass) {
    if (passClock_ == PassClock::Off) return pass();
    if (passClock_ == PassClock::TimerQuery) {
      if (queries_.size() <= passTimes_.size()) {
        GLuint id = 0;
        glCreateQueries(GL_TIME_ELAPSED, 1, &id);
        queries_.emplace_back(id);
      }
      glBeginQuery(GL_TIME_ELAPSED, queries_[passTimes_.size()].id());
      pass();
      glEndQuery(GL_TIME_ELAPSED);
      passTimes_.push_back({name, 0.0});  // read back after the frame, without stalling between passes
      return;
    }
    glFinish();
    const auto start = std::chrono::steady_clock::now();
    pass();
    glFinish();
    passTimes_.push_back({name, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count()});
  };
  const std::pair<const char*, std::function<void()>> passes[] = {
      {"GBufferPass", [&] { gbufferPass_->execute(frame); }},
      {"LightingPass", [&] { lightingPass_->execute(frame); }},
      {"FullscreenLightingPass", [&] { fullscreenPass_->execute(frame); }},
      {"TiledLightingPass", [&] { tiledPass_->execute(frame); }},
      {"ForwardPhongPass", [&] { forwardPass_->execute(frame); }},
      {"ForwardGouraudPass", [&] { gouraudPass_->execute(frame); }},
      {"ToneMapPass", [&] { toneMapPass_->execute(frame); }},
      {"DebugViewPass", [&] { debugViewPass_->execute(frame); }}};
  for (const char* name : framePasses(settings_, static_cast<std::size_t>(lights_.spheres.count + lights_.cones.count)))
    for (const auto& [passName, pass] : passes)
      if (std::string_view(passName) == name) run(name, pass);
  if (passClock_ == PassClock::TimerQuery)
    for (std::size_t i = 0; i < passTimes_.size(); ++i) {
      GLuint64 ns = 0;
      glGetQueryObjectui64v(queries_[i].id(), GL_QUERY_RESULT, &ns);
      passTimes_[i].ms = static_cast<double>(ns) * 1e-6;
    }
  glBindVertexArray(0);
}

HdrImage Renderer::readHdr() const {
  return gl::readPixels<float>(targets_.hdrFbo.id(), GL_COLOR_ATTACHMENT0, targets_.width, targets_.height);
}
LdrImage Renderer::readLdr() const {
  return gl::readPixels<std::uint8_t>(targets_.ldrFbo.id(), GL_COLOR_ATTACHMENT0, targets_.width, targets_.height);
}

}  // namespace illum
