#include "render/backends/gl/gl_shader_sources.hpp"

#include <map>
#include <stdexcept>
#include <string>

namespace kinviz::render {

std::string_view glShaderSource(std::string_view name) {
  // render/backends/gl/shaders/*.glsl (cmake/embed_text_files.cmake).
  static const std::map<std::string, std::string_view, std::less<>> sources = {
#include "gl_shader_sources.inc"
  };
  const auto it = sources.find(name);
  if (it == sources.end()) throw std::logic_error("no embedded shader " + std::string(name));
  return it->second;
}

}  // namespace kinviz::render
