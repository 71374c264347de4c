#include "PairFloor.hpp"

#include "gl/Buffer.hpp"
#include "gpu/ShaderLibrary.hpp"

#include <algorithm>
#include <chrono>
#include <vector>

namespace illum::bench {

double pairFloorNs(int width, int height) {
  constexpr int kLights = 64, kRuns = 5;
  ShaderLibrary shaders("");
  const gl::Program& program = shaders.compute("pair_floor.comp", {"HAS_BLINN_PHONG", "HAS_POINT"});
  const auto pixels = static_cast<GLuint>(width) * static_cast<GLuint>(height);
  const GLuint groups = (pixels + 63) / 64;
  gl::Buffer sums;
  sums.upload(nullptr, static_cast<std::size_t>(groups) * 64 * 16);
  sums.bindBase(GL_SHADER_STORAGE_BUFFER, 0);
  program.use();
  program.set("uLights", kLights);
  program.set("uWidth", width);
  std::vector<double> ms;
  for (int run = 0; run <= kRuns; ++run) {  // the first warms up (and compiles, on llvmpipe)
    glFinish();
    const auto start = std::chrono::steady_clock::now();
    glDispatchCompute(groups, 1, 1);
    glFinish();
    if (run > 0)
      ms.push_back(
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
              .count());
  }
  std::sort(ms.begin(), ms.end());
  return ms[ms.size() / 2] * 1e6 / (static_cast<double>(pixels) * kLights);
}

}  // namespace illum::bench
