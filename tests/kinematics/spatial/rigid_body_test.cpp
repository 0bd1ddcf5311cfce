#include "kinematics/spatial/rigid_body.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "kinematics/motion/jet.hpp"
#include "kinematics/spatial/rotation.hpp"
#include "kinematics/spatial/so3.hpp"
#include "tests/eigen_near.hpp"

namespace kinviz {
namespace {

// Exact time derivatives by forward-mode AD (value, first, second derivative).
Jet jsin(Jet a) {
  return chain(a, std::sin(a.v), std::cos(a.v), -std::sin(a.v));
}
Jet jcos(Jet a) {
  return chain(a, std::cos(a.v), -std::sin(a.v), -std::cos(a.v));
}

// The seeds' first example: B_r_OP = (0, -l, 0) in a frame B turning about z by phi(t).
TEST(RigidBody, SeedPointInRotatingFrameByBothApproaches) {
  const double l = 0.8;
  for (double phi : {0.0, 0.3, 1.9, -2.5}) {
    for (double phidot : {0.0, 1.0, -2.7}) {
      const Eigen::Vector3d B_r_OP(0.0, -l, 0.0);
      const Eigen::Matrix3d R_IB = rotZ(phi);
      const Eigen::Vector3d B_omega_IB(0.0, 0.0, phidot);
      const Eigen::Vector3d expected(l * phidot, 0.0, 0.0);
      // 1st approach: I_r_OP = R_IB B_r_OP = (l sin phi, -l cos phi, 0); differentiate in I,
      // d(I_r_OP)/dt = (l cos(phi) phidot, l sin(phi) phidot, 0), then rotate into B.
      const Eigen::Vector3d I_v_P = rotationRateFromBody(R_IB, B_omega_IB) * B_r_OP;
      EXPECT_EIGEN_NEAR(
          I_v_P, Eigen::Vector3d(l * std::cos(phi) * phidot, l * std::sin(phi) * phidot, 0), 1e-15);
      const Eigen::Vector3d B_v_P_first = inverseRotation(R_IB) * I_v_P;
      EXPECT_EIGEN_NEAR(B_v_P_first, expected, 1e-15);
      // 2nd approach: B_v_P = d(B_r_OP)/dt + B_omega_IB x B_r_OP with d(B_r_OP)/dt = 0.
      const Eigen::Vector3d B_v_P_second =
          movingFrameDerivative(B_r_OP, Eigen::Vector3d::Zero(), B_omega_IB);
      EXPECT_EIGEN_NEAR(B_v_P_second, expected, 1e-15);
      EXPECT_EIGEN_NEAR(B_v_P_first, B_v_P_second, 1e-15);
    }
  }
}

// One link: r_OP = a1 (c1, s1, 0), v_P = (-a1 s1 th1', a1 c1 th1', 0).
TEST(RigidBody, SeedOneLinkManipulator) {
  const double a1 = 1.5;
  for (double th : {0.0, 0.6, 2.0, -1.2}) {
    for (double thd : {0.5, -1.7}) {
      const Jet q{th, thd, 0.0};
      const Eigen::Vector3d v_direct((a1 * jcos(q)).d, (a1 * jsin(q)).d, 0.0);
      const Eigen::Vector3d v_seed(-a1 * std::sin(th) * thd, a1 * std::cos(th) * thd, 0.0);
      EXPECT_EIGEN_NEAR(v_direct, v_seed, 1e-15);
      const Eigen::Vector3d r_OP(a1 * std::cos(th), a1 * std::sin(th), 0.0);
      EXPECT_EIGEN_NEAR(pointVelocity(Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, thd), r_OP),
                        v_seed, 1e-15);
    }
  }
}

// Two links: direct differentiation of r_OQ = (a1 c1 + a2 c12, a1 s1 + a2 s12) against
// v_P = v_O + omega_01 x r_OP, v_Q = v_P + omega_02 x r_PQ; the same for accelerations.
TEST(RigidBody, SeedTwoLinkManipulatorTipVelocityAndAcceleration) {
  const double a1 = 1.0;
  const double a2 = 0.7;
  std::mt19937 rng(51);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int n = 0; n < 50; ++n) {
    const Jet q1{u(rng), u(rng), u(rng)};
    const Jet q2{u(rng), u(rng), u(rng)};
    const Jet q12 = q1 + q2;
    const Jet x = a1 * jcos(q1) + a2 * jcos(q12);
    const Jet y = a1 * jsin(q1) + a2 * jsin(q12);
    const Eigen::Vector3d v_direct(x.d, y.d, 0.0);
    const Eigen::Vector3d a_direct(x.dd, y.dd, 0.0);
    // The seeds' closed form.
    const double s1 = std::sin(q1.v);
    const double c1 = std::cos(q1.v);
    const double s12 = std::sin(q12.v);
    const double c12 = std::cos(q12.v);
    const Eigen::Vector3d v_seed(-a1 * s1 * q1.d - a2 * s12 * (q1.d + q2.d),
                                 a1 * c1 * q1.d + a2 * c12 * (q1.d + q2.d), 0.0);
    EXPECT_EIGEN_NEAR(v_direct, v_seed, 1e-13);
    // Chained over the links.
    const Eigen::Vector3d r_OP(a1 * c1, a1 * s1, 0.0);
    const Eigen::Vector3d r_PQ(a2 * c12, a2 * s12, 0.0);
    const Eigen::Vector3d omega1(0, 0, q1.d);
    const Eigen::Vector3d omega2(0, 0, q12.d);
    const Eigen::Vector3d alpha1(0, 0, q1.dd);
    const Eigen::Vector3d alpha2(0, 0, q12.dd);
    const Eigen::Vector3d v_P = pointVelocity(Eigen::Vector3d::Zero(), omega1, r_OP);
    const Eigen::Vector3d v_Q = pointVelocity(v_P, omega2, r_PQ);
    EXPECT_EIGEN_NEAR(v_Q, v_direct, 1e-13);
    const Eigen::Vector3d a_P = pointAcceleration(Eigen::Vector3d::Zero(), omega1, alpha1, r_OP);
    const Eigen::Vector3d a_Q = pointAcceleration(a_P, omega2, alpha2, r_PQ);
    EXPECT_EIGEN_NEAR(a_Q, a_direct, 1e-12);
  }
}

// A 3D body: I_r_OQ(t) = I_r_OB(t) + R_IB(t) B_r_BQ for a fixed body point Q, differentiated
// numerically, against v_Q = v_B + omega x r_BQ and a_Q = a_B + alpha x r + omega x (omega x r).
TEST(RigidBody, PointVelocityAndAccelerationMatchFiniteDifferences) {
  std::mt19937 rng(52);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto vec = [&] { return Eigen::Vector3d(u(rng), u(rng), u(rng)); };
  const double h = 1e-4;
  for (int n = 0; n < 50; ++n) {
    const Eigen::Vector3d p0 = vec(), p1 = vec(), p2 = vec();
    const Eigen::Vector3d w0 = vec(), w1 = vec();
    const Eigen::Vector3d B_r_BQ = vec();
    const Eigen::Matrix3d R0 = expSO3(3.0 * vec());
    // R_IB(t) = exp(hat(t w0 + t^2/2 w1)) R0; the angular velocity is not constant.
    auto R_IB = [&](double t) { return Eigen::Matrix3d(expSO3(t * w0 + 0.5 * t * t * w1) * R0); };
    auto r_OB = [&](double t) { return Eigen::Vector3d(p0 + t * p1 + 0.5 * t * t * p2); };
    auto r_OQ = [&](double t) { return Eigen::Vector3d(r_OB(t) + R_IB(t) * B_r_BQ); };
    auto omega = [&](double t) {
      return inertialAngularVelocity(R_IB(t), (R_IB(t + h) - R_IB(t - h)) / (2 * h));
    };
    const double t = 0.3;
    const Eigen::Vector3d v_fd = (r_OQ(t + h) - r_OQ(t - h)) / (2 * h);
    const Eigen::Vector3d a_fd = (r_OQ(t + h) - 2 * r_OQ(t) + r_OQ(t - h)) / (h * h);
    const Eigen::Vector3d w = omega(t);
    const Eigen::Vector3d alpha = (omega(t + h) - omega(t - h)) / (2 * h);
    const Eigen::Vector3d I_r_BQ = R_IB(t) * B_r_BQ;
    EXPECT_EIGEN_NEAR(pointVelocity(p1 + t * p2, w, I_r_BQ), v_fd, 1e-7);
    EXPECT_EIGEN_NEAR(pointAcceleration(p2, w, alpha, I_r_BQ), a_fd, 1e-5);
  }
}

// A point P moving in a moving frame B: I_r_OP = I_r_OB + R_IB B_r_BP(t).
TEST(RigidBody, MovingPointAndMovingFrameDerivative) {
  std::mt19937 rng(53);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto vec = [&] { return Eigen::Vector3d(u(rng), u(rng), u(rng)); };
  const double h = 1e-4;
  for (int n = 0; n < 50; ++n) {
    const Eigen::Vector3d p0 = vec(), p1 = vec(), p2 = vec();
    const Eigen::Vector3d q0 = vec(), q1 = vec(), q2 = vec();
    const Eigen::Vector3d w0 = vec(), w1 = vec();
    const Eigen::Matrix3d R0 = expSO3(3.0 * vec());
    auto R_IB = [&](double t) { return Eigen::Matrix3d(expSO3(t * w0 + 0.5 * t * t * w1) * R0); };
    auto r_OB = [&](double t) { return Eigen::Vector3d(p0 + t * p1 + 0.5 * t * t * p2); };
    auto B_r_BP = [&](double t) { return Eigen::Vector3d(q0 + t * q1 + 0.5 * t * t * q2); };
    auto r_OP = [&](double t) { return Eigen::Vector3d(r_OB(t) + R_IB(t) * B_r_BP(t)); };
    auto omega = [&](double t) {
      return inertialAngularVelocity(R_IB(t), (R_IB(t + h) - R_IB(t - h)) / (2 * h));
    };
    const double t = -0.2;
    const Eigen::Matrix3d R = R_IB(t);
    const Eigen::Vector3d w = omega(t);
    const Eigen::Vector3d alpha = (omega(t + h) - omega(t - h)) / (2 * h);
    const Eigen::Vector3d v_rel = R * (q1 + t * q2);
    const Eigen::Vector3d a_rel = R * q2;
    const Eigen::Vector3d v_fd = (r_OP(t + h) - r_OP(t - h)) / (2 * h);
    const Eigen::Vector3d a_fd = (r_OP(t + h) - 2 * r_OP(t) + r_OP(t - h)) / (h * h);
    EXPECT_EIGEN_NEAR(movingPointVelocity(p1 + t * p2, w, R * B_r_BP(t), v_rel), v_fd, 1e-7);
    EXPECT_EIGEN_NEAR(movingPointAcceleration(p2, w, alpha, R * B_r_BP(t), v_rel, a_rel), a_fd,
                      1e-5);
    // B(dr/dt) = d(B_r)/dt + B_omega_IB x B_r for r = r_BP: the inertial derivative of R B_r.
    const Eigen::Vector3d I_r_dot =
        (R_IB(t + h) * B_r_BP(t + h) - R_IB(t - h) * B_r_BP(t - h)) / (2 * h);
    EXPECT_EIGEN_NEAR(movingFrameDerivative(B_r_BP(t), q1 + t * q2, R.transpose() * w),
                      Eigen::Vector3d(R.transpose() * I_r_dot), 1e-7);
  }
}

}  // namespace
}  // namespace kinviz
