#pragma once
// Backend-specific context creation (gl_native_osmesa.cpp, gl_native_egl.cpp), kept apart so
// that <GL/osmesa.h> (which pulls in <GL/gl.h>) never meets <GL/glcorearb.h>.

#include <memory>

#include "render/backends/gl/gl_context.hpp"

namespace kinviz::render {

/// A current-able native GL 3.3 core context and its entry-point lookup.
struct NativeGlContext {
  virtual ~NativeGlContext() = default;
  /// Makes the context current on the calling thread; throws GlError on failure.
  virtual void makeCurrent() = 0;
  /// The backend's GetProcAddress.
  virtual GlProcLoader loader() const = 0;
};

/// OSMesa context via OSMesaCreateContextAttribs (core profile 3.3); throws GlError.
std::unique_ptr<NativeGlContext> createOsmesaContext();
/// EGL context on the EGL_MESA_platform_surfaceless display (core profile 3.3); throws GlError.
std::unique_ptr<NativeGlContext> createEglContext();

}  // namespace kinviz::render
