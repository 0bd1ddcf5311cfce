#pragma once
// Resolving a SCENE argument: a built-in example name or a path to a YAML file.

#include <cstdint>
#include <string>
#include <vector>

#include "kinematics/scene/scene.hpp"

namespace kinviz {

class Args;

/// Declares --package-path DIR (repeatable): where a URDF's package:// meshes are looked for.
Args& addPackagePathOption(Args& args);
/// Uses the --package-path values of `args` for the scenes loadScene() reads from now on.
void usePackagePaths(const Args& args);

/// Loads a built-in example by name ("two_link") or a scene file by path (YAML, or a URDF robot
/// ending in .urdf); prints the scene's notes and warnings (a URDF's ignored elements, motions
/// beyond limits) to stderr, each once. Throws SceneError.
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
