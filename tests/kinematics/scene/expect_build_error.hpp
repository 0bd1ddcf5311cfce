#pragma once
// The scene layer's tests of a family builder's errors: a scene read and built from YAML text.

#include <gtest/gtest.h>

#include <string>

#include "kinematics/scene/scene.hpp"
#include "kinematics/scene/scene_builder.hpp"
#include "kinematics/scene/scene_yaml.hpp"

namespace kinviz {

/// Expects a SceneError at line:column of test.yaml whose message contains `part`.
inline void expectBuildError(const std::string& yaml, int line, int column,
                             const std::string& part) {
  try {
    buildScene(readSceneYaml(yaml, "test.yaml"));
    ADD_FAILURE() << "no SceneError for\n" << yaml;
  } catch (const SceneError& e) {
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.column(), column) << e.what();
    EXPECT_NE(e.message().find(part), std::string::npos) << "'" << part << "' not in " << e.what();
  }
}

}  // namespace kinviz
