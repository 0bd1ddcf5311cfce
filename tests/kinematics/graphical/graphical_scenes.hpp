#pragma once
// The built-in planar examples the graphical constructions are tested on, loaded from
// assets/scenes, and the helpers their tests share.

#include <string>

#include "kinematics/scene/scene.hpp"

namespace kinviz::test_support {

inline Scene loadExample(const std::string& name) {
  return loadSceneFile(std::string(KINVIZ_SOURCE_DIR) + "/assets/scenes/" + name + ".yaml");
}

}  // namespace kinviz::test_support
