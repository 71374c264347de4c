#include "support/GlEnvironment.hpp"

#include "gl/Gl.hpp"
#include "gl/Program.hpp"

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

// A shader that does not compile is one line of error (the log escapes a newline, so a log of
// several lines printed "\x0a"), each of the compiler's messages naming its file and line.
TEST_F(ContextGLTest, ACompileErrorIsOneLineNamingEachFile) {
  const std::string source =
      "#version 450 core\nout vec4 c;\nvoid main() { c = missing(1.0); c = nope; }\n";
  try {
    gl::Program({{GL_FRAGMENT_SHADER, source, {"broken.frag"}}});
    FAIL() << "compiled";
  } catch (const std::exception& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    EXPECT_EQ(what.rfind("shader compilation failed: broken.frag:3: error", 0), 0u) << what;
    EXPECT_NE(what.find("; broken.frag:3: error"), std::string::npos) << what;
  }
  gl::resetErrorCount();  // Mesa reports the failed compile through KHR_debug too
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
