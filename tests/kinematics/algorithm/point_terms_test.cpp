// The terms of a point's velocity and acceleration relative to a moving body: the bead sliding
// along a spinning rod in closed form (relative, Coriolis, centripetal and tangential terms),
// the terms summing to the totals for random trees and random ancestor bodies, and the rigid
// case (the point's own frame) with nothing relative.
#include "kinematics/algorithm/point_terms.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "kinematics/multibody/forward_kinematics.hpp"
#include "tests/eigen_near.hpp"
#include "tests/kinematics/random_tree.hpp"

namespace kinviz {
namespace {

// Frame A turns about z of I by phi; frame S slides along A's x by s; the bead P is S's origin.
Model spinningRod() {
  Model m;
  m.coordinates.resize(2);
  m.coordinates[0].name = "phi";
  m.coordinates[1].name = "s";
  Node turn, slide;
  turn.joint = AxisJoint::Revolute;
  turn.coordinate = 0;
  slide.joint = AxisJoint::Prismatic;
  slide.axis = Eigen::Vector3d::UnitX();
  slide.coordinate = 1;
  slide.parent = 0;
  m.nodes = {turn, slide};
  m.frames.push_back({"I", "I", -1, -1, JointType::Fixed});
  m.frames.push_back({"A", "A", 0, 0, JointType::Revolute});
  m.frames.push_back({"S", "S", 1, 1, JointType::Prismatic});
  m.points.push_back({"P", "P", 2, Eigen::Vector3d::Zero()});
  return m;
}

TEST(PointTerms, BeadOnASpinningRodInClosedForm) {
  const Model m = spinningRod();
  Data data(m);
  const double phi = 0.7, phid = 1.3, phidd = -0.4, s = 0.8, sd = 0.5, sdd = 0.9;
  data.q[0] = {phi, phid, phidd};
  data.q[1] = {s, sd, sdd};
  forwardKinematics(m, data);
  ASSERT_TRUE(relativeMotionComputable(m, 1, 2));
  const PointTerms t = pointTerms(m, data, TermsBase{1, Eigen::Vector3d::Zero()}, 0);
  const Eigen::Vector3d e_r(std::cos(phi), std::sin(phi), 0), e_t(-std::sin(phi), std::cos(phi), 0);
  EXPECT_TRUE(t.relative_computed);
  EXPECT_EIGEN_NEAR(t.r, s * e_r, 1e-14);
  EXPECT_EIGEN_NEAR(t.v_base, Eigen::Vector3d::Zero(), 1e-14);
  EXPECT_EIGEN_NEAR(t.omega_x_r, s * phid * e_t, 1e-14);
  EXPECT_EIGEN_NEAR(t.v_rel, sd * e_r, 1e-14);
  EXPECT_EIGEN_NEAR(t.alpha_x_r, s * phidd * e_t, 1e-14);
  EXPECT_EIGEN_NEAR(t.centripetal, -s * phid * phid * e_r, 1e-14);
  EXPECT_EIGEN_NEAR(t.coriolis, 2.0 * sd * phid * e_t, 1e-14);
  EXPECT_EIGEN_NEAR(t.a_rel, sdd * e_r, 1e-14);
  EXPECT_EIGEN_NEAR(t.a, (sdd - s * phid * phid) * e_r + (s * phidd + 2.0 * sd * phid) * e_t,
                    1e-14);
  // Relative to the point's own frame S nothing is relative, and relative to I everything is.
  const PointTerms own = pointTerms(m, data, TermsBase{2, Eigen::Vector3d::Zero()}, 0);
  EXPECT_EQ(own.v_rel, Eigen::Vector3d::Zero());
  EXPECT_EQ(own.a_rel, Eigen::Vector3d::Zero());
  EXPECT_EIGEN_NEAR(own.v_base + own.omega_x_r, t.v, 1e-14);
  const PointTerms inertial = pointTerms(m, data, TermsBase{0, Eigen::Vector3d::Zero()}, 0);
  EXPECT_EIGEN_NEAR(inertial.v_rel, t.v, 1e-14);
  EXPECT_EIGEN_NEAR(inertial.a_rel, t.a, 1e-14);
}

// Every frame of a random tree, a point on each, decomposed relative to every ancestor frame
// (and a base point on it): the terms, computed apart from the totals, sum to them.
TEST(PointTerms, TermsSumToTheTotalsOnRandomTrees) {
  std::mt19937 rng(29);
  int checked = 0;
  for (int trial = 0; trial < 40; ++trial) {
    Model m = testing::randomTree(rng, 6);
    std::vector<int> frame_of_node(m.nodes.size());
    for (std::size_t n = 0; n < m.nodes.size(); ++n) {
      const int parent = m.nodes[n].parent;
      frame_of_node[n] = int(m.frames.size());
      m.frames.push_back({"F" + std::to_string(n), "", int(n),
                          parent < 0 ? 0 : frame_of_node[std::size_t(parent)], JointType::Fixed});
      m.points.push_back(
          {"P" + std::to_string(n), "", frame_of_node[n], testing::randomVector(rng, 0.5)});
    }
    Data data(m);
    for (Jet& q : data.q) {
      const Eigen::Vector3d v = testing::randomVector(rng, 1.5);
      q = {v.x(), v.y(), v.z()};
    }
    forwardKinematics(m, data);
    for (std::size_t p = 0; p < m.points.size(); ++p) {
      for (int a = 0; a < int(m.frames.size()); ++a) {
        if (!relativeMotionComputable(m, a, m.points[p].frame)) continue;
        const TermsBase base{a, testing::randomVector(rng, 0.4)};
        const PointTerms t = pointTerms(m, data, base, int(p));
        ASSERT_TRUE(t.relative_computed);
        EXPECT_EIGEN_NEAR(t.v_base + t.omega_x_r + t.v_rel, t.v, 1e-12);
        EXPECT_EIGEN_NEAR(t.transport() + t.coriolis + t.a_rel, t.a, 1e-12);
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 400);
}

// A body off the point's chain has no motion of its own to hold: the relative terms are the
// remainders, flagged as such.
TEST(PointTerms, BodiesOffTheChainGiveRemainders) {
  Model m = spinningRod();
  Node other;
  other.joint = AxisJoint::Revolute;
  other.axis = Eigen::Vector3d::UnitX();
  other.coordinate = 2;
  m.coordinates.push_back({});
  m.coordinates[2].name = "beta";
  m.nodes.push_back(other);
  m.frames.push_back({"C", "C", 2, 0, JointType::Revolute});
  Data data(m);
  data.q = {{0.3, 0.2, 0.1}, {0.5, 0.4, 0.3}, {0.9, -0.7, 0.2}};
  forwardKinematics(m, data);
  EXPECT_FALSE(relativeMotionComputable(m, 3, 2));
  const PointTerms t = pointTerms(m, data, TermsBase{3, Eigen::Vector3d(0, 0.2, 0)}, 0);
  EXPECT_FALSE(t.relative_computed);
  EXPECT_EIGEN_NEAR(t.v_base + t.omega_x_r + t.v_rel, t.v, 1e-12);
  EXPECT_EIGEN_NEAR(t.transport() + t.coriolis + t.a_rel, t.a, 1e-12);
}

}  // namespace
}  // namespace kinviz
