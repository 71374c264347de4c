#include "gpu/ShaderLibrary.hpp"

#include <gtest/gtest.h>
#include <algorithm>

namespace illum {
namespace {

TEST(ShaderLibraryTest, IncludesExpandOnceWithLineDirectives) {
  const ShaderLibrary library("#define COMMON 1\n");
  const gl::ShaderStage stage = library.preprocess(GL_FRAGMENT_SHADER, "gbuffer.frag", {"VARIANT"});
  EXPECT_EQ(stage.source.rfind("#version 450 core\n#define COMMON 1\n#define VARIANT\n", 0), 0u);
  // gbuffer.frag includes frame.glsl and material.glsl, which both pull in light_data.h: once only.
  EXPECT_EQ(stage.files.front(), "gbuffer.frag");
  EXPECT_EQ(std::count(stage.files.begin(), stage.files.end(), "shared/light_data.h"), 1);
  std::size_t structs = 0;
  for (std::size_t pos = 0; (pos = stage.source.find("struct GpuLight", pos)) != std::string::npos;
       ++pos)
    ++structs;
  EXPECT_EQ(structs, 1u);
  // Each file starts at its own line 1 and the includer resumes after the #include line.
  EXPECT_NE(stage.source.find("#line 1 1\n"), std::string::npos);
  EXPECT_EQ(stage.source.find("#include"), std::string::npos);
}

TEST(ShaderLibraryTest, UnknownFileIsAnError) {
  const ShaderLibrary library("");
  EXPECT_THROW(library.preprocess(GL_VERTEX_SHADER, "no_such.vert", {}), std::runtime_error);
}

}  // namespace
}  // namespace illum
