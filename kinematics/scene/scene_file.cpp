// Scene files -> Scene: the YAML reader (scene_yaml.cpp) gives the scene as written, the model
// builder (scene_builder.cpp) gives it meaning. Every error names file:line:col (1-based).
#include <fstream>
#include <sstream>

#include "kinematics/scene/scene.hpp"
#include "kinematics/scene/scene_builder.hpp"
#include "kinematics/scene/scene_yaml.hpp"
#include "kinematics/scene/urdf/urdf_scene.hpp"
#include "kinematics/scene/yaml_nesting.hpp"

namespace kinviz {

namespace {

// Deepest nesting of lists and mappings in a scene file (docs/limits.md).
constexpr int kMaxNesting = 64;

}  // namespace

Scene parseScene(const std::string& yaml, const std::string& source,
                 const std::vector<Override>& overrides, const SceneFiles& files) {
  // yaml-cpp recurses once per level: refuse deep nesting before it starts.
  if (const auto deep = findExcessNesting(yaml, kMaxNesting))
    throw SceneError(source, deep->line, deep->column,
                     "lists and mappings nested more than " + std::to_string(kMaxNesting) +
                         " levels deep, expected at most " + std::to_string(kMaxNesting) +
                         " (see docs/limits.md)");
  try {
    return buildScene(readSceneYaml(yaml, source, files), overrides);
  } catch (const SceneError& e) {
    // yaml-cpp may place an error one past the end of the text (a one-byte file '&').
    if (e.file() != source) throw;
    const TextPosition p = clampToText(yaml, {e.line(), e.column()});
    if (p.line == e.line() && p.column == e.column()) throw;
    throw SceneError(source, p.line, p.column, e.message());
  }
}

Scene loadSceneFile(const std::string& path, const std::vector<Override>& overrides,
                    const SceneFiles& files) {
  if (isUrdfPath(path))
    return buildScene(urdfSceneDescription(path, path, UrdfOptions{files.package_paths}),
                      overrides);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SceneError(path, 1, 1, "cannot read the scene file (does it exist?)");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parseScene(ss.str(), path, overrides, files);
}

}  // namespace kinviz
