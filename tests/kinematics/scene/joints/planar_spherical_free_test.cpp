// Spherical joints: the intermediate frames after the first and second rotation, intrinsic and
// extrinsic, with their orientations and angular velocities.
#include "kinematics/scene/joints/planar_spherical_free.hpp"

#include <gtest/gtest.h>

#include <string>

#include "kinematics/multibody/evaluate.hpp"
#include "kinematics/scene/scene.hpp"
#include "kinematics/scene/scene_builder.hpp"
#include "kinematics/scene/scene_yaml.hpp"
#include "kinematics/spatial/rotation.hpp"
#include "tests/eigen_near.hpp"

namespace kinviz {
namespace {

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

TEST(SphericalJoint, IntermediateFramesAfterTheFirstAndSecondRotation) {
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

}  // namespace
}  // namespace kinviz
