#include "context/Context.hpp"

#include "gl/Gl.hpp"
#include "util/Errors.hpp"

// osmesa.h pulls in GL/gl.h, which glad has already replaced; it only needs these two macros.
#ifndef GLAPI
#define GLAPI extern
#endif
#ifndef GLAPIENTRY
#define GLAPIENTRY
#endif
#include <GL/osmesa.h>

#include <vector>

namespace illum {

namespace {

class OsmesaContext final : public Context {
public:
  OsmesaContext() {
    const int attributes[] = {OSMESA_FORMAT,
                              OSMESA_RGBA,
                              OSMESA_DEPTH_BITS,
                              0,
                              OSMESA_PROFILE,
                              OSMESA_CORE_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION,
                              4,
                              OSMESA_CONTEXT_MINOR_VERSION,
                              5,
                              0};
    context_ = OSMesaCreateContextAttribs(attributes, nullptr);
    if (!context_) throw Error("osmesa: could not create an OpenGL 4.5 core context");
    // The engine renders into its own framebuffers; OSMesa still wants a bound colour buffer.
    if (!OSMesaMakeCurrent(context_, pixel_.data(), GL_UNSIGNED_BYTE, 1, 1)) {
      OSMesaDestroyContext(context_);
      throw Error("osmesa: could not make the context current");
    }
    initialiseGl(reinterpret_cast<void* (*)(const char*)>(&OSMesaGetProcAddress), "osmesa");
  }
  ~OsmesaContext() override { OSMesaDestroyContext(context_); }
  Backend backend() const override { return Backend::OSMesa; }

private:
  OSMesaContext context_ = nullptr;
  std::vector<unsigned char> pixel_ = std::vector<unsigned char>(4);
};

}  // namespace

std::unique_ptr<Context> createOsmesaContext() { return std::make_unique<OsmesaContext>(); }

}  // namespace illum
