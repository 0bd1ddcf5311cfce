// The velocity polygon against the relative velocities it stands for, on the four-bar, the
// slider-crank and the quick-return mechanism over their motion.
#include "kinematics/graphical/velocity_polygon.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "kinematics/multibody/evaluate.hpp"
#include "kinematics/multibody/forward_kinematics.hpp"
#include "tests/eigen_near.hpp"
#include "tests/kinematics/graphical/graphical_scenes.hpp"

namespace kinviz {
namespace {

using test_support::loadExample;

PolygonRequest request(
    const Model& m, std::initializer_list<std::pair<const char*, std::vector<const char*>>> links) {
  PolygonRequest r;
  for (const auto& [frame, points] : links) {
    PolygonLink l;
    l.frame = m.frameIndex(frame);
    for (const char* p : points) l.points.push_back(m.pointIndex(p));
    r.links.push_back(l);
  }
  return r;
}

// Each edge ab is v_B - v_A, and omega x r_AB of its link, to 1e-12; o->a is v_A.
void expectEdgesAreRelativeVelocities(const Model& m, const Data& d, const VelocityPolygon& p) {
  for (const PolygonVertex& v : p.vertices) {
    if (v.coincident_link < 0) {
      EXPECT_EIGEN_NEAR(v.tip, pointState(m, d, v.point).I_v_P, 0.0);
    }
  }
  for (const VelocityEdge& e : p.edges) {
    const Eigen::Vector3d ab =
        p.vertices[std::size_t(e.to)].tip - p.vertices[std::size_t(e.from)].tip;
    const double scale = 1.0 + ab.norm();
    EXPECT_EIGEN_NEAR(e.value, ab, 1e-12 * scale);
    if (e.kind == VelocityEdge::Kind::Rotation) {
      // Perpendicular to AB.
      EXPECT_NEAR(e.value.dot(e.I_r_AB), 0.0, 1e-12 * scale * (1.0 + e.I_r_AB.norm()));
    }
  }
}

TEST(VelocityPolygon, FourBarEdgesAreRelativeVelocitiesAndTheCouplerImageIsSimilar) {
  const Scene s = loadExample("four_bar");
  const Model& m = s.model;
  Data d(m);
  const PolygonRequest r =
      request(m, {{"crank", {"A", "B"}}, {"coupler", {"B", "C", "K"}}, {"rocker", {"D", "C"}}});
  const int coupler = m.frameIndex("coupler");
  for (double t = 0.0; t < 5.2; t += 0.37) {
    evaluate(m, d, t);
    const VelocityPolygon p = velocityPolygon(m, d, r);
    ASSERT_EQ(p.vertices.size(), 5u);  // A B C K D
    ASSERT_EQ(p.edges.size(), 1u + 3u + 1u);
    expectEdgesAreRelativeVelocities(m, d, p);
    // The image bck of the coupler BCK is BCK turned by 90 degrees (sense of omega) and scaled
    // by |omega|: tip_X - tip_B = omega x (X - B) for every point X of it.
    const double w = frameState(m, d, coupler).I_omega_IN.z();
    const Eigen::Matrix3d turn =
        Eigen::AngleAxisd(std::copysign(M_PI / 2, w), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const PolygonVertex& b =
        p.vertices[std::size_t(polygonVertexIndex(p.vertices, m.pointIndex("B")))];
    for (const char* x : {"C", "K"}) {
      const PolygonVertex& v =
          p.vertices[std::size_t(polygonVertexIndex(p.vertices, m.pointIndex(x)))];
      EXPECT_EIGEN_NEAR(v.tip - b.tip, std::abs(w) * (turn * (v.I_r_OP - b.I_r_OP)), 1e-12);
    }
  }
}

TEST(VelocityPolygon, QuickReturnSlidingEdgeIsTheBlocksRateAlongTheLever) {
  const Scene s = loadExample("quick_return");
  const Model& m = s.model;
  Data d(m);
  PolygonRequest r = request(m, {{"crank", {"O", "A"}}, {"lever", {"C", "B"}}});
  const int lever = m.frameIndex("lever");
  r.sliding.push_back({m.pointIndex("A"), lever});
  const int s_coord = m.coordinateIndex("s");
  for (double t = 0.0; t < 4.1; t += 0.29) {
    evaluate(m, d, t);
    const VelocityPolygon p = velocityPolygon(m, d, r);
    ASSERT_EQ(p.vertices.size(), 5u);  // O A C B, and A on the lever
    ASSERT_EQ(p.edges.size(), 4u);     // OA, CB, C -> A4, A4 -> A
    expectEdgesAreRelativeVelocities(m, d, p);
    const VelocityEdge& slide = p.edges.back();
    ASSERT_EQ(slide.kind, VelocityEdge::Kind::Sliding);
    // The block slides along the lever's x axis at s': v_rel = s' x_lever.
    const NodeState L = frameState(m, d, lever);
    EXPECT_EIGEN_NEAR(slide.value, d.q[std::size_t(s_coord)].d * L.R_IN.col(0), 1e-12);
    // The lever's point under A moves perpendicular to CA.
    const VelocityEdge& under = p.edges[2];
    EXPECT_NEAR(under.value.dot(under.I_r_AB), 0.0, 1e-12);
  }
}

TEST(VelocityPolygon, SliderCrankSliderVertexLiesOnTheSlide) {
  const Scene s = loadExample("slider_crank");
  const Model& m = s.model;
  Data d(m);
  const PolygonRequest r = request(m, {{"crank", {"O", "A"}}, {"rod", {"A", "B"}}});
  for (double t = 0.1; t < 3.1; t += 0.4) {
    evaluate(m, d, t);
    const VelocityPolygon p = velocityPolygon(m, d, r);
    expectEdgesAreRelativeVelocities(m, d, p);
    // b lies on the horizontal through o: the slider moves along x.
    EXPECT_NEAR(p.vertices[std::size_t(polygonVertexIndex(p.vertices, m.pointIndex("B")))].tip.y(),
                0.0, 1e-12);
  }
}

}  // namespace
}  // namespace kinviz
