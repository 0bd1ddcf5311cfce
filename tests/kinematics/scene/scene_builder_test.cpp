// The model builder: mechanism checks (rolling joints, solved coordinates without loops),
// intermediate frames of spherical joints, and the placement order of frames listed in any
// order.
#include "kinematics/scene/scene_builder.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "kinematics/multibody/evaluate.hpp"
#include "kinematics/scene/scene.hpp"
#include "kinematics/scene/scene_yaml.hpp"
#include "kinematics/spatial/rotation.hpp"
#include "tests/eigen_near.hpp"

namespace kinviz {
namespace {

// Expects a SceneError at line:column whose message contains `part`.
void expectError(const std::string& yaml, int line, int column, const std::string& part) {
  try {
    buildScene(readSceneYaml(yaml, "test.yaml"));
    ADD_FAILURE() << "no SceneError for\n" << yaml;
  } catch (const SceneError& e) {
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.column(), column) << e.what();
    EXPECT_NE(e.message().find(part), std::string::npos) << "'" << part << "' not in " << e.what();
  }
}

TEST(SceneBuilder, RollingMustRollPerpendicularToItsAxle) {
  const std::string head =
      "name: x\n"
      "frames:\n"
      "  - name: W\n";
  expectError(head + "    joint: {type: rolling, radius: 0.3, axis: z, along: z}\n", 4, 57,
              "joint of frame 'W' along is parallel to its axis: the wheel would spin in place");
  expectError(head + "    joint: {type: rolling, radius: 0.3, axis: z, along: [1, 0, 1]}\n", 4, 57,
              "along is not perpendicular to its axis: the wheel would slip");
  // Without `along` the default x is checked too; the error is at the joint.
  expectError(head + "    joint: {type: rolling, radius: 0.3, axis: x}\n", 4, 12,
              "along is parallel to its axis");
  EXPECT_NO_THROW(buildScene(readSceneYaml(
      head + "    joint: {type: rolling, radius: 0.3, axis: [0, 0, -1], along: [0, 1, 0]}\n",
      "test.yaml")));
}

TEST(SceneBuilder, SolvedCoordinateNeedsLoops) {
  expectError(
      "name: x\n"
      "frames:\n"
      "  - name: A\n"
      "    joint: {type: revolute, coordinate: q, motion: {solve: 0.5}}\n",
      4, 52, "coordinate 'q' is marked {solve: ...} but the scene has no loops");
}

const char* kSpherical = R"(name: x
frames:
  - name: B
    position: [1, 0, 0]
    joint:
      type: spherical
      sequence: SEQUENCE
      coordinates: [q1, q2, q3]
      motion: ["0.3 + 0.2*t", "-0.4 + 0.1*t", "0.7 - 0.3*t"]
      intermediate_frames: true
  - name: C
    parent: "B''"
    position: [0, 0.5, 0]
points:
  - {name: P, frame: "B'", position: [0.2, 0, 0]}
)";

Scene spherical(const std::string& sequence) {
  std::string yaml = kSpherical;
  yaml.replace(yaml.find("SEQUENCE"), 8, sequence);
  return buildScene(readSceneYaml(yaml, "test.yaml"));
}

TEST(SceneBuilder, IntermediateFramesAfterTheFirstAndSecondRotation) {
  for (const char* sequence : {"zxz", "zyx", "extrinsic xyz", "extrinsic zxz"}) {
    const Scene s = spherical(sequence);
    const Model& m = s.model;
    const EulerSequence seq = *EulerSequence::parse(sequence);
    Data d(m);
    const double t = 0.8;
    evaluate(m, d, t);
    const double q1 = 0.3 + 0.2 * t, q2 = -0.4 + 0.1 * t, q3 = 0.7 - 0.3 * t;
    const Eigen::Matrix3d R1 = rotAbout(seq.axes[0], q1), R2 = rotAbout(seq.axes[1], q2),
                          R3 = rotAbout(seq.axes[2], q3);
    // Intrinsic: R1, R1 R2, R1 R2 R3 (about the turned axes). Extrinsic: R1, R2 R1, R3 R2 R1.
    const Eigen::Matrix3d once = R1, twice = seq.intrinsic ? Eigen::Matrix3d(R1 * R2)
                                                           : Eigen::Matrix3d(R2 * R1);
    const Eigen::Matrix3d full =
        seq.intrinsic ? Eigen::Matrix3d(R1 * R2 * R3) : Eigen::Matrix3d(R3 * R2 * R1);
    EXPECT_EIGEN_NEAR(frameState(m, d, m.frameIndex("B'")).R_IN, once, 1e-15) << sequence;
    EXPECT_EIGEN_NEAR(frameState(m, d, m.frameIndex("B''")).R_IN, twice, 1e-15) << sequence;
    EXPECT_EIGEN_NEAR(frameState(m, d, m.frameIndex("B")).R_IN, full, 1e-15) << sequence;
    // Their angular velocities are those of the rotations so far (finite differences).
    const double h = 1e-6;
    Data dp(m), dm(m);
    evaluate(m, dp, t + h);
    evaluate(m, dm, t - h);
    for (const char* name : {"B'", "B''", "B"}) {
      const int f = m.frameIndex(name);
      const Eigen::Matrix3d Rd = (frameState(m, dp, f).R_IN - frameState(m, dm, f).R_IN) / (2 * h);
      const Eigen::Matrix3d W = Rd * frameState(m, d, f).R_IN.transpose();
      EXPECT_EIGEN_NEAR(frameState(m, d, f).I_omega_IN, Eigen::Vector3d(W(2, 1), W(0, 2), W(1, 0)),
                        1e-8)
          << sequence << " " << name;
    }
    // An intermediate frame may be a parent, and points may use it.
    const int C = m.frameIndex("C");
    ASSERT_GE(C, 0);
    EXPECT_EQ(m.frames[std::size_t(C)].parent_frame, m.frameIndex("B''"));
    EXPECT_EIGEN_NEAR(
        frameState(m, d, C).I_r_ON,
        Eigen::Vector3d(Eigen::Vector3d(1, 0, 0) + twice * Eigen::Vector3d(0, 0.5, 0)), 1e-15);
    EXPECT_EIGEN_NEAR(pointState(m, d, m.pointIndex("P")).I_r_OP,
                      Eigen::Vector3d(Eigen::Vector3d(1, 0, 0) + once * Eigen::Vector3d(0.2, 0, 0)),
                      1e-15);
  }
}

TEST(SceneBuilder, IntermediateFrameNamesMustNotDuplicateDeclaredFrames) {
  expectError(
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

TEST(SceneBuilder, FramesInAnyOrderArePlacedAsRepeatedScansWould) {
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
