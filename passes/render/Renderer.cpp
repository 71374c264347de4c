#include "render/Renderer.hpp"

#include "frame/FrameContext.hpp"
#include "gl/Debug.hpp"
#include "gl/ReadPixels.hpp"
#include "gl/RenderState.hpp"
#include "passes/ExposurePass.hpp"
#include "shared/bindings.h"
#include "util/Errors.hpp"
#include "util/Log.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <chrono>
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

RenderSettings checked(const RenderSettings& settings) {
  GLint maxSize = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxSize);
  Renderer::validate(settings, maxSize);
  return settings;
}

}  // namespace

Lighting Renderer::lighting() const { return frame_.lighting; }

const char* Renderer::accuracyWarning(const RenderSettings& s, std::size_t boundedLights) {
  const bool volumes =
      s.path == RenderPath::Deferred && lightingFor(s.lighting, boundedLights) == Lighting::Volumes;
  if (volumes && (s.hdrFormat == GL_RGBA16F || s.hdrFormat == GL_R11F_G11F_B10F) &&
      boundedLights >= kHalfFloatVolumesLimit)
    return "light volumes blend each light into a half-float HDR target, whose sums round to 11 bits: where "
           "many lights overlap, their small contributions are lost (4096 overlapping lights measured 62% dark); "
           "use --lighting tiled or --hdr rgba32f";
  return nullptr;
}

void Renderer::validate(const RenderSettings& s, int maxTextureSize) {
  const std::string size = std::to_string(s.width) + "x" + std::to_string(s.height);
  if (s.width < 1 || s.height < 1) throw UsageError("--size " + size + " must be at least 1x1");
  if (s.width > maxTextureSize || s.height > maxTextureSize)
    throw UsageError("--size " + size + " is larger than the context's largest texture, " +
                     std::to_string(maxTextureSize) + "x" + std::to_string(maxTextureSize));
  if (!(std::isfinite(s.exposure) && s.exposure >= 0.0f))
    throw UsageError("--exposure must be a finite number >= 0");
  if (!(s.exposureKey >= 1e-3f && s.exposureKey <= 10.0f))
    throw UsageError("--exposure-key must be in [0.001, 10]");
  if (!(s.cutoff > 0.0f && s.cutoff <= 1.0f)) throw UsageError("--cutoff must be in (0, 1]");
  if (s.ambient && !(glm::all(glm::greaterThanEqual(*s.ambient, glm::vec3(0.0f))) &&
                     std::isfinite(s.ambient->r + s.ambient->g + s.ambient->b)))
    throw UsageError("--ambient must be three finite values >= 0");
  if (s.path != RenderPath::Deferred && s.gbufferView())
    throw UsageError(std::string("--view ") + toString(s.view) +
                     " shows the G-buffer and needs --path deferred");
  if (s.supersample < 1 || s.supersample > 16)
    throw UsageError("--supersample must be in [1, 16], not " + std::to_string(s.supersample));
  if (s.supersample > 1 && (s.gbufferView() || s.view == View::LightCount))
    throw UsageError(std::string("--supersample averages radiance; --view ") + toString(s.view) +
                     " is not radiance");
  if (s.supersample > 1 && (static_cast<long long>(s.width) * s.supersample > maxTextureSize ||
                            static_cast<long long>(s.height) * s.supersample > maxTextureSize))
    throw UsageError(fmt::format(
        "--size {} with --supersample {} renders {}x{}, larger than the context's largest texture, {}",
        size, s.supersample, static_cast<long long>(s.width) * s.supersample,
        static_cast<long long>(s.height) * s.supersample, maxTextureSize));
}

Renderer::Renderer(const Scene& scene, const RenderSettings& settings)
    : scene_(scene),
      crossovers_(crossoversOn(reinterpret_cast<const char*>(glGetString(GL_RENDERER)))),
      settings_(checked(settings)),
      shaders_("", shaderFiles_),
      gpuScene_(scene, settings.gpuSrgbDecode),
      emptyVao_(makeEmptyVao()) {
  if (!crossovers_.measured && settings.lighting == Lighting::Auto)
    log::info("--lighting auto: no crossovers measured on {}; using llvmpipe's",
              reinterpret_cast<const char*>(glGetString(GL_RENDERER)));
  rebuildFrame(settings_);
  gpuScene_.setAnisotropy(settings_.anisotropy);
  if (settings.lighting != Lighting::Auto && frame_.lighting != settings.lighting)
    log::warn("{}: --lighting {} needs a perspective camera; the orthographic one lights by {}",
              scene.source, toString(settings.lighting), toString(frame_.lighting));
  const float aspect = static_cast<float>(settings.width) / static_cast<float>(settings.height);
  const Bounds bounds = scene.bounds();
  camera_ = scene.camera ? *scene.camera : Camera::framing(bounds, aspect);
  // The depth ramp and position scale of the debug views span the scene's bounds as the camera sees
  // them.
  const float distance = bounds.valid()
                             ? static_cast<float>(glm::length(glm::dvec3(
                                   camera_.view() * glm::dvec4(glm::dvec3(bounds.center()), 1.0))))
                             : 1.0f;
  extent_ = bounds.valid() ? std::max(bounds.radius(), 1e-6f) : 1.0f;
  depthRange_ = glm::vec2(std::max(distance - extent_, 0.0f), distance + extent_);
}

Renderer::~Renderer() = default;

void Renderer::setSettings(const RenderSettings& settings) {
  if (settings == settings_) return;  // the viewer sets them every frame
  if (settings.gpuSrgbDecode != settings_.gpuSrgbDecode)
    throw std::logic_error("the sRGB decode is chosen when the renderer is made");
  if (settings.anisotropy != settings_.anisotropy) gpuScene_.setAnisotropy(settings.anisotropy);
  rebuildFrame(checked(settings));
}

// All or nothing: where the new resources cannot be made, the renderer keeps its frame and
// settings.
void Renderer::rebuildFrame(const RenderSettings& settings) {
  Frame frame = buildFrame(scene_, settings, crossovers_);
  resources_.allocate(frame.plan, frame.settings.width, frame.settings.height);
  // Lights past the shadow bounds, said once per frame built (a viewer rebuilds rarely).
  for (const auto& dropped : frame.shadows.dropped) log::warn("{}: {}", scene_.source, dropped);
  settings_ = settings;
  frame_ = std::move(frame);
  // New variants: the programs built so far are for another layout.
  const std::string defines = frame_.layout.defines() + frame_.variants.source();
  if (defines != shaderDefines_) {
    shaders_ = ShaderLibrary(defines, shaderFiles_);
    shaderDefines_ = defines;
  }
}

glm::vec3 Renderer::ambient() const {
  return settings_.ambient.value_or(scene_.ambient.value_or(glm::vec3(0.03f)));
}

void Renderer::render() {
  // Lights may have been added since the frame was built: a light type its shaders lack, or a count
  // that changes what Auto picks, means a new frame.
  unsigned types = 0;
  for (const auto& light : scene_.lights) types |= 1u << light.type();
  if ((types & ~frame_.needs.lightTypes) ||
      sceneLighting(scene_, settings_, crossovers_) != frame_.lighting ||
      frameSettings(scene_, settings_, crossovers_).hdrFormat != frame_.settings.hdrFormat ||
      ShadowLayout::of(scene_.lights, settings_.shadows) != frame_.shadows)
    rebuildFrame(settings_);
  const float aspect = static_cast<float>(settings_.width) / static_cast<float>(settings_.height);
  const glm::dmat4 view = camera_.view();
  const glm::mat4 projection = camera_.projection(aspect);
  const gpu::FrameData data{projection, glm::inverse(projection), glm::vec4(ambient(), 0.0f),
                            termWeights(settings_.view),
                            glm::ivec4(settings_.model ? static_cast<int>(*settings_.model) : -1,
                                       settings_.toonSpecular, 0, 0)};
  frameData_.upload(&data, sizeof data);
  frameData_.bindBase(GL_UNIFORM_BUFFER, BINDING_FRAME);
  lights_.update(scene_.lights, view, settings_.cutoff, frame_.shadows);
  gpuScene_.pose(shaders_);
  gpuScene_.sort(view);
  const char* warning = accuracyWarning(
      settings_, static_cast<std::size_t>(lights_.spheres.count + lights_.cones.count));
  if (warning && warning != warned_) log::warn("{}: {}", scene_.source, warning);
  warned_ = warning;

  const glm::vec4 background(settings_.view == View::Final ? scene_.background : glm::vec3(0.0f),
                             0.0f);
  FrameContext frame(frame_.settings, frame_.layout, frame_.shadows, gpuScene_, lights_, resources_,
                     shaders_);
  frame.view = view;
  frame.projection = projection;
  frame.background = background;
  frame.depthRange = depthRange_;
  frame.extent = extent_;
  frame.emptyVao = emptyVao_.id();
  frame.adaptation = adaptation_;
  adaptation_ = 1.0f;

  passTimes_.clear();
  for (const auto& step : frame_.plan.steps()) {
    frame.io = &step.io;
    const auto execute = [&] {
      gl::DebugGroup group(step.pass->name());
      gl::RenderState{}.apply();  // each pass starts from the default state and applies its own
      step.pass->execute(frame);
    };
    const char* name = step.pass->name();
    if (passClock_ == PassClock::Off) {
      execute();
    } else if (passClock_ == PassClock::TimerQuery) {
      if (queries_.size() <= passTimes_.size()) {
        GLuint id = 0;
        glCreateQueries(GL_TIME_ELAPSED, 1, &id);
        queries_.emplace_back(id);
      }
      glBeginQuery(GL_TIME_ELAPSED, queries_[passTimes_.size()].id());
      execute();
      glEndQuery(GL_TIME_ELAPSED);
      // read back after the frame, without stalling between passes
      passTimes_.push_back({name, 0.0});
    } else {
      glFinish();
      const auto start = std::chrono::steady_clock::now();
      execute();
      glFinish();
      passTimes_.push_back(
          {name, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                     .count()});
    }
  }
  if (passClock_ == PassClock::TimerQuery)
    for (std::size_t i = 0; i < passTimes_.size(); ++i) {
      GLuint64 ns = 0;
      glGetQueryObjectui64v(queries_[i].id(), GL_QUERY_RESULT, &ns);
      passTimes_[i].ms = static_cast<double>(ns) * 1e-6;
    }
  glBindVertexArray(0);
}

void Renderer::adaptExposure(double seconds) {
  adaptation_ = static_cast<float>(1.0 - std::exp(-std::max(0.0, seconds) / kAdaptationSeconds));
}

float Renderer::exposure() const {
  if (!settings_.autoExposure || !resources_.has(resource::kExposure)) return settings_.exposure;
  ExposurePass::Measured measured{};
  glGetNamedBufferSubData(resources_.buffer(resource::kExposure).id(), 0, sizeof measured,
                          &measured);
  return measured.exposure;
}

HdrImage Renderer::readHdr() const {
  const std::string& hdr = resource::hdrOutput(settings_.supersample);
  if (!resources_.has(hdr))
    throw Error(std::string("the ") + toString(settings_.view) +
                " view shows a G-buffer channel and has no HDR image: save it as .png");
  return gl::readPixels<float>(resources_.framebuffer({hdr}).id(), GL_COLOR_ATTACHMENT0,
                               settings_.width, settings_.height);
}
LdrImage Renderer::readLdr() const {
  return gl::readPixels<std::uint8_t>(ldrFramebuffer().id(), GL_COLOR_ATTACHMENT0, settings_.width,
                                      settings_.height);
}
const gl::Framebuffer& Renderer::ldrFramebuffer() const {
  return resources_.framebuffer({resource::ldrOutput(settings_.edgeFiltered())});
}

}  // namespace illum
