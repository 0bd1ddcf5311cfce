#include "kinematics/twist.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <stdexcept>

#include "kinematics/rigid_body.hpp"
#include "kinematics/rotation.hpp"
#include "kinematics/so3.hpp"
#include "kinematics/transform.hpp"
#include "tests/eigen_near.hpp"

namespace kinviz {
namespace {

Eigen::Vector3d randomVector(std::mt19937& rng, double scale = 1.0) {
  std::uniform_real_distribution<double> u(-scale, scale);
  return {u(rng), u(rng), u(rng)};
}

TEST(Twist, AccessorsNameTheParts) {
  const Twist t(Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(4, 5, 6), Eigen::Vector3d(7, 8, 9), "I",
                "P");
  EXPECT_EIGEN_NEAR(t.angular(), Eigen::Vector3d(1, 2, 3), 0.0);
  EXPECT_EIGEN_NEAR(t.linear(), Eigen::Vector3d(4, 5, 6), 0.0);
  EXPECT_EIGEN_NEAR(t.referencePoint(), Eigen::Vector3d(7, 8, 9), 0.0);
  EXPECT_EQ(t.frame(), "I");
  EXPECT_EQ(t.pointName(), "P");
  EXPECT_THROW(Twist(Eigen::Vector3d(std::nan(""), 0, 0), Eigen::Vector3d::Zero(),
                     Eigen::Vector3d::Zero(), "I"),
               std::invalid_argument);
}

// The sign of the shift: a body turning about z through O at 1 rad/s; the point (1, 0, 0)
// moves along +y, the point (0, 1, 0) along -x.
TEST(Twist, ShiftSign) {
  const Twist atO(Eigen::Vector3d(0, 0, 1), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), "I",
                  "O");
  const Twist atQ = atO.shiftedTo(Eigen::Vector3d(1, 0, 0), "Q");
  EXPECT_EIGEN_NEAR(atQ.linear(), Eigen::Vector3d(0, 1, 0), 0.0);
  EXPECT_EIGEN_NEAR(atQ.angular(), Eigen::Vector3d(0, 0, 1), 0.0);
  EXPECT_EQ(atQ.pointName(), "Q");
  EXPECT_EIGEN_NEAR(atO.velocityAt(Eigen::Vector3d(0, 1, 0)), Eigen::Vector3d(-1, 0, 0), 0.0);
  // And back from Q to O: the velocity of O is zero again.
  EXPECT_EIGEN_NEAR(atQ.shiftedTo(Eigen::Vector3d::Zero()).linear(), Eigen::Vector3d::Zero(),
                    1e-16);
}

// A body with pose T_IB(t) = T0 exp(t xi): the twist built at B's origin, shifted to a body
// point Q, gives Q's velocity from finite differences of I_r_OQ(t).
TEST(Twist, ShiftMatchesTheMotionOfBodyPoints) {
  std::mt19937 rng(61);
  const double h = 1e-5;
  for (int n = 0; n < 50; ++n) {
    const Transform T0(expSO3(randomVector(rng, 3.0)), randomVector(rng, 2.0));
    const Se3Tangent xi{randomVector(rng, 2.0), randomVector(rng, 2.0)};
    auto T = [&](double s) { return T0 * expSE3(Se3Tangent{s * xi.angular, s * xi.linear}); };
    const Eigen::Vector3d B_r_BQ = randomVector(rng, 2.0);
    const double t = 0.5;
    // T' = T hat(xi): I_omega_IB = R B_omega, v_B = R xi.linear.
    const Eigen::Matrix3d R = T(t).rotation();
    const Twist atB(R * xi.angular, R * xi.linear, T(t).translation(), "I", "B");
    const Eigen::Vector3d r_OQ = T(t).transformPoint(B_r_BQ);
    const Eigen::Vector3d v_fd =
        (T(t + h).transformPoint(B_r_BQ) - T(t - h).transformPoint(B_r_BQ)) / (2 * h);
    const Twist atQ = atB.shiftedTo(r_OQ, "Q");
    EXPECT_EIGEN_NEAR(atQ.linear(), v_fd, 1e-8);
    EXPECT_EIGEN_NEAR(atQ.linear(),
                      pointVelocity(atB.linear(), atB.angular(), r_OQ - atB.referencePoint()),
                      1e-14);
    // Shifting twice is shifting once.
    const Eigen::Vector3d r_OS = randomVector(rng, 3.0);
    EXPECT_EIGEN_NEAR(atB.shiftedTo(r_OS).linear(), atQ.shiftedTo(r_OS).linear(), 1e-13);
  }
}

TEST(Twist, ExpressedInRotatesEveryPart) {
  std::mt19937 rng(62);
  for (int n = 0; n < 50; ++n) {
    const Twist inI(randomVector(rng), randomVector(rng), randomVector(rng), "I", "P");
    const Eigen::Matrix3d R_BI = expSO3(randomVector(rng, 3.0));
    const Twist inB = inI.expressedIn(R_BI, "B");
    EXPECT_EQ(inB.frame(), "B");
    EXPECT_EQ(inB.pointName(), "P");
    EXPECT_EIGEN_NEAR(inB.angular(), Eigen::Vector3d(R_BI * inI.angular()), 0.0);
    EXPECT_EIGEN_NEAR(inB.linear(), Eigen::Vector3d(R_BI * inI.linear()), 0.0);
    // Velocities of points agree whichever frame the twist is expressed in.
    const Eigen::Vector3d I_r_OQ = randomVector(rng, 2.0);
    EXPECT_EIGEN_NEAR(inB.velocityAt(R_BI * I_r_OQ), Eigen::Vector3d(R_BI * inI.velocityAt(I_r_OQ)),
                      1e-14);
    // Back again.
    const Twist back = inB.expressedIn(R_BI.transpose(), "I");
    EXPECT_EIGEN_NEAR(back.linear(), inI.linear(), 1e-14);
    EXPECT_EIGEN_NEAR(back.referencePoint(), inI.referencePoint(), 1e-14);
    // With a frame origin offset too.
    const Transform T_BI(R_BI, randomVector(rng, 2.0));
    const Twist moved = inI.transformedBy(T_BI, "B");
    EXPECT_EIGEN_NEAR(moved.velocityAt(T_BI.transformPoint(I_r_OQ)),
                      T_BI.transformDirection(inI.velocityAt(I_r_OQ)), 1e-14);
  }
  const Twist t(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), "I");
  EXPECT_THROW(t.expressedIn(2.0 * Eigen::Matrix3d::Identity(), "B"), std::invalid_argument);
}

// The two-link manipulator by twists: link 1 turns about O, link 2 about P relative to link 1.
TEST(Twist, ComposeTwistsTwoLink) {
  const double a1 = 1.0, a2 = 0.7;
  const double th1 = 0.4, th2 = -1.1, th1d = 0.9, th2d = 1.6;
  const Eigen::Vector3d r_OP(a1 * std::cos(th1), a1 * std::sin(th1), 0.0);
  const Eigen::Vector3d r_OQ =
      r_OP + Eigen::Vector3d(a2 * std::cos(th1 + th2), a2 * std::sin(th1 + th2), 0.0);
  const Twist link1(Eigen::Vector3d(0, 0, th1d), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                    "E", "O");
  const Twist link2rel1(Eigen::Vector3d(0, 0, th2d), Eigen::Vector3d::Zero(), r_OP, "E", "P");
  const Twist link2 = composeTwists(link1, link2rel1);
  EXPECT_EIGEN_NEAR(link2.angular(), Eigen::Vector3d(0, 0, th1d + th2d), 0.0);
  const double s1 = std::sin(th1), c1 = std::cos(th1);
  const double s12 = std::sin(th1 + th2), c12 = std::cos(th1 + th2);
  const Eigen::Vector3d v_Q(-a1 * s1 * th1d - a2 * s12 * (th1d + th2d),
                            a1 * c1 * th1d + a2 * c12 * (th1d + th2d), 0.0);
  EXPECT_EIGEN_NEAR(link2.velocityAt(r_OQ), v_Q, 1e-15);
  EXPECT_THROW(composeTwists(link1, link2rel1.expressedIn(Eigen::Matrix3d::Identity(), "B")),
               std::invalid_argument);
}

// a_Q = a_P + alpha x r_PQ + omega x (omega x r_PQ), against finite differences of the point
// velocities of a body with pose T0 exp(t xi(t)).
TEST(SpatialAcceleration, ShiftMatchesFiniteDifferences) {
  std::mt19937 rng(63);
  const double h = 1e-4;
  for (int n = 0; n < 50; ++n) {
    const Eigen::Vector3d w0 = randomVector(rng), w1 = randomVector(rng);
    const Eigen::Vector3d p0 = randomVector(rng), p1 = randomVector(rng), p2 = randomVector(rng);
    const Eigen::Matrix3d R0 = expSO3(randomVector(rng, 3.0));
    auto R_IB = [&](double t) { return Eigen::Matrix3d(expSO3(t * w0 + 0.5 * t * t * w1) * R0); };
    auto r_OB = [&](double t) { return Eigen::Vector3d(p0 + t * p1 + 0.5 * t * t * p2); };
    const Eigen::Vector3d B_r_BQ = randomVector(rng, 2.0);
    auto r_OQ = [&](double t) { return Eigen::Vector3d(r_OB(t) + R_IB(t) * B_r_BQ); };
    auto omega = [&](double t) {
      return inertialAngularVelocity(R_IB(t), (R_IB(t + h) - R_IB(t - h)) / (2 * h));
    };
    const double t = 0.1;
    const Eigen::Vector3d w = omega(t);
    const Eigen::Vector3d alpha = (omega(t + h) - omega(t - h)) / (2 * h);
    const SpatialAcceleration atB(alpha, p2, r_OB(t), "I", "B");
    const Eigen::Vector3d a_fd = (r_OQ(t + h) - 2 * r_OQ(t) + r_OQ(t - h)) / (h * h);
    const SpatialAcceleration atQ = atB.shiftedTo(r_OQ(t), w, "Q");
    EXPECT_EIGEN_NEAR(atQ.linear(), a_fd, 1e-5);
    EXPECT_EIGEN_NEAR(atQ.angular(), alpha, 0.0);
    EXPECT_EQ(atQ.pointName(), "Q");
    EXPECT_EIGEN_NEAR(atB.accelerationAt(r_OQ(t), w), atQ.linear(), 0.0);
    // Re-expressed: same vectors in other coordinates.
    const Eigen::Matrix3d R_CI = expSO3(randomVector(rng, 3.0));
    const SpatialAcceleration inC = atB.expressedIn(R_CI, "C");
    EXPECT_EQ(inC.frame(), "C");
    EXPECT_EIGEN_NEAR(inC.accelerationAt(R_CI * r_OQ(t), R_CI * w),
                      Eigen::Vector3d(R_CI * atQ.linear()), 1e-13);
  }
  EXPECT_THROW(SpatialAcceleration(Eigen::Vector3d::Zero(), Eigen::Vector3d(0, INFINITY, 0),
                                   Eigen::Vector3d::Zero(), "I"),
               std::invalid_argument);
}

}  // namespace
}  // namespace kinviz
