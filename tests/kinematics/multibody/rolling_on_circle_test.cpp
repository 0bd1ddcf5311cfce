// A wheel rolling on a fixed circle: the rim point's epicycloid (outside) and hypocycloid
// (inside) in position, velocity and acceleration against their closed forms, the seed's
// rolling statements (the contact point has zero velocity and is the ICR, v_P = v_C + omega x
// r_CP), Cardano's straight line for r = R/2 inside, and the errors of impossible geometry.
#include "kinematics/multibody/rolling_on_circle.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "kinematics/algorithm/icr.hpp"
#include "kinematics/multibody/evaluate.hpp"
#include "kinematics/scene/scene.hpp"
#include "tests/eigen_near.hpp"

namespace kinviz {
namespace {

// phi(t) = 0.7 t + 0.3 t^2 - 0.2 sin(1.3 t): phi, phi', phi''.
constexpr const char* kMotion = "0.7*t + 0.3*t^2 - 0.2*sin(1.3*t)";
double phi(double t) {
  return 0.7 * t + 0.3 * t * t - 0.2 * std::sin(1.3 * t);
}
double phiDot(double t) {
  return 0.7 + 0.6 * t - 0.26 * std::cos(1.3 * t);
}
double phiDdot(double t) {
  return 0.6 + 0.338 * std::sin(1.3 * t);
}

// A wheel W of radius r on the circle of radius R centred at (cx, cy); its rim point P starts at
// the contact point (R, 0) from the centre, C is its centre.
Scene wheel(double R, double r, const std::string& side, double cx = 0.0, double cy = 0.0) {
  const double rim = side == "inside" ? r : -r;
  return parseScene(
      "name: x\n"
      "frames:\n"
      "  - name: W\n"
      "    position: [" +
          std::to_string(cx) + ", " + std::to_string(cy) +
          ", 0]\n"
          "    joint: {type: rolling_on_circle, radius: " +
          std::to_string(r) + ", circle_radius: " + std::to_string(R) + ", side: " + side +
          ", coordinate: phi, motion: \"" + kMotion +
          "\"}\n"
          "points:\n"
          "  - {name: P, frame: W, position: [" +
          std::to_string(rim) +
          ", 0, 0]}\n"
          "  - {name: C, frame: W}\n",
      "test.yaml");
}

const double kTimes[] = {0.0, 0.4, 1.3, 2.9, 7.5, -3.2};

TEST(RollingOnCircle, OutsideRimPointTracesTheEpicycloid) {
  // psi = r / (R + r) phi; x = (R + r) cos psi - r cos(k psi), y = (R + r) sin psi - r sin(k psi)
  // with k = (R + r) / r, and its velocity and acceleration by the chain rule.
  const double R = 1.5, r = 0.5, d = R + r, k = d / r;
  const Scene s = wheel(R, r, "outside");
  Data data(s.model);
  for (const double t : kTimes) {
    evaluate(s.model, data, t);
    const double psi = phi(t) / k, psid = phiDot(t) / k, psidd = phiDdot(t) / k;
    const Eigen::Vector3d x(d * std::cos(psi) - r * std::cos(k * psi),
                            d * std::sin(psi) - r * std::sin(k * psi), 0.0);
    const Eigen::Vector3d x1(-d * std::sin(psi) + d * std::sin(k * psi),
                             d * std::cos(psi) - d * std::cos(k * psi), 0.0);
    const Eigen::Vector3d x2(-d * std::cos(psi) + d * k * std::cos(k * psi),
                             -d * std::sin(psi) + d * k * std::sin(k * psi), 0.0);
    const PointState p = pointState(s.model, data, s.model.pointIndex("P"));
    EXPECT_EIGEN_NEAR(p.I_r_OP, x, 1e-12) << "t = " << t;
    EXPECT_EIGEN_NEAR(p.I_v_P, x1 * psid, 1e-12) << "t = " << t;
    EXPECT_EIGEN_NEAR(p.I_a_P, x2 * psid * psid + x1 * psidd, 1e-12) << "t = " << t;
    // The centre goes round the circle of radius R + r at d psi'.
    const PointState c = pointState(s.model, data, s.model.pointIndex("C"));
    EXPECT_NEAR(c.I_r_OP.norm(), d, 1e-12);
    EXPECT_NEAR(c.I_v_P.norm(), d * std::abs(psid), 1e-12);
  }
}

TEST(RollingOnCircle, InsideRimPointTracesTheHypocycloid) {
  // psi = -r / (R - r) phi; x = (R - r) cos psi + r cos(k psi), y = (R - r) sin psi - r sin(k psi)
  // with k = (R - r) / r.
  const double R = 1.6, r = 0.45, d = R - r, k = d / r;
  const Scene s = wheel(R, r, "inside");
  Data data(s.model);
  for (const double t : kTimes) {
    evaluate(s.model, data, t);
    const double psi = -phi(t) / k, psid = -phiDot(t) / k, psidd = -phiDdot(t) / k;
    const Eigen::Vector3d x(d * std::cos(psi) + r * std::cos(k * psi),
                            d * std::sin(psi) - r * std::sin(k * psi), 0.0);
    const Eigen::Vector3d x1(-d * std::sin(psi) - d * std::sin(k * psi),
                             d * std::cos(psi) - d * std::cos(k * psi), 0.0);
    const Eigen::Vector3d x2(-d * std::cos(psi) - d * k * std::cos(k * psi),
                             -d * std::sin(psi) + d * k * std::sin(k * psi), 0.0);
    const PointState p = pointState(s.model, data, s.model.pointIndex("P"));
    EXPECT_EIGEN_NEAR(p.I_r_OP, x, 1e-12) << "t = " << t;
    EXPECT_EIGEN_NEAR(p.I_v_P, x1 * psid, 1e-12) << "t = " << t;
    EXPECT_EIGEN_NEAR(p.I_a_P, x2 * psid * psid + x1 * psidd, 1e-12) << "t = " << t;
  }
}

TEST(RollingOnCircle, ContactPointHasZeroVelocityAndIsTheIcr) {
  // The seed: when rolling, the ICR coincides with the contact point. The contact point K is
  // at O + R e(psi); the wheel's material point there has v_K = v_C + omega x r_CK = 0, and its
  // acceleration points at the centre C with magnitude phi'^2 r R / (R +- r).
  for (const std::string side : {"outside", "inside"}) {
    const double R = 1.2, r = 0.35, cx = 0.4, cy = -0.7;
    const double d = side == "inside" ? R - r : R + r;
    const Scene s = wheel(R, r, side, cx, cy);
    const Eigen::Vector3d O(cx, cy, 0.0);
    Data data(s.model);
    for (const double t : kTimes) {
      evaluate(s.model, data, t);
      const int W = s.model.frameIndex("W");
      const NodeState w = frameState(s.model, data, W);
      const Eigen::Vector3d e = (w.I_r_ON - O).normalized();
      const Eigen::Vector3d K = O + R * e;
      EXPECT_NEAR((w.I_r_ON - O).norm(), d, 1e-12);
      EXPECT_EIGEN_NEAR(w.I_omega_IN, Eigen::Vector3d(0, 0, phiDot(t)), 1e-12);
      const PointState k = pointState(s.model, data, W, w.R_IN.transpose() * (K - w.I_r_ON));
      EXPECT_EIGEN_NEAR(k.I_v_P, Eigen::Vector3d::Zero(), 1e-12) << side << " t = " << t;
      EXPECT_EIGEN_NEAR(w.I_v_N + w.I_omega_IN.cross(K - w.I_r_ON), Eigen::Vector3d::Zero(), 1e-12);
      const Eigen::Vector3d towards_centre = (w.I_r_ON - K).normalized();
      EXPECT_EIGEN_NEAR(k.I_a_P, towards_centre * phiDot(t) * phiDot(t) * r * R / d, 1e-12)
          << side << " t = " << t;
      const Icr icr = planarIcr(w);
      ASSERT_FALSE(icr.at_infinity || icr.at_rest);
      EXPECT_EIGEN_NEAR(icr.I_r_OC, K, 1e-12) << side << " t = " << t;
    }
  }
}

TEST(RollingOnCircle, RollingDirectionAndSignsAsDocumented) {
  // phi' > 0 (anticlockwise spin): outside, the centre goes anticlockwise round O; inside,
  // clockwise. The coordinates NAME.carrier (psi) and NAME.spin (phi - psi) follow phi.
  const Scene out = parseScene(
      "frames:\n  - {name: W, joint: {type: rolling_on_circle, radius: 1, circle_radius: 3, "
      "motion: t}}\n",
      "test.yaml");
  const Scene in = parseScene(
      "frames:\n  - {name: W, joint: {type: rolling_on_circle, radius: 1, circle_radius: 3, "
      "side: inside, motion: t}}\n",
      "test.yaml");
  Data a(out.model), b(in.model);
  evaluate(out.model, a, 1.0);
  evaluate(in.model, b, 1.0);
  EXPECT_DOUBLE_EQ(a.q[out.model.coordinateIndex("W.carrier")].d, 0.25);
  EXPECT_DOUBLE_EQ(a.q[out.model.coordinateIndex("W.spin")].d, 0.75);
  EXPECT_DOUBLE_EQ(b.q[in.model.coordinateIndex("W.carrier")].d, -0.5);
  EXPECT_DOUBLE_EQ(b.q[in.model.coordinateIndex("W.spin")].d, 1.5);
  // At t = 0 the centre is on +x of O.
  evaluate(out.model, a, 0.0);
  evaluate(in.model, b, 0.0);
  EXPECT_EIGEN_NEAR(frameState(out.model, a, 1).I_r_ON, Eigen::Vector3d(4, 0, 0), 0.0);
  EXPECT_EIGEN_NEAR(frameState(in.model, b, 1).I_r_ON, Eigen::Vector3d(2, 0, 0), 0.0);
}

TEST(RollingOnCircle, HalfRadiusInsideTracesStraightLines) {
  // Cardano: a wheel of radius R/2 inside a ring of radius R; every rim point moves on a
  // diameter of the ring. The rim point starting at (R, 0) stays on the x axis, x = R cos psi;
  // the one a quarter turn on starts at (R/2, R/2) and stays on the line y = x.
  const double R = 2.0;
  const Scene s = parseScene(
      "frames:\n  - {name: W, joint: {type: rolling_on_circle, radius: 1, circle_radius: 2, "
      "side: inside, motion: \"2*t + 0.5*t^2\"}}\n"
      "points:\n  - {name: P, frame: W, position: [1, 0, 0]}\n"
      "  - {name: Q, frame: W, position: [0, 1, 0]}\n",
      "test.yaml");
  Data data(s.model);
  for (const double t : {0.0, 0.3, 1.1, 2.4, 5.0}) {
    evaluate(s.model, data, t);
    const double psi = -(2 * t + 0.5 * t * t), psid = -(2 + t), psidd = -1.0;
    const PointState p = pointState(s.model, data, s.model.pointIndex("P"));
    EXPECT_EIGEN_NEAR(p.I_r_OP, Eigen::Vector3d(R * std::cos(psi), 0, 0), 1e-12);
    EXPECT_EIGEN_NEAR(p.I_v_P, Eigen::Vector3d(-R * std::sin(psi) * psid, 0, 0), 1e-12);
    EXPECT_EIGEN_NEAR(
        p.I_a_P,
        Eigen::Vector3d(-R * std::cos(psi) * psid * psid - R * std::sin(psi) * psidd, 0, 0), 1e-12);
    const PointState q = pointState(s.model, data, s.model.pointIndex("Q"));
    EXPECT_NEAR(q.I_r_OP.x() - q.I_r_OP.y(), 0.0, 1e-12);
    EXPECT_NEAR(q.I_v_P.x() - q.I_v_P.y(), 0.0, 1e-12);
    EXPECT_NEAR(q.I_a_P.x() - q.I_a_P.y(), 0.0, 1e-12);
  }
}

void expectError(const std::string& joint, int column, const std::string& message) {
  try {
    parseScene("frames:\n  - name: W\n    joint: {type: rolling_on_circle, " + joint + "}\n",
               "bad.yaml");
    ADD_FAILURE() << "no SceneError for " << joint;
  } catch (const SceneError& e) {
    EXPECT_EQ(e.line(), 3) << e.what();
    EXPECT_EQ(e.column(), column) << e.what();
    EXPECT_NE(e.message().find(message), std::string::npos) << e.what();
  }
}

TEST(RollingOnCircle, ImpossibleGeometryIsASceneError) {
  expectError("radius: 2, circle_radius: 2, side: inside", 46,
              "radius 2 is not smaller than circle_radius 2: a wheel rolling inside a circle "
              "must be smaller than it");
  expectError("radius: 3, circle_radius: 2, side: inside", 46, "is not smaller than");
  expectError("radius: 0, circle_radius: 2", 46, "radius must be greater than 0");
  expectError("radius: 1, circle_radius: -2", 64, "circle_radius must be greater than 0");
  expectError("radius: 1, circle_radius: 2, side: left", 73,
              "side must be outside or inside (got 'left')");
  expectError("radius: 1", 12, "needs the key 'circle_radius'");
  expectError("radius: 1, circle_radius: 2, along: x", 67, "unknown key 'along'");
}

TEST(RollingOnCircle, GeometryScales) {
  const RollingOnCircle out{3.0, 1.0, RollingSide::Outside};
  const RollingOnCircle in{3.0, 1.0, RollingSide::Inside};
  EXPECT_EQ(out.centreDistance(), 4.0);
  EXPECT_EQ(in.centreDistance(), 2.0);
  // psi + (phi - psi) = phi.
  EXPECT_DOUBLE_EQ(out.carrierScale() + out.spinScale(), 1.0);
  EXPECT_DOUBLE_EQ(in.carrierScale() + in.spinScale(), 1.0);
  EXPECT_FALSE(out.problem());
  EXPECT_TRUE((RollingOnCircle{1.0, 1.0, RollingSide::Inside}.problem()));
  EXPECT_FALSE((RollingOnCircle{1.0, 1.0, RollingSide::Outside}.problem()));
  EXPECT_STREQ(rollingSideName(RollingSide::Inside), "inside");
}

}  // namespace
}  // namespace kinviz
