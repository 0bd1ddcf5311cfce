// The scene format's dynamics keys: frame inertias, body masses and densities, joint damping and
// gravity (with its planar and spatial defaults), and every kind of non-physical input reported
// as "file:line:col: message" at the offending value.
#include "kinematics/scene/scene_dynamics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "kinematics/scene/scene.hpp"
#include "tests/eigen_near.hpp"

namespace kinviz {
namespace {

void expectError(const std::string& yaml, int line, int column, const std::string& part) {
  try {
    parseScene(yaml, "test.yaml");
    ADD_FAILURE() << "no SceneError for\n" << yaml;
  } catch (const SceneError& e) {
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.column(), column) << e.what();
    EXPECT_EQ(std::string(e.what()), "test.yaml:" + std::to_string(line) + ":" +
                                         std::to_string(column) + ": " + e.message());
    EXPECT_NE(e.message().find(part), std::string::npos) << "'" << part << "' not in: " << e.what();
  }
}

const Node& frameNode(const Scene& s, const std::string& frame) {
  return s.model.nodes[s.model.frames[s.model.frameIndex(frame)].node];
}

TEST(SceneDynamics, FrameInertiaDampingAndGravity) {
  const Scene s = parseScene(R"(
parameters: {m1: 2.0, l1: 0.45}
gravity: [0, 0, -3.7]
frames:
  - name: F1
    joint: {type: revolute, axis: z, coordinate: theta1, damping: 0.25}
    inertia: {mass: m1, com: [l1, 0, 0], tensor: [0.01, 0.2, 0.2]}
  - name: F2
    parent: F1
    joint: {type: prismatic, axis: x, coordinate: s}
    inertia: {mass: 1, tensor: [0.3, 0.4, 0.5, 0.01, 0.02, 0.03]}
  - name: F3
    parent: F2
    inertia: {mass: 0.5, tensor: [[0.1, 0, 0], [0, 0.1, 0], [0, 0, 0.1]]}
)",
                             "test.yaml");
  const SpatialInertia& I1 = frameNode(s, "F1").inertia;
  EXPECT_DOUBLE_EQ(I1.mass(), 2.0);
  EXPECT_EIGEN_NEAR(I1.centreOfMass(), Eigen::Vector3d(0.45, 0, 0), 0.0);
  EXPECT_EIGEN_NEAR(I1.rotationalInertia().diagonal(), Eigen::Vector3d(0.01, 0.2, 0.2), 0.0);
  const Eigen::Matrix3d I2 = frameNode(s, "F2").inertia.rotationalInertia();
  EXPECT_DOUBLE_EQ(I2(0, 1), 0.01);
  EXPECT_DOUBLE_EQ(I2(2, 0), 0.02);
  EXPECT_DOUBLE_EQ(I2(1, 2), 0.03);
  EXPECT_DOUBLE_EQ(frameNode(s, "F3").inertia.mass(), 0.5);
  EXPECT_DOUBLE_EQ(s.model.coordinates[s.model.coordinateIndex("theta1")].damping, 0.25);
  EXPECT_DOUBLE_EQ(s.model.coordinates[s.model.coordinateIndex("s")].damping, 0.0);
  EXPECT_EIGEN_NEAR(s.model.gravity, Eigen::Vector3d(0, 0, -3.7), 0.0);
  EXPECT_TRUE(s.model.hasInertia());
}

TEST(SceneDynamics, GravityDefaultsToMinusYInPlanarAndMinusZInSpatialScenes) {
  const char* planar = "frames:\n  - {name: A, joint: {type: revolute}}\n";
  EXPECT_EIGEN_NEAR(parseScene(planar, "p.yaml").model.gravity, Eigen::Vector3d(0, -9.81, 0), 0.0);
  const std::string spatial = std::string(planar) + "show: {planar: false}\n";
  EXPECT_EIGEN_NEAR(parseScene(spatial, "s.yaml").model.gravity, Eigen::Vector3d(0, 0, -9.81), 0.0);
  EXPECT_FALSE(parseScene(planar, "p.yaml").model.hasInertia());
}

TEST(SceneDynamics, BodyMassAndDensityGiveTheShapesInertia) {
  const Scene s = parseScene(R"(
frames:
  - {name: A, joint: {type: revolute}}
bodies:
  - {frame: A, shape: box, size: [0.2, 0.4, 0.6], position: [1, 0, 0], mass: 3}
  - {frame: A, shape: sphere, radius: 0.1, density: 1000}
)",
                             "test.yaml");
  const SpatialInertia& I = frameNode(s, "A").inertia;
  const double sphere = 1000.0 * 4.0 / 3.0 * std::numbers::pi * 1e-3;
  EXPECT_NEAR(I.mass(), 3.0 + sphere, 1e-12);
  EXPECT_NEAR(I.centreOfMass().x(), 3.0 / (3.0 + sphere), 1e-12);
}

TEST(SceneDynamics, NonPhysicalInputIsAnErrorAtItsPlace) {
  const std::string head = "frames:\n  - name: A\n    joint: {type: revolute}\n";
  expectError(head + "    inertia: {mass: -1}\n", 4, 21, "mass of frame 'A' -1 is negative");
  expectError(head + "    inertia: {mass: 1, tensor: [1, 1, 3]}\n", 4, 32, "triangle inequality");
  expectError(head + "    inertia: {mass: 1, tensor: [-1, 2, 2]}\n", 4, 32,
              "not positive definite");
  expectError(head + "    inertia: {mass: 1, tensor: [[1, 0.1, 0], [0, 1, 0], [0, 0, 1]]}\n", 4, 32,
              "not symmetric");
  expectError(head + "    inertia: {mass: 1, tensor: [1, 2]}\n", 4, 32, "tensor must be");
  expectError(head + "    inertia: {mas: 1}\n", 4, 15, "did you mean 'mass'");
  expectError(head + "    inertia: {com: [0, 0, 0]}\n", 4, 14, "needs the key 'mass'");
  expectError("frames:\n  - {name: A, joint: {type: revolute, damping: -0.1}}\n", 2, 48,
              "is negative");
  expectError(head + "bodies:\n  - {frame: A, shape: sphere, radius: 0.1, density: -5}\n", 5, 53,
              "density of body 'A' -5 is negative");
  expectError(head + "bodies:\n  - {frame: A, shape: sphere, radius: 0.1, mass: 1, density: 5}\n",
              5, 62, "not both");
  expectError(head + "gravity: [0, -9.81]\n", 4, 10, "gravity must be a list of 3 numbers");
}

}  // namespace
}  // namespace kinviz
