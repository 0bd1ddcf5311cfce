// The side of a joint a torque arc is centred on: the middle of the widest free angle between
// the directions that meet at the joint, up when none do, ties to the one nearest up.
#include "render/torque_arc_side.hpp"

#include <gtest/gtest.h>

#include <cmath>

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

}  // namespace
}  // namespace kinviz::render
