#include "render/GBufferLayout.hpp"

namespace illum {

std::string gbufferDefines() {
  std::string out;
  for (std::size_t i = 0; i < kGBufferChannels.size(); ++i)
    out += "#define " + std::string(kGBufferChannels[i].define) + " " + std::to_string(i) + "\n";
  return out;
}

int gbufferBytesPerPixel() {
  int bytes = kDepthBytesPerPixel;
  for (const auto& c : kGBufferChannels) bytes += c.bytesPerPixel;
  return bytes;
}

}  // namespace illum
