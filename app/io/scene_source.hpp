#pragma once
// Resolving a SCENE argument: a built-in example name or a path to a YAML file.

#include <cstdint>
#include <string>
#include <vector>

#include "kinematics/scene/scene.hpp"

namespace kinviz {

/// Loads a built-in example by name ("two_link") or a scene file by path. Throws SceneError.
Scene loadScene(const std::string& name_or_path, const std::vector<Override>& overrides = {});

/// Largest scene file loadScene() reads (docs/limits.md).
inline constexpr std::uint64_t kMaxSceneFileBytes = 4u << 20;

/// `path` itself when it is at most 80 bytes long, else its start and end with "..." and its
/// length: a file name fit for a one-line message.
std::string shortName(const std::string& path);

/// Parses "--set NAME=VALUE" arguments. Throws UsageError.
std::vector<Override> parseOverrides(const std::vector<std::string>& sets);

/// The name of the default example (the main job renders it).
inline constexpr const char* kDefaultExample = "two_link";

}  // namespace kinviz
