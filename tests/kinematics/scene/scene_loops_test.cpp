// The loops: a coordinate marked {solve: ...} needs loops whose equations determine it.
#include "kinematics/scene/scene_loops.hpp"

#include <gtest/gtest.h>

#include "tests/kinematics/scene/expect_build_error.hpp"

namespace kinviz {
namespace {

TEST(SceneLoops, SolvedCoordinateNeedsLoops) {
  expectBuildError(
      "name: x\n"
      "frames:\n"
      "  - name: A\n"
      "    joint: {type: revolute, coordinate: q, motion: {solve: 0.5}}\n",
      4, 52, "coordinate 'q' is marked {solve: ...} but the scene has no loops");
}

}  // namespace
}  // namespace kinviz
