// Rolling joints: a wheel must roll perpendicular to its axle.
#include "kinematics/scene/joints/rolling.hpp"

#include <gtest/gtest.h>

#include <string>

#include "kinematics/scene/scene_builder.hpp"
#include "kinematics/scene/scene_yaml.hpp"
#include "tests/kinematics/scene/expect_build_error.hpp"

namespace kinviz {
namespace {

TEST(RollingJoint, RollingMustRollPerpendicularToItsAxle) {
  const std::string head =
      "name: x\n"
      "frames:\n"
      "  - name: W\n";
  expectBuildError(
      head + "    joint: {type: rolling, radius: 0.3, axis: z, along: z}\n", 4, 57,
      "joint of frame 'W' along is parallel to its axis: the wheel would spin in place");
  expectBuildError(head + "    joint: {type: rolling, radius: 0.3, axis: z, along: [1, 0, 1]}\n", 4,
                   57, "along is not perpendicular to its axis: the wheel would slip");
  // Without `along` the default x is checked too; the error is at the joint.
  expectBuildError(head + "    joint: {type: rolling, radius: 0.3, axis: x}\n", 4, 12,
                   "along is parallel to its axis");
  EXPECT_NO_THROW(buildScene(readSceneYaml(
      head + "    joint: {type: rolling, radius: 0.3, axis: [0, 0, -1], along: [0, 1, 0]}\n",
      "test.yaml")));
}

}  // namespace
}  // namespace kinviz
