// The acceleration polygon against the relative accelerations it stands for: each edge is
// a_B - a_A and the sum of its parts to 1e-12; the normal part is -omega^2 r_AB (towards A),
// the tangential alpha x r_AB perpendicular to AB; for the quick-return's block the Coriolis
// part is 2 omega x s' x_lever and the sliding part s'' x_lever (the block's joint, exact).
#include "kinematics/graphical/acceleration_polygon.hpp"

#include <gtest/gtest.h>

#include "kinematics/multibody/evaluate.hpp"
#include "kinematics/multibody/forward_kinematics.hpp"
#include "tests/eigen_near.hpp"
#include "tests/kinematics/graphical/graphical_scenes.hpp"

namespace kinviz {
namespace {

using test_support::loadExample;

void expectEdgesAreRelativeAccelerations(const Model& m, const Data& d,
                                         const AccelerationPolygon& p) {
  for (const PolygonVertex& v : p.vertices) {
    if (v.coincident_link < 0) {
      EXPECT_EIGEN_NEAR(v.tip, pointState(m, d, v.point).I_a_P, 0.0);
    }
  }
  for (const AccelerationEdge& e : p.edges) {
    const Eigen::Vector3d ab =
        p.vertices[std::size_t(e.to)].tip - p.vertices[std::size_t(e.from)].tip;
    EXPECT_EIGEN_NEAR(e.first + e.second, ab, 1e-12 * (1.0 + ab.norm()));
    if (e.kind != VelocityEdge::Kind::Rotation) continue;
    const NodeState L = frameState(m, d, e.link);
    const double w = L.I_omega_IN.z();
    EXPECT_EIGEN_NEAR(e.first, -w * w * e.I_r_AB, 1e-12 * (1.0 + ab.norm()));
    EXPECT_NEAR(e.second.dot(e.I_r_AB), 0.0, 1e-12 * (1.0 + ab.norm()));
    EXPECT_NEAR(e.second.norm(), std::abs(L.I_alpha_IN.z()) * e.I_r_AB.norm(), 1e-12);
  }
}

TEST(AccelerationPolygon, FourBarEdgesAreNormalPlusTangential) {
  const Scene s = loadExample("four_bar");
  const Model& m = s.model;
  Data d(m);
  PolygonRequest r;
  r.links.push_back({m.frameIndex("crank"), {m.pointIndex("A"), m.pointIndex("B")}});
  r.links.push_back(
      {m.frameIndex("coupler"), {m.pointIndex("B"), m.pointIndex("C"), m.pointIndex("K")}});
  r.links.push_back({m.frameIndex("rocker"), {m.pointIndex("D"), m.pointIndex("C")}});
  for (double t = 0.0; t < 5.2; t += 0.37) {
    evaluate(m, d, t);
    const AccelerationPolygon p = accelerationPolygon(m, d, r);
    ASSERT_EQ(p.edges.size(), 5u);
    expectEdgesAreRelativeAccelerations(m, d, p);
    // The crank turns at a constant rate: its edge has no tangential part.
    EXPECT_EIGEN_NEAR(p.edges[0].second, Eigen::Vector3d::Zero(), 1e-12);
  }
}

TEST(AccelerationPolygon, QuickReturnHasCoriolisAndSlidingParts) {
  const Scene s = loadExample("quick_return");
  const Model& m = s.model;
  Data d(m);
  PolygonRequest r;
  const int lever = m.frameIndex("lever");
  r.links.push_back({m.frameIndex("crank"), {m.pointIndex("O"), m.pointIndex("A")}});
  r.links.push_back({lever, {m.pointIndex("C"), m.pointIndex("B")}});
  r.sliding.push_back({m.pointIndex("A"), lever});
  const std::size_t s_coord = std::size_t(m.coordinateIndex("s"));
  double most_coriolis = 0.0;
  for (double t = 0.0; t < 4.1; t += 0.29) {
    evaluate(m, d, t);
    const AccelerationPolygon p = accelerationPolygon(m, d, r);
    ASSERT_EQ(p.edges.size(), 4u);
    expectEdgesAreRelativeAccelerations(m, d, p);
    const AccelerationEdge& slide = p.edges.back();
    ASSERT_EQ(slide.kind, VelocityEdge::Kind::Sliding);
    const NodeState L = frameState(m, d, lever);
    const Eigen::Vector3d x = L.R_IN.col(0);
    EXPECT_EIGEN_NEAR(slide.first, 2.0 * L.I_omega_IN.cross(d.q[s_coord].d * x), 1e-12);
    EXPECT_EIGEN_NEAR(slide.second, d.q[s_coord].dd * x, 1e-12);
    most_coriolis = std::max(most_coriolis, slide.first.norm());
  }
  EXPECT_GT(most_coriolis, 0.1);  // the example shows a Coriolis part worth drawing
}

}  // namespace
}  // namespace kinviz
