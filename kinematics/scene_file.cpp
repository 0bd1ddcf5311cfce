// Scene files -> Scene: the YAML reader (scene_yaml.cpp) gives the scene as written, the model
// builder (scene_builder.cpp) gives it meaning. Every error names file:line:col (1-based).
#include <fstream>
#include <sstream>

#include "kinematics/scene.hpp"
#include "kinematics/scene_builder.hpp"
#include "kinematics/scene_yaml.hpp"
#include "kinematics/yaml_nesting.hpp"

namespace kinviz {

namespace {

// Deepest nesting of lists and mappings in a scene file (docs/limits.md).
constexpr int kMaxNesting = 64;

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

Scene parseScene(const std::string& yaml, const std::string& source,
                 const std::vector<Override>& overrides) {
  // yaml-cpp recurses once per level: refuse deep nesting before it starts.
  if (const auto deep = findExcessNesting(yaml, kMaxNesting))
    throw SceneError(source, deep->line, deep->column,
                     "lists and mappings nested more than " + std::to_string(kMaxNesting) +
                         " levels deep, expected at most " + std::to_string(kMaxNesting) +
                         " (see docs/limits.md)");
  try {
    return buildScene(readSceneYaml(yaml, source), overrides);
  } catch (const SceneError& e) {
    // yaml-cpp may place an error one past the end of the text (a one-byte file '&').
    if (e.file() != source) throw;
    const TextPosition p = clampToText(yaml, {e.line(), e.column()});
    if (p.line == e.line() && p.column == e.column()) throw;
    throw SceneError(source, p.line, p.column, e.message());
  }
}

Scene loadSceneFile(const std::string& path, const std::vector<Override>& overrides) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SceneError(path, 1, 1, "cannot read the scene file (does it exist?)");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parseScene(ss.str(), path, overrides);
}

}  // namespace kinviz
