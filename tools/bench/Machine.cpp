#include "Machine.hpp"

#include "gl/Buffer.hpp"
#include "gl/Program.hpp"

#include <fmt/format.h>
#include <cctype>
#include <fstream>
#include <sstream>
#include <thread>

namespace illum::bench {

namespace {

// The subgroup size as a shader sees it: what the lighting passes' light batches are made of.
int measureSubgroupSize() {
  GLint count = 0;
  glGetIntegerv(GL_NUM_EXTENSIONS, &count);
  bool ballot = false;
  for (GLint i = 0; i < count; ++i)
    ballot |= std::string(reinterpret_cast<const char*>(
                  glGetStringi(GL_EXTENSIONS, static_cast<GLuint>(i)))) == "GL_ARB_shader_ballot";
  if (!ballot) return 0;
  const gl::Program program(
      {{GL_COMPUTE_SHADER,
        "#version 450\n#extension GL_ARB_shader_ballot : require\n"
        "layout(local_size_x = 64) in;\n"
        "layout(std430, binding = 0) writeonly buffer Out { uint size; };\n"
        "void main() { if (gl_LocalInvocationIndex == 0u) size = gl_SubGroupSizeARB; }\n",
        {"subgroup size"}}});
  gl::Buffer out;
  const GLuint zero = 0;
  out.upload(&zero, sizeof zero);
  out.bindBase(GL_SHADER_STORAGE_BUFFER, 0);
  program.use();
  glDispatchCompute(1, 1, 1);
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  GLuint size = 0;
  glGetNamedBufferSubData(out.id(), 0, sizeof size, &size);
  return static_cast<int>(size);
}

}  // namespace

Machine Machine::current() {
  Machine m;
  std::ifstream info("/proc/cpuinfo");
  for (std::string line; std::getline(info, line);) {
    const auto colon = line.find(':');
    if (colon == std::string::npos) continue;
    const std::string key = line.substr(0, line.find_last_not_of(" \t", colon - 1) + 1);
    const std::string value = line.substr(std::min(line.size(), colon + 2));
    if (key == "model name" && m.cpu.empty()) m.cpu = value;
    if (key == "flags" && m.extensions.empty()) {
      std::istringstream flags(value);
      bool avx2 = false, avx512 = false;
      for (std::string f; flags >> f;) avx2 |= f == "avx2", avx512 |= f == "avx512f";
      if (avx2) m.extensions.push_back("AVX2");
      if (avx512) m.extensions.push_back("AVX-512");
    }
  }
  if (m.cpu.empty()) m.cpu = "unknown CPU";
  m.cores = std::thread::hardware_concurrency();
  m.renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  // "llvmpipe (LLVM 15.0.6, 256 bits)": the number before " bits"
  if (const auto end = m.renderer.find(" bits");
      m.renderer.rfind("llvmpipe", 0) == 0 && end != std::string::npos) {
    auto begin = end;
    while (begin > 0 && std::isdigit(static_cast<unsigned char>(m.renderer[begin - 1]))) --begin;
    if (begin < end) m.vectorBits = std::stoi(m.renderer.substr(begin, end - begin));
  }
  m.subgroupSize = measureSubgroupSize();
  return m;
}

nlohmann::json Machine::json() const {
  return {{"cpu", cpu},           {"extensions", extensions},  {"cores", cores},
          {"renderer", renderer}, {"vector_bits", vectorBits}, {"subgroup_size", subgroupSize}};
}

std::string Machine::describe() const {
  std::string ext;
  for (const auto& e : extensions) ext += (ext.empty() ? "" : ", ") + e;
  return fmt::format("{}, {} cores ({}), {}{}{}", cpu, cores, ext.empty() ? "no AVX2" : ext,
                     renderer, vectorBits ? fmt::format(", vectors of {} bits", vectorBits) : "",
                     subgroupSize ? fmt::format(", subgroups of {}", subgroupSize) : "");
}

}  // namespace illum::bench
