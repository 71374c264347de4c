#include "passes/ShadowPass.hpp"

#include "shared/bindings.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <limits>

namespace illum {

namespace {

using glm::dmat4;
using glm::dvec3;
using glm::dvec4;

// Rounded up to a step of 2^(1/8), so that a span that drifts as the camera moves keeps its value
// (and its cascades their size) between steps.
double quantised(double x) { return std::exp2(std::ceil(std::log2(x) * 8.0) / 8.0); }

std::array<dvec3, 8> corners(const Bounds& b) {
  std::array<dvec3, 8> c;
  for (int i = 0; i < 8; ++i)
    c[static_cast<std::size_t>(i)] =
        dvec3(i & 1 ? b.max.x : b.min.x, i & 2 ? b.max.y : b.min.y, i & 4 ? b.max.z : b.min.z);
  return c;
}

dmat4 lookFrom(const dvec3& eye, const dvec3& direction) {
  const dvec3 up = std::abs(direction.y) < 0.99 ? dvec3(0, 1, 0) : dvec3(1, 0, 0);
  return glm::lookAt(eye, eye + direction, up);
}

// How far the scene reaches from `eye`: the farthest corner of its bounds.
double farthest(const std::array<dvec3, 8>& scene, const dvec3& eye) {
  double d = 0.0;
  for (const auto& c : scene) d = std::max(d, glm::length(c - eye));
  return d;
}

// `reach`: a cascade's farthest view depth; unbounded for the last and for other maps.
// `nearOverFar`: a perspective map's, 0 for an orthographic one.
gpu::GpuShadowMap lookup(const dmat4& viewToMap, double texel, const ShadowSettings& s,
                         double reach, double nearOverFar) {
  return {glm::mat4(viewToMap),
          glm::vec4(static_cast<float>(texel), static_cast<float>(s.pcf / 2), s.normalOffset, 0.0f),
          glm::vec4(static_cast<float>(reach), static_cast<float>(nearOverFar), 0.0f, 0.0f)};
}

// The cascades of a directional light shining along `direction` (world).
void cascades(std::vector<ShadowView>& out, const dvec3& direction, const ShadowSettings& s,
              const dmat4& cameraView, const glm::mat4& projection,
              const std::array<dvec3, 8>& scene) {
  const dmat4 P(projection);
  const bool orthographic = P[3][3] != 0.0;
  const double cameraNear = orthographic ? (P[3][2] + 1.0) / P[2][2] : P[3][2] / (P[2][2] - 1.0);
  double nearest = std::numeric_limits<double>::max(), farthestDepth = 0.0;
  for (const auto& c : scene) {
    const double depth = -(cameraView * dvec4(c, 1.0)).z;
    nearest = std::min(nearest, depth);
    farthestDepth = std::max(farthestDepth, depth);
  }
  const double n = std::max(cameraNear, 1.0 / quantised(1.0 / std::max(nearest, 1e-30)));
  const double f = std::max(quantised(std::max(farthestDepth, 1e-30)), n * 2.0);
  const dmat4 toWorld = glm::inverse(cameraView);
  const dmat4 light = lookFrom(dvec3(0.0), direction);
  // The scene's depth along the light, which every cascade spans.
  double zMin = std::numeric_limits<double>::max(), zMax = std::numeric_limits<double>::lowest();
  for (const auto& c : scene) {
    const double z = (light * dvec4(c, 1.0)).z;
    zMin = std::min(zMin, z);
    zMax = std::max(zMax, z);
  }
  const double pad = 1e-3 * std::max(zMax - zMin, 1e-6);
  const auto splitAt = [&](int i) {
    const double t = static_cast<double>(i) / s.cascades;
    return s.split * n * std::pow(f / n, t) + (1.0 - s.split) * (n + (f - n) * t);
  };
  for (int i = 0; i < s.cascades; ++i) {
    // The slice's corners in the world, and their bounding sphere (its centre on the view axis).
    std::array<dvec3, 8> slice;
    dvec3 center(0.0);
    for (int k = 0; k < 8; ++k) {
      const double d = splitAt(i + (k >> 2));
      const double x = orthographic ? 1.0 / P[0][0] : d / P[0][0];
      const double y = orthographic ? 1.0 / P[1][1] : d / P[1][1];
      slice[static_cast<std::size_t>(k)] =
          dvec3(toWorld * dvec4(k & 1 ? x : -x, k & 2 ? y : -y, -d, 1.0));
      center += slice[static_cast<std::size_t>(k)] / 8.0;
    }
    double r = 0.0;
    for (const auto& c : slice) r = std::max(r, glm::length(c - center));
    r = quantised(r);
    const double texel = 2.0 * r / s.resolution;
    dvec3 c = dvec3(light * dvec4(center, 1.0));
    c.x = std::floor(c.x / texel) * texel;
    c.y = std::floor(c.y / texel) * texel;
    const dmat4 ortho = glm::ortho(c.x - r, c.x + r, c.y - r, c.y + r, -zMax - pad, -zMin + pad);
    const double reach = i + 1 < s.cascades ? splitAt(i + 1) : std::numeric_limits<float>::max();
    out.push_back(
        {{light, glm::mat4(ortho)}, lookup(ortho * light * toWorld, texel, s, reach, 0.0), true});
  }
}

// A perspective map from `eye` along `direction` (world), `tangent` the tangent of its half angle.
void perspective(std::vector<ShadowView>& out, const dvec3& eye, const dvec3& direction,
                 double tangent, double range, const ShadowSettings& s, const dmat4& cameraView,
                 const std::array<dvec3, 8>& scene) {
  const double far = std::max(std::min(range, farthest(scene, eye)) * 1.01, 1e-6);
  const dmat4 view = lookFrom(eye, direction);
  constexpr double kNearOverFar = 2e-3;
  const dmat4 projection = glm::perspective(2.0 * std::atan(tangent), 1.0, far * kNearOverFar, far);
  out.push_back({{view, glm::mat4(projection)},
                 lookup(projection * view * glm::inverse(cameraView), 2.0 * tangent / s.resolution,
                        s, std::numeric_limits<float>::max(), kNearOverFar),
                 false});
}

}  // namespace

std::vector<ShadowView> shadowViews(const ShadowLayout& shadows, const ShadowSettings& settings,
                                    const LightList& lights, const glm::mat4& projection,
                                    const Bounds& scene) {
  std::vector<ShadowView> views;
  if (!scene.valid()) return views;
  const auto box = corners(scene);
  const dmat4& cameraView = lights.view();
  const dmat4 toWorld = glm::inverse(cameraView);
  // Room for the kernel at a map's edge: the shaders use a map only inside it.
  const double margin = 1.0 + 2.0 * (settings.pcf / 2 + 2) / settings.resolution;
  for (const auto& caster : shadows.casters) {
    const gpu::GpuLight& l = lights.light(caster.light);
    const dvec3 direction = glm::normalize(dvec3(toWorld * dvec4(dvec3(l.directionType), 0.0)));
    const dvec3 eye(toWorld * dvec4(dvec3(l.positionRange), 1.0));
    const double range = l.positionRange.w;
    if (static_cast<int>(l.directionType.w) == LIGHT_DIRECTIONAL)
      cascades(views, direction, settings, cameraView, projection, box);
    else if (caster.layers == 1)
      perspective(views, eye, direction, l.spot.w * margin, range, settings, cameraView, box);
    else
      for (int axis = 0; axis < 6; ++axis) {
        dvec3 face(0.0);
        face[axis / 2] = axis % 2 ? -1.0 : 1.0;
        perspective(views, eye, face, margin, range, settings, cameraView, box);
      }
    views[static_cast<std::size_t>(caster.firstLayer)].map.info.w =
        static_cast<float>(caster.layers);
  }
  return views;
}

void ShadowPass::declare(const FrameSetup& setup, PassBuilder& io) const {
  const int size = setup.settings.shadows.resolution;
  io.read(resource::kScene);
  io.read(resource::kLights);
  io.createTexture(resource::kShadowMaps, GL_DEPTH_COMPONENT32F,
                   Extent::fixed(size, size, setup.shadows.layers));
  // The whole uniform block (6 KiB), which the shaders declare at its largest.
  io.createBuffer(resource::kShadowViews, ShadowLayout::kMaxLayers * sizeof(gpu::GpuShadowMap));
}

void ShadowPass::execute(const FrameContext& frame) {
  const ShadowSettings& s = frame.settings.shadows;
  const std::vector<ShadowView> views =
      shadowViews(frame.shadows, s, frame.lights(), frame.projection, frame.scene().bounds());
  std::vector<gpu::GpuShadowMap> maps;
  for (const auto& v : views) maps.push_back(v.map);
  const gl::Buffer& buffer = frame.buffer(resource::kShadowViews);
  glNamedBufferSubData(buffer.id(), 0, static_cast<GLsizeiptr>(maps.size() * sizeof maps[0]),
                       maps.data());
  // The lighting passes sample the maps with a depth compare, bilinear (2x2 PCF per tap).
  if (!compare_)
    compare_.emplace(gl::SamplerDesc{.minFilter = GL_LINEAR,
                                     .wrapS = GL_CLAMP_TO_EDGE,
                                     .wrapT = GL_CLAMP_TO_EDGE,
                                     .compare = GL_LEQUAL});
  compare_->bind(UNIT_SHADOW_MAPS);  // nothing else uses the unit (bindings.h)

  // Both sides of every triangle cast; a caster nearer than a map's near plane is clamped to it.
  gl::RenderState{.depthTest = true,
                  .depthFunc = GL_LESS,
                  .depthWrite = true,
                  .depthClamp = true,
                  .depthBiasSlope = s.slopeBias,
                  .depthBiasConstant = s.constantBias}
      .apply();
  const gl::Program& opaque = frame.shaders.program("mesh.vert", "depth.frag");
  const gl::Program& mask = frame.shaders.program("mesh.vert", "depth.frag", {"ALPHA_MASK"});
  for (std::size_t layer = 0; layer < views.size(); ++layer) {
    const gl::Framebuffer& target =
        frame.target({}, resource::kShadowMaps, static_cast<int>(layer));
    target.bind();
    const float far = 1.0f;
    glClearNamedFramebufferfv(target.id(), GL_DEPTH, 0, &far);
    frame.scene().draw(opaque, views[layer].draw, DrawQueue::Opaque,
                       {.materials = false, .cullBackFaces = false});
    frame.scene().draw(mask, views[layer].draw, DrawQueue::Mask, {.cullBackFaces = false});
  }
}

}  // namespace illum
