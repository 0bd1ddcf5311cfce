// The side of a joint a torque arc is centred on: the middle of the widest free angle between
// the directions that meet at the joint, up when none do, ties to the one nearest up; over an
// animation, the one free angle that is widest at its narrowest.
#include "render/view/torque_arc_side.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace kinviz::render {
namespace {

const Eigen::Vector3d X = Eigen::Vector3d::UnitX(), Y = Eigen::Vector3d::UnitY(),
                      Z = Eigen::Vector3d::UnitZ();

void expectNear(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  EXPECT_LT((a - b).norm(), 1e-12) << a.transpose() << " vs " << b.transpose();
}

TEST(TorqueArcSide, UpWhenNothingMeetsTheJoint) {
  expectNear(torqueArcSide(Z, Y, {}), Y);
  // Directions along the axis do not count; up is projected into the arc's plane.
  expectNear(torqueArcSide(Z, Eigen::Vector3d(0, 1, 1), {Z, -2 * Z}), Y);
}

TEST(TorqueArcSide, OppositeALoneLink) {
  expectNear(torqueArcSide(Z, Y, {Y}), -Y);
  expectNear(torqueArcSide(Z, Y, {Eigen::Vector3d(1, 1, 0)}),
             Eigen::Vector3d(-1, -1, 0) / std::sqrt(2.0));
  // Between two links, in the wider angle: links along +x and +y leave 270 degrees about -x-y.
  expectNear(torqueArcSide(Z, Y, {2 * X, 3 * Y}), Eigen::Vector3d(-1, -1, 0) / std::sqrt(2.0));
}

TEST(TorqueArcSide, WidestGapNearestUpThenClockwise) {
  // At the origin of a planar picture: the grid's axes (both ways) and a link at -120 degrees.
  const Eigen::Vector3d link(std::cos(-2.0944), std::sin(-2.0944), 0);
  // Three free quadrants of 90 degrees; the two upper ones are equally near up: the one
  // clockwise of up about +z (towards +x) wins.
  expectNear(torqueArcSide(Z, Y, {X, -X, Y, -Y, link}), Eigen::Vector3d(1, 1, 0) / std::sqrt(2.0));
  // A link in the upper right quadrant leaves the upper left one the nearest to up.
  expectNear(torqueArcSide(Z, Y, {X, -X, Y, -Y, Eigen::Vector3d(1, 1, 0)}),
             Eigen::Vector3d(-1, 1, 0) / std::sqrt(2.0));
  // About -z the clockwise side of up is -x.
  expectNear(torqueArcSide(-Z, Y, {X, -X, Y, -Y}), Eigen::Vector3d(-1, 1, 0) / std::sqrt(2.0));
}

// An elbow bending through straight: the free angle above (from the forearm, counterclockwise to
// the upper arm) is the wider while the forearm points below the upper arm's line, the one
// below after. An animation keeps the one that is widest at its narrowest.
TEST(TorqueArcSide, AnAnimationKeepsTheFreeAngleWidestAtItsNarrowest) {
  const auto elbow = [](double b) {
    return ArcInstant{Z, Y, {{-X, 0}, {Eigen::Vector3d(std::cos(b), std::sin(b), 0), 1}}};
  };
  std::vector<ArcInstant> motion;
  for (double b = -0.6; b <= 0.4 + 1e-12; b += 0.05) motion.push_back(elbow(b));
  // One frame at a time the side flips from above to below at b = 0 ...
  EXPECT_GT(chooseArcSide(Z, Y, motion.front().blocked).direction.y(), 0.0);
  EXPECT_LT(chooseArcSide(Z, Y, motion.back().blocked).direction.y(), 0.0);
  // ... the motion keeps the free angle from the forearm (key 1): pi - 0.4 at its narrowest,
  // against pi - 0.6 for the one below.
  const int gap = steadyArcGap(motion);
  EXPECT_EQ(gap, 1);
  for (const ArcInstant& i : motion) {
    const ArcSide side = chooseArcSide(i.axis, i.up, i.blocked, gap);
    EXPECT_EQ(side.gap, 1);
    EXPECT_GT(side.direction.y(), 0.3);
  }
  // In the middle of that free angle as it is at each instant.
  expectNear(chooseArcSide(Z, Y, elbow(0.4).blocked, gap).direction,
             Eigen::Vector3d(std::cos(0.5 * (0.4 + M_PI)), std::sin(0.5 * (0.4 + M_PI)), 0));
}

TEST(TorqueArcSide, AFreeAngleMissingAtAnInstantCountsAsNone) {
  // A triad's axis (key 7) blocks only at the first instant: the free angle from it, the widest
  // there, is not kept, since the second instant does not have it.
  const ArcInstant first{Z, Y, {{X, 1}, {Y, 7}}};
  EXPECT_EQ(chooseArcSide(Z, Y, first.blocked).gap, 7);
  const ArcInstant second{Z, Y, {{X, 1}}};
  EXPECT_EQ(steadyArcGap({first, second}), 1);
  // One instant: the one chooseArcSide picks there. Of equally wide ones (a straight link through
  // the joint leaves two of pi), the one whose middle is nearest up (above: from +x).
  EXPECT_EQ(steadyArcGap({first}), 7);
  const ArcInstant line{Z, Y, {{-X, 1}, {X, 0}}};
  EXPECT_EQ(steadyArcGap({line, line}), 0);
  EXPECT_GT(chooseArcSide(Z, Y, line.blocked, 0).direction.y(), 0.99);
  // The grid's axes and a link that swings through the upper right quadrant: of the three
  // quadrants that stay free, the upper left one (the widest at the first instant, the upper
  // right one, is not kept).
  const auto swing = [](double a) {
    return ArcInstant{Z, Y, {{X, 0}, {Y, 1}, {-X, 2}, {-Y, 3}, {{std::cos(a), std::sin(a), 0}, 4}}};
  };
  EXPECT_EQ(chooseArcSide(Z, Y, swing(-M_PI / 2).blocked).gap, 0);
  EXPECT_EQ(steadyArcGap({swing(-M_PI / 2), swing(0.7), swing(-0.3)}), 1);
  EXPECT_EQ(steadyArcGap({ArcInstant{Z, Y, {}}}), -1);
  // Kept but absent at a state: the widest there.
  expectNear(chooseArcSide(Z, Y, second.blocked, 7).direction, -X);
}

}  // namespace
}  // namespace kinviz::render
