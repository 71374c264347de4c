#include "support/GlEnvironment.hpp"

#include "gl/Gl.hpp"

namespace illum::test {
namespace {

class ContextGLTest : public GLTest {};

TEST_F(ContextGLTest, OsmesaGivesOpenGL45Core) {
  GLint major = 0, minor = 0, profile = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
  EXPECT_GE(major * 10 + minor, 45);
  EXPECT_TRUE(profile & GL_CONTEXT_CORE_PROFILE_BIT);
  EXPECT_FALSE(context().renderer().empty());
}

// Not in the GLTest fixture, the one GL test that is not: it makes a GL error on purpose, to show
// that the fixture's check would see one.
TEST(ContextDebugOutputGLTest, AGlErrorIsCounted) {
  gl::resetErrorCount();
  glEnable(0xFFFF);  // invalid enum: KHR_debug must report it
  EXPECT_GE(gl::errorCount(), 1);
  gl::resetErrorCount();
}

}  // namespace
}  // namespace illum::test
