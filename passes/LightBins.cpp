#include "passes/LightBins.hpp"

#include "gl/Program.hpp"
#include "shared/bindings.h"

#include <algorithm>

namespace illum {

std::size_t LightBins::bytes(int width, int height) const {
  return static_cast<std::size_t>(columns(width)) * static_cast<std::size_t>(rows(height)) *
         static_cast<std::size_t>(2 * slices + capacity) * sizeof(GLuint);
}

std::vector<std::string> LightBins::defines() const {
  return {"BIN_TILE " + std::to_string(tile), "BIN_SLICES " + std::to_string(slices),
          "BIN_CAPACITY " + std::to_string(capacity)};
}

void LightBins::bind(const FrameContext& frame, const gl::Program& program) const {
  frame.buffer(resource::kLightBins).bindBase(GL_SHADER_STORAGE_BUFFER, BINDING_LIGHT_BINS);
  // The near plane from the projection (finite or infinite far plane alike); the far end is the
  // scene's far side: depths beyond either end fall into the end slices on both sides.
  const float near = frame.projection[3][2] / (frame.projection[2][2] - 1.0f);
  program.set("uBinDepth", glm::vec2(near, std::max(frame.depthRange.y, near * 2.0f)));
  program.set("uSize", glm::vec2(frame.width(), frame.height()));
  // The projection's diagonal gives the half-angle tangents of a symmetric frustum.
  program.set("uTanHalfFov",
              glm::vec2(1.0f / frame.projection[0][0], 1.0f / frame.projection[1][1]));
}

}  // namespace illum
