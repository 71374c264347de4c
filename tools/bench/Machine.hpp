#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace illum::bench {

// What a bench ran on, so that every figure names its machine: the CPU, its vector extensions and
// cores, the GL renderer, llvmpipe's vector width (LP_NATIVE_VECTOR_WIDTH, else its default) and
// the subgroup size a compute shader measures. Needs a current GL context.
struct Machine {
  std::string cpu;                      // /proc/cpuinfo's model name
  std::vector<std::string> extensions;  // of AVX2, AVX-512 (the widths llvmpipe can use)
  unsigned cores = 0;
  std::string renderer;  // GL_RENDERER
  int vectorBits = 0;    // llvmpipe's, from its renderer string; 0 on any other
  int subgroupSize = 0;  // gl_SubGroupSizeARB; 0 without GL_ARB_shader_ballot

  static Machine current();
  nlohmann::json json() const;
  std::string describe() const;  // "AMD EPYC, 2 cores (AVX2, AVX-512), llvmpipe 256 bits, ..."
};

}  // namespace illum::bench
