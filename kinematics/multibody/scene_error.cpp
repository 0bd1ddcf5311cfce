#include "kinematics/multibody/scene_error.hpp"

#include <utility>

namespace kinviz {

namespace {

// Control characters (a newline or NUL byte inside a quoted name) written as escapes, so that
// every error stays one line of text.
std::string oneLine(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (u < 0x20 || u == 0x7f) {
      const char* hex = "0123456789abcdef";
      out += "\\x";
      out += hex[u >> 4];
      out += hex[u & 15];
    } else {
      out += c;
    }
  }
  return out;
}

}  // namespace

SceneError::SceneError(std::string file, int line, int column, std::string message)
    : std::runtime_error(oneLine(file) + ":" + std::to_string(line) + ":" + std::to_string(column) +
                         ": " + oneLine(message)),
      file_(std::move(file)),
      line_(line),
      column_(column),
      message_(std::move(message)) {}

}  // namespace kinviz
