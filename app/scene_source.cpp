#include "app/scene_source.hpp"

#include <filesystem>

#include "app/args.hpp"
#include "app/embedded_scenes.hpp"
#include "kinematics/did_you_mean.hpp"

namespace kinviz {

Scene loadScene(const std::string& name_or_path, const std::vector<Override>& overrides) {
  for (const EmbeddedScene& s : embeddedScenes()) {
    if (s.name == name_or_path) {
      Scene scene = parseScene(std::string(s.yaml), std::string(s.name) + ".yaml", overrides);
      if (scene.name.empty()) scene.name = std::string(s.name);
      return scene;
    }
  }
  if (!std::filesystem::exists(name_or_path)) {
    std::vector<std::string> names;
    for (const EmbeddedScene& s : embeddedScenes()) names.emplace_back(s.name);
    throw SceneError(name_or_path, 1, 1,
                     "no such scene file, and not a built-in example" +
                         didYouMean(name_or_path, names) + " (see 'kinviz examples')");
  }
  Scene scene = loadSceneFile(name_or_path, overrides);
  if (scene.name.empty()) scene.name = std::filesystem::path(name_or_path).stem().string();
  return scene;
}

std::vector<Override> parseOverrides(const std::vector<std::string>& sets) {
  std::vector<Override> out;
  for (const std::string& s : sets) {
    const auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == s.size())
      throw UsageError("--set needs NAME=VALUE (e.g. --set a1=1.2 or --set theta2=0.3*t), got '" +
                       s + "'");
    out.push_back({s.substr(0, eq), s.substr(eq + 1)});
  }
  return out;
}

}  // namespace kinviz
