// The frames: names of intermediate frames must not duplicate declared frames, and frames listed
// in any order are placed as repeated scans would place them.
#include "kinematics/scene/scene_frames.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "kinematics/scene/scene.hpp"
#include "kinematics/scene/scene_builder.hpp"
#include "kinematics/scene/scene_yaml.hpp"
#include "tests/kinematics/scene/expect_build_error.hpp"

namespace kinviz {
namespace {

TEST(SceneFrames, IntermediateFrameNamesMustNotDuplicateDeclaredFrames) {
  expectBuildError(
      "name: x\n"
      "frames:\n"
      "  - name: \"B'\"\n"
      "  - name: B\n"
      "    joint: {type: spherical, intermediate_frames: true}\n",
      5, 12, "joint of frame 'B' adds the intermediate frame 'B'', which is also the name");
  // Without intermediate_frames the name is free.
  EXPECT_NO_THROW(
      buildScene(readSceneYaml("name: x\n"
                               "frames:\n"
                               "  - name: \"B'\"\n"
                               "  - name: B\n"
                               "    joint: {type: spherical}\n",
                               "test.yaml")));
}

TEST(SceneFrames, FramesInAnyOrderArePlacedAsRepeatedScansWould) {
  // Listed child before parent: F3 F2 F1 F0, and a second tree interleaved with it.
  const Scene s =
      buildScene(readSceneYaml("name: x\n"
                               "frames:\n"
                               "  - {name: F3, parent: F2}\n"
                               "  - {name: G1, parent: G0}\n"
                               "  - {name: F2, parent: F1}\n"
                               "  - {name: G0}\n"
                               "  - {name: F1, parent: F0}\n"
                               "  - {name: F0}\n"
                               "  - {name: G2, parent: G1}\n",
                               "test.yaml"));
  std::vector<std::string> order;
  for (const Frame& f : s.model.frames) order.push_back(f.name);
  // Scan 1 places G0 and F0; scan 2 G1, F1 and G2; scan 3 F2; scan 4 F3.
  EXPECT_EQ(order, (std::vector<std::string>{"I", "G0", "F0", "G1", "F1", "G2", "F2", "F3"}));
  for (std::size_t i = 1; i < s.model.frames.size(); ++i)
    EXPECT_LT(s.model.frames[i].parent_frame, int(i));
}

}  // namespace
}  // namespace kinviz
