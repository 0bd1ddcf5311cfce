#include "app/io/embedded_scenes.hpp"

namespace kinviz {

const std::vector<EmbeddedScene>& embeddedScenes() {
  // assets/scenes/*.yaml, sorted by name (cmake/embed_text_files.cmake).
  static const std::vector<EmbeddedScene> scenes = {
#include "embedded_scenes.inc"
  };
  return scenes;
}

}  // namespace kinviz
