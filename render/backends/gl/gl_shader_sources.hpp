#pragma once
// The GLSL sources of the GL renderer: render/backends/gl/shaders/NAME.glsl, compiled into the
// binary by cmake/embed_text_files.cmake (as the built-in scenes are). No GL here.

#include <string_view>

namespace kinviz::render {

/// The text of render/backends/gl/shaders/NAME.glsl (NAME without the extension); throws
/// std::logic_error for a name that is not embedded.
std::string_view glShaderSource(std::string_view name);

}  // namespace kinviz::render
