#pragma once
// Resolving a SCENE argument: a built-in example name or a path to a YAML file.

#include <string>
#include <vector>

#include "kinematics/scene.hpp"

namespace kinviz {

/// Loads a built-in example by name ("two_link") or a scene file by path. Throws SceneError.
Scene loadScene(const std::string& name_or_path, const std::vector<Override>& overrides = {});

/// Parses "--set NAME=VALUE" arguments. Throws UsageError.
std::vector<Override> parseOverrides(const std::vector<std::string>& sets);

/// The name of the default example (the main job renders it).
inline constexpr const char* kDefaultExample = "two_link";

}  // namespace kinviz
