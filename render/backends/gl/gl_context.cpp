#include "render/backends/gl/gl_context.hpp"

#include <string>

#include "render/backends/gl/gl_loader.hpp"
#include "render/backends/gl/gl_native.hpp"

namespace kinviz::render {

const char* glBackendName(GlBackend backend) {
  return backend == GlBackend::OSMesa ? "osmesa" : "egl";
}

GlBackend parseGlBackend(std::string_view name) {
  if (name == "osmesa") return GlBackend::OSMesa;
  if (name == "egl") return GlBackend::Egl;
  throw std::invalid_argument("unknown GL backend '" + std::string(name) +
                              "' (expected 'osmesa' or 'egl')");
}

GlContext::GlContext(GlBackend backend) : backend_(backend) {
  native_ = backend == GlBackend::OSMesa ? createOsmesaContext() : createEglContext();
  native_->makeCurrent();
  gl_ = std::make_unique<GlFunctions>();
  loadGlFunctions(*gl_, native_->loader(), glBackendName(backend));
  const auto str = [this](GLenum name) {
    const GLubyte* s = gl_->GetString(name);
    return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
  };
  description_ = str(GL_VERSION) + ", " + str(GL_RENDERER);
  GLint major = 0, minor = 0;
  gl_->GetIntegerv(GL_MAJOR_VERSION, &major);
  gl_->GetIntegerv(GL_MINOR_VERSION, &minor);
  if (major * 10 + minor < 33) {
    throw GlError(std::string(glBackendName(backend)) + ": got OpenGL " + std::to_string(major) +
                  "." + std::to_string(minor) + " (" + description_ +
                  "), need 3.3 core; update Mesa or try another --gl backend");
  }
}

GlContext::~GlContext() = default;

void GlContext::makeCurrent() {
  native_->makeCurrent();
}

}  // namespace kinviz::render
