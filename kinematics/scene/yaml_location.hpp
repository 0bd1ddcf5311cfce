#pragma once
// Where a YAML node stands in its file (1-based line and column, as messages print them), and
// the scene error at that place. Shared by the readers of the scene file's key families
// (yaml_reader.hpp).

#include <yaml-cpp/yaml.h>

#include <string>

#include "kinematics/multibody/model.hpp"
#include "kinematics/multibody/scene_error.hpp"

namespace kinviz {

/// The place of `node` in its file (1-based; 1 when yaml-cpp does not know it).
inline SourceLocation yamlLocation(const YAML::Node& node) {
  const YAML::Mark m = node.Mark();
  return {m.line >= 0 ? m.line + 1 : 1, m.column >= 0 ? m.column + 1 : 1};
}

/// Throws the SceneError `message` of `source` at `at`.
[[noreturn]] inline void failAt(const std::string& source, const SourceLocation& at,
                                const std::string& message) {
  throw SceneError(source, at.line, at.column, message);
}

/// Throws the SceneError `message` of `source` at the place of `node`.
[[noreturn]] inline void failAt(const std::string& source, const YAML::Node& node,
                                const std::string& message) {
  failAt(source, yamlLocation(node), message);
}

}  // namespace kinviz
