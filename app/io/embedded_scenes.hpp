#pragma once
#include <string_view>
#include <vector>

namespace kinviz {

/// A built-in scene: its name (file name without .yaml) and its YAML text.
struct EmbeddedScene {
  std::string_view name;
  std::string_view yaml;
};

/// The built-in scenes of assets/scenes/, sorted by name.
const std::vector<EmbeddedScene>& embeddedScenes();

}  // namespace kinviz
