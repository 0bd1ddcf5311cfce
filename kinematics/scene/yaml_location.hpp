#pragma once
// Where a YAML node stands in its file (1-based line and column, as messages print them), and
// the scene error at that place. Shared by the readers of the scene file's sections.

#include <yaml-cpp/yaml.h>

#include <string>

#include "kinematics/scene/scene.hpp"
#include "kinematics/scene/scene_description.hpp"

namespace kinviz {

inline SourceLocation yamlLocation(const YAML::Node& node) {
  const YAML::Mark m = node.Mark();
  return {m.line >= 0 ? m.line + 1 : 1, m.column >= 0 ? m.column + 1 : 1};
}

[[noreturn]] inline void failAt(const std::string& source, const SourceLocation& at,
                                const std::string& message) {
  throw SceneError(source, at.line, at.column, message);
}

[[noreturn]] inline void failAt(const std::string& source, const YAML::Node& node,
                                const std::string& message) {
  failAt(source, yamlLocation(node), message);
}

}  // namespace kinviz
