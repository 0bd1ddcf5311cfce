// OSMesa backend: an OpenGL 3.3 core context rendering into FBOs (the 1x1 window buffer is
// never drawn to).
#include <GL/osmesa.h>

#include <array>
#include <memory>
#include <string>

#include "render/gl_context.hpp"
#include "render/gl_native.hpp"

namespace kinviz::render {
namespace {

void* osmesaLoad(const char* name) {
  return reinterpret_cast<void*>(OSMesaGetProcAddress(name));
}

class OsmesaContext final : public NativeGlContext {
 public:
  OsmesaContext() {
    const int attribs[] = {OSMESA_FORMAT,
                           OSMESA_RGBA,
                           OSMESA_DEPTH_BITS,
                           0,
                           OSMESA_STENCIL_BITS,
                           0,
                           OSMESA_ACCUM_BITS,
                           0,
                           OSMESA_PROFILE,
                           OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION,
                           3,
                           OSMESA_CONTEXT_MINOR_VERSION,
                           3,
                           0};
    context_ = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!context_) {
      throw GlError(
          "osmesa: OSMesaCreateContextAttribs failed to create an OpenGL 3.3 core context "
          "(install libosmesa6 from Mesa >= 12, or try --gl egl)");
    }
  }
  ~OsmesaContext() override { OSMesaDestroyContext(context_); }

  void makeCurrent() override {
    if (!OSMesaMakeCurrent(context_, window_.data(), GL_UNSIGNED_BYTE, 1, 1)) {
      throw GlError("osmesa: OSMesaMakeCurrent failed (try --gl egl)");
    }
  }
  GlProcLoader loader() const override { return &osmesaLoad; }

 private:
  OSMesaContext context_ = nullptr;
  std::array<unsigned char, 4> window_{};
};

}  // namespace

std::unique_ptr<NativeGlContext> createOsmesaContext() {
  return std::make_unique<OsmesaContext>();
}

}  // namespace kinviz::render
