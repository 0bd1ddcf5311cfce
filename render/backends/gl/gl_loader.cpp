#include "render/backends/gl/gl_loader.hpp"

#include <string>

#include "render/backends/gl/gl_context.hpp"

namespace kinviz::render {

void loadGlFunctions(GlFunctions& gl, GlProcLoader load, const char* backend_name) {
#define KINVIZ_GL_LOAD(name, upper)                                                           \
  gl.name = reinterpret_cast<PFNGL##upper##PROC>(load("gl" #name));                           \
  if (!gl.name)                                                                               \
    throw GlError(std::string(backend_name) +                                                 \
                  ": OpenGL entry point gl" #name                                             \
                  " is missing (needs an OpenGL 3.3 core driver; update Mesa or try another " \
                  "--gl backend)");
  KINVIZ_GL_FUNCTIONS(KINVIZ_GL_LOAD)
#undef KINVIZ_GL_LOAD
}

}  // namespace kinviz::render
