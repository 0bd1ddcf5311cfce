// URDF robots as scenes: each joint type, mimic joints, inertias, visuals, the robot: key of a
// YAML scene (motions by joint name, the root on a scene frame), limits and ignored elements.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "kinematics/dynamics/crba.hpp"
#include "kinematics/dynamics/dynamics_data.hpp"
#include "kinematics/dynamics/rnea.hpp"
#include "kinematics/multibody/evaluate.hpp"
#include "kinematics/multibody/forward_kinematics.hpp"
#include "kinematics/scene/scene.hpp"
#include "kinematics/scene/urdf/urdf_package_path.hpp"
#include "tests/eigen_near.hpp"
#include "tests/temp_dir.hpp"

namespace kinviz {
namespace {

std::string robotPath(const std::string& name) {
  return std::string(KINVIZ_SOURCE_DIR) + "/assets/robots/" + name + ".urdf";
}

// The URDF text written to DIR/NAME.urdf.
std::string writeFile(const std::filesystem::path& dir, const std::string& name,
                      const std::string& text) {
  const std::filesystem::path p = dir / name;
  std::filesystem::create_directories(p.parent_path());
  std::ofstream(p) << text;
  return p.string();
}

const char* kAllJoints = R"(<?xml version="1.0"?>
<robot name="all_joints">
  <link name="base"/>
  <link name="turn"><inertial><origin xyz="0.1 0 0" rpy="0.3 0.2 0.1"/><mass value="2"/>
    <inertia ixx="0.02" ixy="0.001" ixz="0" iyy="0.03" iyz="0.002" izz="0.04"/></inertial>
    <visual><origin xyz="0.1 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.02" length="0.2"/></geometry>
      <material name="red"><color rgba="1 0 0 1"/></material></visual>
    <collision><geometry><box size="1 1 1"/></geometry></collision></link>
  <link name="slide"/>
  <link name="float"/>
  <link name="plane"/>
  <link name="spin"/>
  <link name="copy"/>
  <joint name="j_rev" type="revolute"><parent link="base"/><child link="turn"/>
    <origin xyz="0 0 0.5" rpy="0.1 0.2 0.3"/><axis xyz="0 1 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="j_pri" type="prismatic"><parent link="turn"/><child link="slide"/>
    <origin xyz="0.2 0 0"/><axis xyz="1 0 0"/><limit lower="0" upper="0.5" effort="1" velocity="1"/>
    <dynamics damping="0.1"/></joint>
  <joint name="j_free" type="floating"><parent link="base"/><child link="float"/></joint>
  <joint name="j_planar" type="planar"><parent link="base"/><child link="plane"/>
    <axis xyz="0 0 1"/></joint>
  <joint name="j_cont" type="continuous"><parent link="slide"/><child link="spin"/></joint>
  <joint name="j_mimic" type="continuous"><parent link="spin"/><child link="copy"/>
    <mimic joint="j_cont" multiplier="-2" offset="0.25"/></joint>
</robot>
)";

TEST(UrdfScene, EveryJointTypeBecomesItsKinvizJoint) {
  test_support::TempDir dir;
  const Scene s = loadSceneFile(writeFile(dir.path(), "all.urdf", kAllJoints));
  const Model& m = s.model;
  ASSERT_EQ(m.frames.size(), 8u);  // I and 7 links
  const auto type = [&](const char* f) {
    return m.frames[std::size_t(m.frameIndex(f))].joint_type;
  };
  EXPECT_EQ(type("base"), JointType::Fixed);
  EXPECT_EQ(type("turn"), JointType::Revolute);
  EXPECT_EQ(type("slide"), JointType::Prismatic);
  EXPECT_EQ(type("float"), JointType::Free);
  EXPECT_EQ(type("plane"), JointType::Planar);
  EXPECT_EQ(type("spin"), JointType::Revolute);
  for (const char* c : {"j_rev", "j_pri", "j_cont", "j_mimic", "j_free.x", "j_free.yaw",
                        "j_free.roll", "j_planar.x", "j_planar.theta"})
    EXPECT_GE(m.coordinateIndex(c), 0) << c;
  // The visual: a cylinder with its colour; the inertia turned into the link's axes.
  ASSERT_EQ(s.bodies.size(), 1u);
  EXPECT_EQ(s.bodies[0].shape, BodyShape::Cylinder);
  EXPECT_EQ(s.bodies[0].color[0], 1.0f);
  EXPECT_EQ(s.bodies[0].color[1], 0.0f);
  // The collision and dynamics elements are noted once each, never an error.
  ASSERT_EQ(s.notes.size(), 2u);
  EXPECT_NE(s.notes[0].find("all.urdf:9: note: <collision>"), std::string::npos) << s.notes[0];
  EXPECT_NE(s.notes[1].find("all.urdf:20: note: <dynamics>"), std::string::npos) << s.notes[1];
  const Node& turn = m.nodes[std::size_t(m.frames[std::size_t(m.frameIndex("turn"))].node)];
  const double c1 = std::cos(0.3), s1 = std::sin(0.3), c2 = std::cos(0.2), s2 = std::sin(0.2),
               c3 = std::cos(0.1), s3 = std::sin(0.1);
  Eigen::Matrix3d Rx, Ry, Rz;
  Rx << 1, 0, 0, 0, c1, -s1, 0, s1, c1;
  Ry << c2, 0, s2, 0, 1, 0, -s2, 0, c2;
  Rz << c3, -s3, 0, s3, c3, 0, 0, 0, 1;
  const Eigen::Matrix3d R = Rz * Ry * Rx;
  Eigen::Matrix3d I;
  I << 0.02, 0.001, 0, 0.001, 0.03, 0.002, 0, 0.002, 0.04;
  EXPECT_NEAR(turn.inertia.mass(), 2.0, 0.0);
  EXPECT_EIGEN_NEAR(turn.inertia.rotationalInertia(), (R * I * R.transpose()).eval(), 1e-15);
  EXPECT_EIGEN_NEAR(turn.inertia.centreOfMass(), Eigen::Vector3d(0.1, 0, 0), 0.0);
}

TEST(UrdfScene, MimicJointFollowsExactlyWithItsDerivatives) {
  test_support::TempDir dir;
  const std::string urdf = writeFile(dir.path(), "all.urdf", kAllJoints);
  const std::string yaml = "robot:\n  urdf: all.urdf\n  motion:\n    j_cont: \"0.5*sin(2*t)\"\n";
  const std::string scene_path = writeFile(dir.path(), "scene.yaml", yaml);
  const Scene s = loadSceneFile(scene_path);
  const Model& m = s.model;
  Data data(m);
  for (const double t : {0.0, 0.3, 1.7}) {
    evaluate(m, data, t);
    const Jet q = data.q[std::size_t(m.coordinateIndex("j_cont"))];
    const Jet qm = data.q[std::size_t(m.coordinateIndex("j_mimic"))];
    EXPECT_NEAR(q.v, 0.5 * std::sin(2 * t), 1e-15);
    EXPECT_NEAR(qm.v, -2 * q.v + 0.25, 1e-15);
    EXPECT_NEAR(qm.d, -2 * std::cos(2 * t), 1e-14);
    EXPECT_NEAR(qm.dd, 4 * std::sin(2 * t), 1e-14);
  }
}

TEST(UrdfScene, InertialFeedsTheDynamicsAsAYamlFrameInertiaDoes) {
  // The same pendulum twice: from a URDF, and as a YAML frame with its inertia.
  test_support::TempDir dir;
  const std::string urdf = writeFile(dir.path(), "p.urdf", R"(<robot name="p">
  <link name="base"/>
  <link name="arm"><inertial><origin xyz="0.3 0 0"/><mass value="1.5"/>
    <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.02"/></inertial></link>
  <joint name="hinge" type="continuous"><parent link="base"/><child link="arm"/>
    <origin xyz="0 0 1"/><axis xyz="0 1 0"/></joint>
</robot>)");
  const Scene u = loadSceneFile(urdf);
  const Scene y = parseScene(R"(
frames:
  - {name: base}
  - name: arm
    parent: base
    position: [0, 0, 1]
    joint: {type: revolute, axis: y, coordinate: hinge}
    inertia: {mass: 1.5, com: [0.3, 0, 0], tensor: [0.001, 0.02, 0.02]}
gravity: [0, 0, -9.81]
show: {planar: false}
)",
                             "p.yaml");
  DynamicsData du(u.model), dy(y.model);
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(1, 0.7),
                        qd = Eigen::VectorXd::Constant(1, -1.3),
                        qdd = Eigen::VectorXd::Constant(1, 2.1);
  EXPECT_EIGEN_NEAR(rnea(u.model, du, q, qd, qdd), rnea(y.model, dy, q, qd, qdd), 1e-15);
  EXPECT_EIGEN_NEAR(crba(u.model, du, q), crba(y.model, dy, q), 1e-15);
  EXPECT_EIGEN_NEAR(u.model.gravity, Eigen::Vector3d(0, 0, -9.81), 0.0);
}

TEST(UrdfScene, RobotKeyMotionsByJointNameAndRootOnASceneFrame) {
  const std::string yaml = R"(
frames:
  - {name: cart, joint: {type: prismatic, axis: x, motion: "0.1*t"}}
robot:
  urdf: )" + robotPath("gripper") +
                           R"(
  parent: cart
  motion:
    left_finger_joint: {keyframes: [[0, 0], [1, 0.04]]}
points:
  - {name: T, frame: left_finger, position: [0, 0, 0.08]}
show: {points: [T], velocity: [T]}
)";
  const Scene s = parseScene(yaml, "g.yaml");
  const Model& m = s.model;
  EXPECT_EQ(m.frames[std::size_t(m.frameIndex("palm"))].parent_frame, m.frameIndex("cart"));
  Data data(m);
  evaluate(m, data, 1.0);
  EXPECT_NEAR(data.q[std::size_t(m.coordinateIndex("left_finger_joint"))].v, 0.04, 1e-15);
  EXPECT_NEAR(data.q[std::size_t(m.coordinateIndex("right_finger_joint"))].v, -0.04, 1e-15);
  EXPECT_NEAR(data.q[std::size_t(m.coordinateIndex("latch_joint"))].v, 8 * 0.04 + 0.1, 1e-15);
  const PointState T = pointState(m, data, m.pointIndex("T"));
  EXPECT_EIGEN_NEAR(T.I_r_OP, Eigen::Vector3d(0.1, 0.06, 0.12), 1e-15);
  EXPECT_FALSE(s.show.planar);
}

TEST(UrdfScene, AMotionBeyondALimitIsAWarningAtTheMotion) {
  const std::string yaml = "time: {start: 0, end: 2}\nrobot:\n  urdf: " + robotPath("stage") +
                           "\n  motion:\n    x_joint: \"0.2*t\"\n    y_joint: 0.1\n";
  const Scene s = parseScene(yaml, "stage.yaml");
  ASSERT_EQ(s.notes.size(), 1u);
  EXPECT_EQ(s.notes[0].rfind("stage.yaml:5:14: warning: joint 'x_joint' reaches ", 0), 0u)
      << s.notes[0];
  EXPECT_NE(s.notes[0].find("beyond its upper limit 0.3"), std::string::npos) << s.notes[0];
}

TEST(UrdfScene, PackagePathsAsRosFindsThem) {
  test_support::TempDir dir;
  writeFile(dir.path(), "ws/src/my_robot/package.xml", "<package><name>my_robot</name></package>");
  writeFile(dir.path(), "ws/src/my_robot/meshes/a.stl", "solid a\nendsolid a\n");
  writeFile(dir.path(), "other/named_pkg/meshes/b.stl", "solid b\nendsolid b\n");
  writeFile(dir.path(), "robot/urdf/r.urdf", "<robot/>");
  writeFile(dir.path(), "robot/meshes/c.stl", "solid c\nendsolid c\n");
  const std::vector<std::string> paths{(dir.path() / "ws").string(),
                                       (dir.path() / "other").string()};
  const std::string urdf = (dir.path() / "robot/urdf/r.urdf").string();
  const auto a = resolveMeshPath("package://my_robot/meshes/a.stl", urdf, paths);
  ASSERT_TRUE(a.path);
  EXPECT_EQ(std::filesystem::path(*a.path), dir.path() / "ws/src/my_robot/meshes/a.stl");
  const auto b = resolveMeshPath("package://named_pkg/meshes/b.stl", urdf, paths);
  ASSERT_TRUE(b.path);
  EXPECT_EQ(std::filesystem::path(*b.path), dir.path() / "other/named_pkg/meshes/b.stl");
  const auto c = resolveMeshPath("../meshes/c.stl", urdf, paths);
  ASSERT_TRUE(c.path);
  const auto missing = resolveMeshPath("package://nothing/x.stl", urdf, paths);
  EXPECT_FALSE(missing.path);
  EXPECT_EQ(missing.tried.size(), 2u);
}

}  // namespace
}  // namespace kinviz
