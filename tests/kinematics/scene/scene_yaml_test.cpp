// The YAML reader: the scene as written, with every value's line and column, keywords decoded
// into enums, structure checked; numbers stay text for the builder.
#include "kinematics/scene/scene_yaml.hpp"

#include <gtest/gtest.h>

#include <string>

#include "kinematics/scene/scene.hpp"

namespace kinviz {
namespace {

const char* kScene = R"(name: demo
parameters: {l: 0.5}
frames:
  - name: B
    joint: {type: revolute, axis: z, coordinate: q, motion: "sin(t) + nope"}
  - name: S
    parent: B
    position: [l, 0, 0]
    joint:
      type: spherical
      sequence: extrinsic xyz
      intermediate_frames: yes
bodies:
  - {frame: B, shape: capsule, radius: 0.1, length: l}
)";

TEST(SceneYaml, KeepsTheSceneAsWrittenWithLocations) {
  const SceneDescription d = readSceneYaml(kScene, "demo.yaml");
  EXPECT_EQ(d.source, "demo.yaml");
  ASSERT_EQ(d.parameters.size(), 1u);
  EXPECT_EQ(d.parameters[0].first.text, "l");
  EXPECT_EQ(d.parameters[0].second.text, "0.5");
  ASSERT_EQ(d.frames.size(), 2u);
  const FrameDescription& B = d.frames[0];
  EXPECT_EQ(B.joint.type, JointType::Revolute);
  EXPECT_EQ(B.joint.axis->named, Axis::Z);
  EXPECT_EQ(B.joint.coordinate->text, "q");
  // The motion is text (an unknown name is the builder's business), quoted at line 5, col 61.
  EXPECT_EQ(B.joint.motion.kind, MotionDescription::Kind::Expression);
  EXPECT_EQ(B.joint.motion.expression.text, "sin(t) + nope");
  EXPECT_EQ(B.joint.motion.expression.at.line, 5);
  EXPECT_EQ(B.joint.motion.expression.at.column, 61);
  EXPECT_TRUE(B.joint.motion.expression.quoted);
  const FrameDescription& S = d.frames[1];
  EXPECT_EQ(S.parent->text, "B");
  EXPECT_EQ(S.position->components[0].text, "l");
  EXPECT_EQ(S.position->at.line, 8);
  EXPECT_EQ(S.position->at.column, 15);
  EXPECT_EQ(S.joint.type, JointType::Spherical);
  EXPECT_FALSE(S.joint.sequence.intrinsic);
  EXPECT_TRUE(S.joint.intermediate_frames);
  EXPECT_EQ(S.joint.motions.size(), 3u);
  ASSERT_EQ(d.bodies.size(), 1u);
  EXPECT_EQ(d.bodies[0].shape, BodyShape::Capsule);
  EXPECT_EQ(d.bodies[0].length->text, "l");
  // The builder then fails at the recorded place.
  try {
    parseScene(kScene, "demo.yaml");
    ADD_FAILURE() << "no SceneError";
  } catch (const SceneError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("demo.yaml:5:71: ", 0), 0u) << e.what();
  }
}

TEST(SceneYaml, NamesOfJointTypesAndShapesRoundTrip) {
  for (const JointType t : {JointType::Fixed, JointType::Revolute, JointType::Prismatic,
                            JointType::Planar, JointType::Spherical, JointType::Free,
                            JointType::Rolling, JointType::DiffDrive, JointType::Bicycle}) {
    const std::string yaml =
        std::string("name: x\nframes:\n  - name: A\n    joint: {type: ") + jointTypeName(t) + "}\n";
    if (t == JointType::Rolling || t == JointType::DiffDrive || t == JointType::Bicycle) continue;
    EXPECT_EQ(readSceneYaml(yaml, "t.yaml").frames[0].joint.type, t) << jointTypeName(t);
  }
  for (const BodyShape s : {BodyShape::Box, BodyShape::Cylinder, BodyShape::Sphere,
                            BodyShape::Capsule, BodyShape::Cone, BodyShape::Link}) {
    const std::string yaml = std::string("name: x\nbodies:\n  - {frame: I, shape: ") +
                             bodyShapeName(s) + ", radius: 1, length: 1, to: [1, 0, 0]}\n";
    EXPECT_EQ(readSceneYaml(yaml, "t.yaml").bodies[0].shape, s) << bodyShapeName(s);
  }
  EXPECT_EQ(readSceneYaml("name: x\nbodies:\n  - {frame: I, shape: mesh, file: a.stl}\n", "t.yaml")
                .bodies[0]
                .shape,
            BodyShape::Mesh);
  // A structural error is the reader's, at its place.
  try {
    readSceneYaml("name: x\nbodies:\n  - {frame: I, shape: cube}\n", "t.yaml");
    ADD_FAILURE() << "no SceneError";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.column(), 23);
    EXPECT_NE(e.message().find("unknown body shape 'cube'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace kinviz
