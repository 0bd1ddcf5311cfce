// Scene files -> Scene: the YAML reader (scene_yaml.cpp) gives the scene as written, the model
// builder (scene_builder.cpp) gives it meaning. Every error names file:line:col (1-based).
#include <fstream>
#include <sstream>

#include "kinematics/scene.hpp"
#include "kinematics/scene_builder.hpp"
#include "kinematics/scene_yaml.hpp"

namespace kinviz {

SceneError::SceneError(std::string file, int line, int column, std::string message)
    : std::runtime_error(file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " +
                         message),
      file_(std::move(file)),
      line_(line),
      column_(column),
      message_(std::move(message)) {}

Scene parseScene(const std::string& yaml, const std::string& source,
                 const std::vector<Override>& overrides) {
  return buildScene(readSceneYaml(yaml, source), overrides);
}

Scene loadSceneFile(const std::string& path, const std::vector<Override>& overrides) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SceneError(path, 1, 1, "cannot read the scene file (does it exist?)");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parseScene(ss.str(), path, overrides);
}

}  // namespace kinviz
