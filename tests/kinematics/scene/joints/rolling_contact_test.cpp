// The contact point of a rolling joint by name (`{name: K, contact: W}`): where the wheel touches
// its track, moving over the wheel, with the velocity and acceleration of the wheel's material
// point there. The seed's statements: it does not move (v_K = 0, the ICR), its acceleration is
// r omega^2 towards the centre on a line (rolling at a constant rate), v_P = v_K + omega x r_KP;
// on a circle its place traces the track. And what the scene says when a part of the joint is
// asked for by name.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "kinematics/multibody/evaluate.hpp"
#include "kinematics/multibody/forward_kinematics.hpp"
#include "kinematics/scene/scene.hpp"
#include "tests/eigen_near.hpp"
#include "tests/kinematics/scene/expect_build_error.hpp"

namespace kinviz {
namespace {

// phi(t) = 0.7 t + 0.3 t^2 - 0.2 sin(1.3 t) and phi'.
constexpr const char* kMotion = "0.7*t + 0.3*t^2 - 0.2*sin(1.3*t)";
double phiDot(double t) {
  return 0.7 + 0.6 * t - 0.26 * std::cos(1.3 * t);
}

const double kTimes[] = {0.0, 0.4, 1.3, 2.9, -3.2};

TEST(RollingContact, OnALineTheContactPointIsAtRestAndAcceleratesTowardsTheCentre) {
  const double r = 0.4;
  const Scene s = parseScene(
      "name: x\n"
      "frames:\n"
      "  - {name: W, joint: {type: rolling, radius: 0.4, coordinate: phi, motion: \"" +
          std::string(kMotion) +
          "\"}}\n"
          "points:\n"
          "  - {name: K, contact: W}\n"
          "  - {name: C, frame: W}\n"
          "  - {name: P, frame: W, position: [0.4, 0, 0]}\n",
      "test.yaml");
  const Model& m = s.model;
  const int K = m.pointIndex("K"), C = m.pointIndex("C"), P = m.pointIndex("P");
  EXPECT_EQ(m.points[std::size_t(K)].frame, m.frameIndex("W"));
  for (const double t : kTimes) {
    Data d(m);
    evaluate(m, d, t);
    const PointState k = pointState(m, d, K), c = pointState(m, d, C), p = pointState(m, d, P);
    // The contact is under the centre on the ground line y = 0, whichever way the wheel turned.
    EXPECT_NEAR(k.I_r_OP.x(), c.I_r_OP.x(), 1e-12) << t;
    EXPECT_NEAR(k.I_r_OP.y(), c.I_r_OP.y() - r, 1e-12) << t;
    EXPECT_EIGEN_NEAR(k.I_v_P, Eigen::Vector3d::Zero(), 1e-12);
    // a_K = a_C + alpha x r_CK + omega x (omega x r_CK): r omega^2 up towards the centre, and
    // the tangential parts cancel (a_C = -r alpha along x, alpha x r_CK = +r alpha along x).
    const double w = phiDot(t);
    EXPECT_EIGEN_NEAR(k.I_a_P, Eigen::Vector3d(0.0, r * w * w, 0.0), 1e-12);
    // v_P = v_K + omega x r_KP with v_K = 0: the rim point turns about the contact.
    const Eigen::Vector3d omega(0.0, 0.0, w);
    EXPECT_EIGEN_NEAR(p.I_v_P, omega.cross(p.I_r_OP - k.I_r_OP), 1e-12);
    // Seen from the wheel the contact moves round its rim: always at distance r from C.
    EXPECT_NEAR(pointInFrame(m, d, K).norm(), r, 1e-12) << t;
  }
}

TEST(RollingContact, OnACircleTheContactPointTracesTheTrackAndIsAtRest) {
  for (const std::string side : {"outside", "inside"}) {
    const double R = 1.2, r = 0.4;
    const Scene s = parseScene(
        "name: x\n"
        "frames:\n"
        "  - {name: W, position: [0.5, -0.25, 0], joint: {type: rolling_on_circle, radius: 0.4, "
        "circle_radius: 1.2, side: " +
            side + ", coordinate: phi, motion: \"" + kMotion +
            "\"}}\n"
            "points:\n"
            "  - {name: K, contact: W}\n"
            "  - {name: C, frame: W}\n",
        "test.yaml");
    const Model& m = s.model;
    const int K = m.pointIndex("K"), C = m.pointIndex("C");
    for (const double t : kTimes) {
      Data d(m);
      evaluate(m, d, t);
      const PointState k = pointState(m, d, K), c = pointState(m, d, C);
      const Eigen::Vector3d O(0.5, -0.25, 0.0);
      EXPECT_NEAR((k.I_r_OP - O).norm(), R, 1e-12) << side << " " << t;
      EXPECT_NEAR((k.I_r_OP - c.I_r_OP).norm(), r, 1e-12) << side << " " << t;
      EXPECT_EIGEN_NEAR(k.I_v_P, Eigen::Vector3d::Zero(), 1e-12);
      // The contact, the centre and the track's centre on one line.
      EXPECT_NEAR((k.I_r_OP - O).cross(c.I_r_OP - O).norm(), 0.0, 1e-12) << side << " " << t;
    }
  }
}

TEST(RollingContact, ThePartsOfARollingJointAskedForByNameSayWhatToWrite) {
  const std::string head =
      "name: x\n"
      "frames:\n"
      "  - {name: W, joint: {type: rolling_on_circle, radius: 0.4, circle_radius: 1.2}}\n"
      "  - {name: B, joint: {type: revolute}}\n";
  expectBuildError(head + "points:\n  - {name: K, frame: W.carrier, position: [1.2, 0, 0]}\n", 6,
                   22,
                   "it is a part inside the rolling joint of 'W'; its contact point is a "
                   "point of its own, expected {name: K, contact: W} in points");
  expectBuildError(head + "points:\n  - {name: P, frame: W}\nshow: {velocity: [W.contact]}\n", 7,
                   19, "expected {name: K, contact: W} in points");
  expectBuildError(head + "points:\n  - {name: K, contact: B}\n", 6, 24,
                   "point 'K' contact: frame 'B' does not roll; expected a frame with a rolling "
                   "or rolling_on_circle joint (W)");
  expectBuildError(head + "points:\n  - {name: K, frame: W, contact: W}\n", 6, 34,
                   "expected contact without frame and position");
  expectBuildError(head + "  - {name: F, joint: {type: revolute, motion: {follow: W.carrier}}}\n",
                   5, 56,
                   "follow 'W.carrier': it follows 'W.angle' itself (W.carrier = 0.25 * W.angle)");
}

}  // namespace
}  // namespace kinviz
