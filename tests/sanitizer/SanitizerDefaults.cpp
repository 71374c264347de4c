// Built into every program of a sanitizer build (tools/build.sh --sanitize), so the tests, and the
// `illum` processes the CLI tests start, run with these settings without any environment.
extern "C" {

const char* __asan_default_options() {
  return "detect_leaks=1:strict_string_checks=1:check_initialization_order=1";
}

const char* __ubsan_default_options() { return "print_stacktrace=1:halt_on_error=1"; }

// Allocations the system libraries keep until exit (Mesa's llvmpipe and its LLVM JIT, the GL
// dispatch, X11 and GLFW for the viewer, OpenImageIO's caches). illum's own code is not listed: a
// leak there fails.
const char* __lsan_default_suppressions() {
  return "leak:libLLVM\nleak:libOSMesa\nleak:libgallium\nleak:swrast_dri\nleak:libEGL_mesa\nleak:libglapi\n"
         "leak:libGLX_mesa\nleak:libGLdispatch\nleak:libX11\nleak:libxcb\nleak:libglfw\nleak:libOpenImageIO\n"
         "leak:libfontconfig\n";
}
}
