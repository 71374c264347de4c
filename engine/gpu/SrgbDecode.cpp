#include "gpu/SrgbDecode.hpp"

#include "gl/Buffer.hpp"
#include "gl/Program.hpp"
#include "gl/Texture.hpp"
#include "image/Srgb.hpp"
#include "shared/bindings.h"
#include "util/Log.hpp"

#include <fmt/format.h>
#include <cmath>
#include <map>
#include <string>
#include <vector>

namespace illum {

namespace {

// Each byte's decode as the GPU samples it, at the units a scene's base colour and light list use.
const std::string kProbe = fmt::format(R"(#version 450 core
layout(local_size_x = 256) in;
layout(binding = {}) uniform sampler2D uTexels;
layout(std430, binding = {}) buffer Decoded {{ float decoded[]; }};
void main() {{
  decoded[gl_LocalInvocationID.x] = texelFetch(uTexels, ivec2(gl_LocalInvocationID.x, 0), 0).r;
}}
)",
                                       UNIT_BASE_COLOR, BINDING_LIGHTS);

bool measure() {
  std::vector<std::uint8_t> bytes(256 * 4, 255);
  for (int i = 0; i < 256; ++i)
    bytes[static_cast<std::size_t>(i) * 4] = static_cast<std::uint8_t>(i);
  const gl::Texture texels =
      gl::Texture::image(bytes.data(), 256, 1, gl::ImageEncoding::SrgbDecodedByGpu);
  const gl::Program probe({{GL_COMPUTE_SHADER, kProbe, {"(the sRGB probe)"}}});
  gl::Buffer decoded;
  decoded.upload(nullptr, 256 * sizeof(float));
  texels.bind(UNIT_BASE_COLOR);
  glBindSampler(UNIT_BASE_COLOR, 0);
  decoded.bindBase(GL_SHADER_STORAGE_BUFFER, BINDING_LIGHTS);
  probe.use();
  glDispatchCompute(1, 1, 1);
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  std::vector<float> values(256);
  glGetNamedBufferSubData(decoded.id(), 0, 256 * sizeof(float), values.data());
  double worst = 0.0;
  for (int i = 1; i < 256; ++i) {
    const double exact = srgbToLinear(i / 255.0);
    worst = std::max(worst, std::abs(values[static_cast<std::size_t>(i)] - exact) / exact);
  }
  const bool exact = worst <= 1e-3 && values[0] == 0.0f;
  log::debug("sRGB textures: the GPU's decode is within {:.2g} relative of the exact curve: {}",
             worst, exact ? "used" : "decoded exactly on the CPU instead, into RGBA16F");
  return exact;
}

}  // namespace

bool gpuDecodesSrgbExactly() {
  static std::map<std::string, bool> measured;  // per GL_RENDERER
  const std::string renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const auto [it, added] = measured.try_emplace(renderer, false);
  if (added) it->second = measure();
  return it->second;
}

}  // namespace illum
