#include "context/Context.hpp"

#include "util/Errors.hpp"
#include "util/Log.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <string>
#include <vector>

namespace illum {

namespace {

template <class F>
F extension(const char* name) {
  return reinterpret_cast<F>(eglGetProcAddress(name));
}

// A GPU when one is there (the device platform, as on a headless NVIDIA server), else Mesa
// surfaceless.
EGLDisplay openDisplay() {
  auto getPlatformDisplay = extension<PFNEGLGETPLATFORMDISPLAYEXTPROC>("eglGetPlatformDisplayEXT");
  auto queryDevices = extension<PFNEGLQUERYDEVICESEXTPROC>("eglQueryDevicesEXT");
  auto queryDeviceString = extension<PFNEGLQUERYDEVICESTRINGEXTPROC>("eglQueryDeviceStringEXT");
  if (!getPlatformDisplay) throw Error("egl: EGL_EXT_platform_base is missing");
  if (queryDevices) {
    EGLint count = 0;
    queryDevices(0, nullptr, &count);
    std::vector<EGLDeviceEXT> devices(static_cast<std::size_t>(count));
    queryDevices(count, devices.data(), &count);
    for (EGLDeviceEXT device : devices) {
      const char* exts = queryDeviceString ? queryDeviceString(device, EGL_EXTENSIONS) : nullptr;
      // Mesa's software device is reached more simply through the surfaceless platform below.
      if (exts && std::string(exts).find("EGL_MESA_device_software") != std::string::npos) continue;
      EGLDisplay display = getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, device, nullptr);
      if (display != EGL_NO_DISPLAY && eglInitialize(display, nullptr, nullptr)) return display;
    }
  }
  EGLDisplay display =
      getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (display == EGL_NO_DISPLAY || !eglInitialize(display, nullptr, nullptr))
    throw Error("egl: no device and no surfaceless platform could be initialised");
  return display;
}

class EglContext final : public Context {
public:
  EglContext() {
    display_ = openDisplay();
    if (!eglBindAPI(EGL_OPENGL_API)) fail("eglBindAPI(EGL_OPENGL_API)");
    const EGLint configAttributes[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE,
                                       EGL_OPENGL_BIT, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint configs = 0;
    if (!eglChooseConfig(display_, configAttributes, &config, 1, &configs) || configs == 0) {
      // Surfaceless displays may expose configs without pbuffer support; any GL config will do.
      const EGLint anyGl[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
      if (!eglChooseConfig(display_, anyGl, &config, 1, &configs) || configs == 0)
        fail("no OpenGL config");
    }
    const EGLint contextAttributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                                        4,
                                        EGL_CONTEXT_MINOR_VERSION,
                                        5,
                                        EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                        EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                        EGL_NONE};
    context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, contextAttributes);
    if (context_ == EGL_NO_CONTEXT) fail("could not create an OpenGL 4.5 core context");
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
      fail("eglMakeCurrent (surfaceless)");
    initialiseGl(reinterpret_cast<void* (*)(const char*)>(&eglGetProcAddress), "egl");
  }
  ~EglContext() override {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (context_ != EGL_NO_CONTEXT) eglDestroyContext(display_, context_);
    eglTerminate(display_);
  }
  Backend backend() const override { return Backend::EGL; }

private:
  [[noreturn]] void fail(const std::string& what) {
    const EGLint code = eglGetError();
    if (display_ != EGL_NO_DISPLAY) eglTerminate(display_);
    throw Error("egl: " + what + " failed (EGL error 0x" + std::to_string(code) + ")");
  }
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
};

}  // namespace

std::unique_ptr<Context> createEglContext() { return std::make_unique<EglContext>(); }

}  // namespace illum
