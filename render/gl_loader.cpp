#include "render/gl_loader.hpp"

#include <string>

#include "render/gl_context.hpp"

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

namespace {

GLuint compileShader(const GlFunctions& gl, GLenum type, const char* source,
                     const std::string& what) {
  const GLuint shader = gl.CreateShader(type);
  gl.ShaderSource(shader, 1, &source, nullptr);
  gl.CompileShader(shader);
  GLint ok = 0;
  gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048] = {0};
    gl.GetShaderInfoLog(shader, sizeof log, nullptr, log);
    gl.DeleteShader(shader);
    const char* kind = type == GL_VERTEX_SHADER ? "vertex" : "fragment";
    throw GlError(what + ": " + kind + " shader does not compile: " + log);
  }
  return shader;
}

}  // namespace

GLuint linkProgram(const GlFunctions& gl, const char* vertex_source, const char* fragment_source,
                   const std::string& what) {
  const GLuint v = compileShader(gl, GL_VERTEX_SHADER, vertex_source, what);
  GLuint f = 0;
  try {
    f = compileShader(gl, GL_FRAGMENT_SHADER, fragment_source, what);
  } catch (...) {
    gl.DeleteShader(v);
    throw;
  }
  const GLuint program = gl.CreateProgram();
  gl.AttachShader(program, v);
  gl.AttachShader(program, f);
  gl.LinkProgram(program);
  gl.DeleteShader(v);
  gl.DeleteShader(f);
  GLint ok = 0;
  gl.GetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048] = {0};
    gl.GetProgramInfoLog(program, sizeof log, nullptr, log);
    gl.DeleteProgram(program);
    throw GlError(what + ": program does not link: " + log);
  }
  return program;
}

}  // namespace kinviz::render
