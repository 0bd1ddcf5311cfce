// EGL backend: Mesa's surfaceless platform (EGL_MESA_platform_surfaceless), which runs on a
// machine without GPU or display server (llvmpipe) and on render nodes when there is a GPU.
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdio>
#include <cstring>
#include <memory>
#include <mutex>
#include <string>

#include "render/backends/gl/gl_context.hpp"
#include "render/backends/gl/gl_native.hpp"

namespace kinviz::render {
namespace {

void* eglLoad(const char* name) {
  return reinterpret_cast<void*>(eglGetProcAddress(name));
}

std::string eglErrorHex() {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%04x", static_cast<unsigned>(eglGetError()));
  return buf;
}

bool hasExtension(const char* list, const char* name) {
  if (!list) return false;
  const std::size_t n = std::strlen(name);
  for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += n) {
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  }
  return false;
}

// The surfaceless display is one per process, initialised by the first context and kept for the
// process lifetime: eglTerminate would unload the driver while contexts of other renderers (or
// its own exit-time clean-up) may still need it, and re-initialising costs a driver load.
std::mutex display_mutex;
EGLDisplay shared_display = EGL_NO_DISPLAY;
int display_users = 0;

EGLDisplay acquireDisplay() {
  std::lock_guard lock(display_mutex);
  if (shared_display == EGL_NO_DISPLAY) {
    const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!hasExtension(client, "EGL_MESA_platform_surfaceless")) {
      throw GlError(
          "egl: EGL_MESA_platform_surfaceless is not available (install libegl-mesa0, or try "
          "--gl osmesa)");
    }
    EGLDisplay display = EGL_NO_DISPLAY;
    if (auto get_ext = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
            eglGetProcAddress("eglGetPlatformDisplayEXT"))) {
      display = get_ext(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    } else {
      display = eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    }
    if (display == EGL_NO_DISPLAY) {
      throw GlError("egl: no surfaceless display (EGL error " + eglErrorHex() +
                    "; install libegl-mesa0, or try --gl osmesa)");
    }
    EGLint major = 0, minor = 0;
    if (!eglInitialize(display, &major, &minor)) {
      throw GlError("egl: eglInitialize failed on the surfaceless display (EGL error " +
                    eglErrorHex() +
                    "; install libegl-mesa0 and libgl1-mesa-dri, or try --gl osmesa)");
    }
    shared_display = display;
  }
  ++display_users;
  return shared_display;
}

void releaseDisplay() {
  std::lock_guard lock(display_mutex);
  --display_users;
}

class EglContext final : public NativeGlContext {
 public:
  EglContext() : display_(acquireDisplay()) {
    try {
      create();
    } catch (...) {
      releaseDisplay();
      throw;
    }
  }
  ~EglContext() override {
    if (eglGetCurrentContext() == context_) {
      eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    }
    eglDestroyContext(display_, context_);
    releaseDisplay();
  }

  void makeCurrent() override {
    eglBindAPI(EGL_OPENGL_API);
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) {
      throw GlError("egl: eglMakeCurrent without surface failed (EGL error " + eglErrorHex() +
                    "; try --gl osmesa)");
    }
  }
  GlProcLoader loader() const override { return &eglLoad; }

 private:
  void create() {
    const char* extensions = eglQueryString(display_, EGL_EXTENSIONS);
    if (!hasExtension(extensions, "EGL_KHR_surfaceless_context")) {
      throw GlError("egl: the display lacks EGL_KHR_surfaceless_context (try --gl osmesa)");
    }
    if (!eglBindAPI(EGL_OPENGL_API)) {
      throw GlError("egl: desktop OpenGL is not supported by this EGL (EGL error " + eglErrorHex() +
                    "; try --gl osmesa)");
    }
    EGLConfig config = nullptr;
    const EGLint config_attribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EGLint count = 0;
    if (!eglChooseConfig(display_, config_attribs, &config, 1, &count) || count < 1) {
      if (!hasExtension(extensions, "EGL_KHR_no_config_context")) {
        throw GlError("egl: no EGLConfig supports desktop OpenGL (try --gl osmesa)");
      }
      config = EGL_NO_CONFIG_KHR;
    }
    const EGLint context_attribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                                      3,
                                      EGL_CONTEXT_MINOR_VERSION,
                                      3,
                                      EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                      EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                      EGL_NONE};
    context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, context_attribs);
    if (context_ == EGL_NO_CONTEXT) {
      throw GlError("egl: eglCreateContext failed for OpenGL 3.3 core (EGL error " + eglErrorHex() +
                    "; update Mesa, or try --gl osmesa)");
    }
  }

  EGLDisplay display_;
  EGLContext context_ = EGL_NO_CONTEXT;
};

}  // namespace

std::unique_ptr<NativeGlContext> createEglContext() {
  return std::make_unique<EglContext>();
}

}  // namespace kinviz::render
