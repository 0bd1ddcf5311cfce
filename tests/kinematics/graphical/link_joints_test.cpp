// The links and joints Kennedy's construction starts from, whether a point lies on a link, and
// whether a scene's motion is planar, on the built-in examples.
#include "kinematics/graphical/link_joints.hpp"

#include <gtest/gtest.h>

#include "tests/eigen_near.hpp"
#include "tests/kinematics/graphical/graphical_scenes.hpp"

namespace kinviz {
namespace {

using test_support::loadExample;

TEST(LinkJoints, FourBarHasFourPinsAtItsJoints) {
  const Scene s = loadExample("four_bar");
  const Model& m = s.model;
  const std::vector<LinkJoint> joints = linkJoints(m);
  ASSERT_EQ(joints.size(), 4u);  // A, B and D from the revolute joints, C from the loop
  for (const LinkJoint& j : joints) EXPECT_EQ(j.kind, LinkJoint::Kind::Pin);
  // D: the rocker's pivot, at (d, 0) on the ground.
  EXPECT_EQ(joints[2].a, 0);
  EXPECT_EQ(joints[2].b, m.frameIndex("rocker"));
  EXPECT_EIGEN_NEAR(joints[2].L_r_a, Eigen::Vector3d(1, 0, 0), 0.0);
  // C: the loop, at (b, 0) on the coupler and (c, 0) on the rocker.
  EXPECT_EQ(joints[3].loop, 0);
  EXPECT_EIGEN_NEAR(joints[3].L_r_a, Eigen::Vector3d(1.0, 0, 0), 0.0);
  EXPECT_EIGEN_NEAR(joints[3].L_r_b, Eigen::Vector3d(0.8, 0, 0), 0.0);
}

TEST(LinkJoints, PointsOnLinksThroughPins) {
  const Scene s = loadExample("four_bar");
  const Model& m = s.model;
  const auto on = [&](const char* p, const char* f) {
    return pointOnLink(m, m.pointIndex(p), m.frameIndex(f));
  };
  EXPECT_TRUE(on("B", "crank"));    // fixed to it
  EXPECT_TRUE(on("B", "coupler"));  // the coupler's pivot on the crank
  EXPECT_TRUE(on("C", "coupler"));  // the loop's pin
  EXPECT_TRUE(on("K", "coupler"));
  EXPECT_TRUE(on("A", "crank"));  // the crank's pivot on the ground
  EXPECT_FALSE(on("K", "crank"));
  EXPECT_FALSE(on("C", "crank"));
  EXPECT_FALSE(on("A", "rocker"));
  EXPECT_FALSE(on("D", "crank"));
}

TEST(LinkJoints, SliderCrankHasASliderAlongX) {
  const Scene s = loadExample("slider_crank");
  const Model& m = s.model;
  int sliders = 0;
  for (const LinkJoint& j : linkJoints(m)) {
    if (j.kind != LinkJoint::Kind::Slider) continue;
    ++sliders;
    EXPECT_EQ(j.b, m.frameIndex("slider"));
    EXPECT_EIGEN_NEAR(j.a_axis, Eigen::Vector3d(1, 0, 0), 1e-15);
  }
  EXPECT_EQ(sliders, 1);
}

TEST(LinkJoints, PlanarAndSpatialScenes) {
  for (const char* planar :
       {"four_bar", "slider_crank", "quick_return", "six_bar", "wheel_in_ring", "three_link"})
    EXPECT_FALSE(firstSpatialFrame(loadExample(planar).model).has_value()) << planar;
  for (const char* spatial : {"spatial_arm", "spinning_top", "quadrotor"})
    EXPECT_TRUE(firstSpatialFrame(loadExample(spatial).model).has_value()) << spatial;
}

}  // namespace
}  // namespace kinviz
