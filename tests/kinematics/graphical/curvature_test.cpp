// The curvature of the four-bar coupler's motion against the kinematics: the acceleration pole
// has zero acceleration; points of the inflection circle have zero normal acceleration, points of
// the second Bresse circle zero tangential acceleration; the Euler-Savary centre of curvature of
// the coupler point K's path lies at |v|^3 / |v x a| from K, along the normal towards which a
// turns.
#include "kinematics/graphical/curvature.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "kinematics/multibody/evaluate.hpp"
#include "kinematics/multibody/forward_kinematics.hpp"
#include "tests/eigen_near.hpp"
#include "tests/kinematics/graphical/graphical_scenes.hpp"

namespace kinviz {
namespace {

using test_support::loadExample;

Eigen::Vector3d planar(const Eigen::Vector3d& v) {
  return {v.x(), v.y(), 0.0};
}

TEST(Curvature, FourBarCouplerPolesCirclesAndCentresOfCurvature) {
  const Scene s = loadExample("four_bar");
  const Model& m = s.model;
  Data d(m);
  const int coupler = m.frameIndex("coupler");
  const std::vector<int> points{m.pointIndex("K"), m.pointIndex("B"), m.pointIndex("C")};
  for (double t = 0.0; t < 5.2; t += 0.29) {
    evaluate(m, d, t);
    const BodyCurvature c = bodyCurvature(m, d, coupler, points);
    ASSERT_TRUE(c.turning);
    const NodeState B = frameState(m, d, coupler);
    const auto state = [&](const Eigen::Vector3d& I_r) {
      return pointState(m, d, coupler, B.R_IN.transpose() * (I_r - B.I_r_ON));
    };
    const double scale = 1.0 + c.I_a_P.norm();
    // The body's point at the instantaneous centre is at rest.
    EXPECT_EIGEN_NEAR(planar(state(c.I_r_OP).I_v_P), Eigen::Vector3d::Zero(), 1e-12);
    ASSERT_TRUE(c.has_acceleration_pole);
    EXPECT_EIGEN_NEAR(planar(state(c.I_r_OQ).I_a_P), Eigen::Vector3d::Zero(), 1e-12 * scale);
    // Points around both circles.
    for (int k = 0; k < 12; ++k) {
      const double phi = 2.0 * M_PI * k / 12.0;
      const Eigen::Vector3d e(std::cos(phi), std::sin(phi), 0.0);
      const PointState q = state(c.inflection_centre + 0.5 * c.inflection_diameter * e);
      const Eigen::Vector3d v = planar(q.I_v_P), a = planar(q.I_a_P);
      EXPECT_NEAR(v.cross(a).z(), 0.0, 1e-12 * scale * (1.0 + v.norm())) << t << " " << k;
      if (c.has_bresse) {
        const PointState b = state(c.bresse_centre + 0.5 * c.bresse_diameter * e);
        EXPECT_NEAR(planar(b.I_v_P).dot(planar(b.I_a_P)), 0.0,
                    1e-12 * scale * (1.0 + b.I_v_P.norm()) * (1.0 + c.bresse_diameter));
      }
    }
    // The acceleration pole is the circles' second meeting point.
    EXPECT_NEAR((c.I_r_OQ - c.inflection_centre).norm(), 0.5 * c.inflection_diameter,
                1e-9 * (1.0 + c.inflection_diameter));
    // Euler-Savary against |v|^3 / |v x a|.
    ASSERT_EQ(c.points.size(), 3u);
    for (const PathCurvature& pc : c.points) {
      ASSERT_FALSE(pc.straight || pc.at_pole);
      const PointState p = pointState(m, d, pc.point);
      const Eigen::Vector3d v = planar(p.I_v_P), a = planar(p.I_a_P);
      const double rho = std::pow(v.norm(), 3) / std::abs(v.cross(a).z());
      // Euler-Savary loses digits as (rho / PA)^2 for a point near the pole P (C at t = 0:
      // 0.011 from P, its path's radius 0.8).
      const double PA = (planar(p.I_r_OP) - c.I_r_OP).norm();
      const double tol = 1e-9 * (1.0 + rho) * std::max(1.0, rho * rho / (PA * PA));
      EXPECT_NEAR(pc.radius, rho, tol) << t << " " << m.points[pc.point].name;
      const Eigen::Vector3d a_n = a - a.dot(v) / v.squaredNorm() * v;
      EXPECT_EIGEN_NEAR(pc.I_r_OC, planar(p.I_r_OP) + v.squaredNorm() / a_n.squaredNorm() * a_n,
                        tol);
    }
    // B moves on a circle about A (the crank's pivot), C about D (the rocker's).
    EXPECT_EIGEN_NEAR(c.points[1].I_r_OC, Eigen::Vector3d(0, 0, 0), 1e-9);
    if ((planar(pointState(m, d, points[2]).I_r_OP) - c.I_r_OP).norm() > 0.1) {
      EXPECT_EIGEN_NEAR(c.points[2].I_r_OC, Eigen::Vector3d(1, 0, 0), 1e-9);
    }
  }
}

TEST(Curvature, TranslationHasNone) {
  const Scene s = loadExample("slider_crank");
  Data d(s.model);
  evaluate(s.model, d, 0.4);
  EXPECT_FALSE(bodyCurvature(s.model, d, s.model.frameIndex("slider"), {}).turning);
}

}  // namespace
}  // namespace kinviz
