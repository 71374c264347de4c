#pragma once
#include "frame/FrameNeeds.hpp"

#include <string>
#include <vector>

namespace illum {

// The shader variants of a frame: the GLSL defines that compile in what a scene uses (a shading
// model, a light type, normal maps, ...), each turned on by one need of the scene. The registry
// (ShaderVariants.cpp) is the one table of them: a new feature adds a row, and every shader and
// `illum info` sees it. Without a HAS_<MODEL> or HAS_<LIGHT> at all, lighting.glsl compiles every
// one in.
struct ShaderVariants {
  struct Variant {
    const char* define;
    bool (*on)(const FrameNeeds&);
  };
  static const std::vector<Variant>& registry();

  std::vector<std::string> defines;  // those on, in registry order

  static ShaderVariants of(const FrameNeeds& needs);
  bool has(const std::string& define) const;
  std::string source() const;  // "#define HAS_PHONG\n..."
};

}  // namespace illum
