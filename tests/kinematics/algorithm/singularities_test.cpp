// Singularity flags at constructed poses whose singular values and gimbal distances are known in
// closed form: a two-link arm (sigma_min sigma_max = a1 a2 |sin theta2|), Euler z-x-z and
// Tait-Bryan z-y-x joints (distance = |q2| or pi/2 - |q2|), a four-bar with its coupler and
// rocker lined up (the constraint Jacobian's columns parallel).
#include "kinematics/algorithm/singularities.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "kinematics/multibody/evaluate.hpp"
#include "kinematics/multibody/jacobians.hpp"
#include "kinematics/scene/scene.hpp"

namespace kinviz {
namespace {

Scene load(const std::string& name) {
  return loadSceneFile(std::string(KINVIZ_SOURCE_DIR) + "/assets/scenes/" + name + ".yaml");
}

// Sets the coordinates by name (the others keep their value), rates zero, and runs forward
// kinematics.
void pose(const Model& m, Data& d, std::initializer_list<std::pair<const char*, double>> q) {
  for (const auto& [name, v] : q) d.q[std::size_t(m.coordinateIndex(name))] = Jet::constant(v);
  forwardKinematics(m, d);
}

TEST(Singularities, ChecksFollowTheStructure) {
  const Scene arm = load("two_link");
  const SingularityChecks a = singularityChecks(arm.model, true);
  EXPECT_TRUE(a.gimbals.empty());
  EXPECT_FALSE(a.loops);
  // P moves with theta1 only, Q with theta1 and theta2: only Q can lose rank.
  ASSERT_EQ(a.arm_points.size(), 1u);
  EXPECT_EQ(arm.model.points[std::size_t(a.arm_points[0])].name, "Q");
  const Scene four = load("four_bar");
  const SingularityChecks f = singularityChecks(four.model, true);
  EXPECT_TRUE(f.loops);
  EXPECT_TRUE(f.arm_points.empty());  // one independent coordinate moves every point
  const Scene euler = load("euler_zxz");
  EXPECT_EQ(singularityChecks(euler.model, false).gimbals.size(), 1u);
}

TEST(Singularities, StretchedAndFoldedArmLosesRank) {
  const Scene s = load("two_link");
  const Model& m = s.model;
  const double a1 = s.parameters.at("a1"), a2 = s.parameters.at("a2");
  const SingularityChecks checks = singularityChecks(m, true);
  Data d(m);
  for (const double theta2 : {0.0, std::numbers::pi, 0.004, 0.3, 1.2, -2.0}) {
    SCOPED_TRACE(theta2);
    pose(m, d, {{"theta1", 0.7}, {"theta2", theta2}});
    const Singularities r = evaluateSingularities(m, d, checks, independentRates(m, d));
    ASSERT_EQ(r.arms.size(), 1u);
    EXPECT_NEAR(r.arms[0].sigma_min * r.arms[0].sigma_max, a1 * a2 * std::abs(std::sin(theta2)),
                1e-12);
    EXPECT_EQ(r.arms[0].near, r.arms[0].sigma_min < kRankRatio * r.arms[0].sigma_max);
    EXPECT_EQ(r.arms[0].near, std::abs(std::sin(theta2)) < 0.01);
  }
}

// Stretched or folded exactly (theta2 = 0, pi) the Jacobian is singular at round-off; nearly
// stretched it is only near singular. The lost direction is along the arm (radial from O), and
// the rates that do not move the tip satisfy (a1 + a2 cos theta2) w1 + a2 cos theta2 w2 = 0
// (the tip's speed across the straight arm).
TEST(Singularities, SingularOrNearWithTheLostDirection) {
  const Scene s = load("two_link");
  const Model& m = s.model;
  const double a1 = s.parameters.at("a1"), a2 = s.parameters.at("a2");
  const SingularityChecks checks = singularityChecks(m, true);
  Data d(m);
  for (const double theta2 : {0.0, std::numbers::pi, 0.004, 1.2}) {
    SCOPED_TRACE(theta2);
    const double theta1 = 0.7;
    pose(m, d, {{"theta1", theta1}, {"theta2", theta2}});
    const RankFlag f = evaluateSingularities(m, d, checks, independentRates(m, d)).arms[0];
    const bool exact = std::abs(std::sin(theta2)) < 1e-15;
    EXPECT_EQ(f.singular, exact);
    EXPECT_EQ(f.near, std::abs(std::sin(theta2)) < 0.01);
    ASSERT_EQ(f.left.size(), 2);
    ASSERT_EQ(f.right.size(), 2);
    EXPECT_NEAR(f.left.norm(), 1.0, 1e-14);
    EXPECT_NEAR(f.right.norm(), 1.0, 1e-14);
    if (!f.near) continue;
    // Q lies along (cos theta1, sin theta1) from O, up to the sign the flag fixes.
    const Eigen::Vector2d radial(std::cos(theta1), std::sin(theta1));
    EXPECT_NEAR(std::abs(f.left.dot(radial)), 1.0, 1e-5);
    if (exact) {
      const double c2 = std::cos(theta2);
      EXPECT_NEAR((a1 + a2 * c2) * f.right(0) + a2 * c2 * f.right(1), 0.0, 1e-12);
      // J times the right vector vanishes.
      const Point& q = m.points[std::size_t(m.pointIndex("Q"))];
      const Eigen::MatrixXd J = pointJacobian(m, d, q.frame, q.position);
      EXPECT_LT((J.topRows(2) * f.right).norm(), 1e-12);
    }
  }
}

TEST(Singularities, PointsOnAMobileBaseAreNoArms) {
  EXPECT_TRUE(singularityChecks(load("diff_drive").model, true).arm_points.empty());
  EXPECT_TRUE(singularityChecks(load("bicycle").model, true).arm_points.empty());
}

TEST(Singularities, GimbalLockAtTheSingularMiddleAngle) {
  for (const char* name : {"euler_zxz", "tait_bryan_zyx"}) {
    SCOPED_TRACE(name);
    const bool tait_bryan = std::string(name) == "tait_bryan_zyx";
    const Scene s = load(name);
    const Model& m = s.model;
    const SingularityChecks checks = singularityChecks(m, false);
    ASSERT_EQ(checks.gimbals.size(), 1u);
    Data d(m);
    for (const double theta : {0.0, 0.01, 0.3, 1.2, 1.5703, std::numbers::pi / 2, 2.5}) {
      SCOPED_TRACE(theta);
      pose(m, d, {{"psi", 0.4}, {"theta", theta}, {"phi", -1.1}});
      const Singularities r = evaluateSingularities(m, d, checks, independentRates(m, d));
      ASSERT_EQ(r.gimbals.size(), 1u);
      EXPECT_DOUBLE_EQ(r.gimbals[0].middle_angle, theta);
      const double expected =
          tait_bryan ? std::asin(std::abs(std::cos(theta))) : std::asin(std::abs(std::sin(theta)));
      EXPECT_NEAR(r.gimbals[0].distance, expected, 1e-9);
      EXPECT_EQ(r.gimbals[0].near, expected < kGimbalLockDistance);
    }
  }
}

TEST(Singularities, FourBarTogglesWhenCouplerAndRockerLineUp) {
  const Scene s = load("four_bar");
  const Model& m = s.model;
  const double b = s.parameters.at("b"), c = s.parameters.at("c");
  const SingularityChecks checks = singularityChecks(m, true);
  Data d(m);
  // The coupler's absolute angle theta2 + theta3 equal to the rocker's theta4 (or opposite):
  // the constraint Jacobian's columns b e3_perp and -c e4_perp are parallel.
  for (const double offset : {0.0, std::numbers::pi}) {
    pose(m, d, {{"theta2", 1.1}, {"theta3", 0.4 + offset - 1.1}, {"theta4", 0.4}});
    const Singularities r = evaluateSingularities(m, d, checks, independentRates(m, d));
    EXPECT_LT(r.loops.sigma_min, 1e-12);
    EXPECT_NEAR(r.loops.sigma_max, std::hypot(b, c), 1e-12);
    EXPECT_TRUE(r.loops.near);
  }
  // At right angles the columns are orthogonal: singular values b and c.
  pose(m, d, {{"theta2", 1.1}, {"theta3", 0.4 + std::numbers::pi / 2 - 1.1}, {"theta4", 0.4}});
  const Singularities r = evaluateSingularities(m, d, checks, independentRates(m, d));
  EXPECT_NEAR(r.loops.sigma_min, std::min(b, c), 1e-12);
  EXPECT_NEAR(r.loops.sigma_max, std::max(b, c), 1e-12);
  EXPECT_FALSE(r.loops.near);
}

}  // namespace
}  // namespace kinviz
