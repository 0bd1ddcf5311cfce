// OSMesa backend: an OpenGL 3.3 core context rendering into FBOs (the 1x1 window buffer is
// never drawn to). libOSMesa is loaded with dlopen on first use: it pulls in LLVM, whose
// start-up cost every kinviz command would otherwise pay (eval, check, compare draw nothing).
#include <GL/osmesa.h>
#include <dlfcn.h>

#include <array>
#include <memory>
#include <string>

#include "render/backends/gl/gl_context.hpp"
#include "render/backends/gl/gl_native.hpp"

namespace kinviz::render {
namespace {

// The four OSMesa entry points kinviz uses, from the library loaded at run time.
struct OsmesaApi {
  decltype(&OSMesaCreateContextAttribs) create_context_attribs = nullptr;
  decltype(&OSMesaDestroyContext) destroy_context = nullptr;
  decltype(&OSMesaMakeCurrent) make_current = nullptr;
  decltype(&OSMesaGetProcAddress) get_proc_address = nullptr;
};

template <typename F>
void resolve(void* library, const char* name, F& out) {
  out = reinterpret_cast<F>(dlsym(library, name));
  if (!out)
    throw GlError(std::string("osmesa: libOSMesa has no ") + name + " (install libosmesa6)");
}

const OsmesaApi& osmesa() {
  static const OsmesaApi api = [] {
    void* library = dlopen("libOSMesa.so.8", RTLD_NOW | RTLD_LOCAL);
    if (!library) library = dlopen("libOSMesa.so", RTLD_NOW | RTLD_LOCAL);
    if (!library) {
      const char* why = dlerror();
      throw GlError(std::string("osmesa: cannot load libOSMesa.so.8 (") + (why ? why : "?") +
                    "); install the Debian package libosmesa6, or try --gl egl");
    }
    OsmesaApi a;
    resolve(library, "OSMesaCreateContextAttribs", a.create_context_attribs);
    resolve(library, "OSMesaDestroyContext", a.destroy_context);
    resolve(library, "OSMesaMakeCurrent", a.make_current);
    resolve(library, "OSMesaGetProcAddress", a.get_proc_address);
    return a;  // the library stays loaded for the process lifetime
  }();
  return api;
}

void* osmesaLoad(const char* name) {
  return reinterpret_cast<void*>(osmesa().get_proc_address(name));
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
    context_ = osmesa().create_context_attribs(attribs, nullptr);
    if (!context_) {
      throw GlError(
          "osmesa: OSMesaCreateContextAttribs failed to create an OpenGL 3.3 core context "
          "(install libosmesa6 from Mesa >= 12, or try --gl egl)");
    }
  }
  ~OsmesaContext() override { osmesa().destroy_context(context_); }

  void makeCurrent() override {
    if (!osmesa().make_current(context_, window_.data(), GL_UNSIGNED_BYTE, 1, 1)) {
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
