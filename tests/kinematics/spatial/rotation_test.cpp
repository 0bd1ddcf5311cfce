#include "kinematics/spatial/rotation.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>

#include "kinematics/spatial/so3.hpp"
#include "tests/eigen_near.hpp"

namespace kinviz {
namespace {

constexpr double kPi = std::numbers::pi;

Eigen::Vector3d randomVector(std::mt19937& rng, double scale = 1.0) {
  std::uniform_real_distribution<double> u(-scale, scale);
  return {u(rng), u(rng), u(rng)};
}

Eigen::Matrix3d randomRotation(std::mt19937& rng) {
  std::normal_distribution<double> n;
  Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
  return q.normalized().toRotationMatrix();
}

TEST(Rotation, HatIsTheCrossProductAndVeeInvertsIt) {
  std::mt19937 rng(1);
  for (int n = 0; n < 100; ++n) {
    const Eigen::Vector3d w = randomVector(rng, 3.0);
    const Eigen::Vector3d r = randomVector(rng, 3.0);
    EXPECT_EIGEN_NEAR(hat(w) * r, w.cross(r), 1e-14);
    EXPECT_EIGEN_NEAR(Eigen::Matrix3d(hat(w) + hat(w).transpose()), Eigen::Matrix3d::Zero(), 0.0);
    EXPECT_EIGEN_NEAR(vee(hat(w)), w, 0.0);
  }
  // The seeds' layout: hat(w) = [0 -wz wy; wz 0 -wx; -wy wx 0].
  Eigen::Matrix3d expected;
  expected << 0, -3, 2, 3, 0, -1, -2, 1, 0;
  EXPECT_EIGEN_NEAR(hat(Eigen::Vector3d(1, 2, 3)), expected, 0.0);
}

TEST(Rotation, VeeTakesTheSkewPart) {
  const Eigen::Matrix3d W = hat(Eigen::Vector3d(1, 2, 3)) + Eigen::Matrix3d::Constant(5.0);
  EXPECT_EIGEN_NEAR(vee(W), Eigen::Vector3d(1, 2, 3), 1e-15);
}

TEST(Rotation, ElementaryRotationsAreActive) {
  // Frame B turned by +90 deg about z: B's x axis points along I's y axis.
  EXPECT_EIGEN_NEAR(rotZ(kPi / 2) * Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), 1e-15);
  EXPECT_EIGEN_NEAR(rotX(kPi / 2) * Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(), 1e-15);
  EXPECT_EIGEN_NEAR(rotY(kPi / 2) * Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX(), 1e-15);
  const double a = 0.3;
  Eigen::Matrix3d Rz;
  Rz << std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1;
  EXPECT_EIGEN_NEAR(rotZ(a), Rz, 0.0);
  // The seeds' R_BI for a turn about z is [c s 0; -s c 0; 0 0 1].
  Eigen::Matrix3d R_BI;
  R_BI << std::cos(a), std::sin(a), 0, -std::sin(a), std::cos(a), 0, 0, 0, 1;
  EXPECT_EIGEN_NEAR(inverseRotation(rotZ(a)), R_BI, 0.0);
  for (Axis axis : {Axis::X, Axis::Y, Axis::Z}) {
    const Eigen::Matrix3d R = rotAbout(axis, a);
    EXPECT_TRUE(isRotationMatrix(R));
    EXPECT_EIGEN_NEAR(R * axisVector(axis), axisVector(axis), 1e-15);
    EXPECT_EIGEN_NEAR(R, expSO3(a * axisVector(axis)), 1e-15);
  }
  EXPECT_EIGEN_NEAR(rotAbout(Axis::X, a), rotX(a), 0.0);
  EXPECT_EIGEN_NEAR(rotAbout(Axis::Y, a), rotY(a), 0.0);
  EXPECT_EQ(axisLetter(Axis::Y), 'y');
  EXPECT_EQ(axisIndex(Axis::Z), 2);
}

TEST(Rotation, CompositionAndInversion) {
  std::mt19937 rng(2);
  for (int n = 0; n < 100; ++n) {
    const Eigen::Matrix3d R_BI = randomRotation(rng);
    const Eigen::Matrix3d R_CB = randomRotation(rng);
    const Eigen::Vector3d I_r = randomVector(rng);
    // C_r = R_CI I_r with R_CI = R_CB R_BI.
    const Eigen::Matrix3d R_CI = composeRotations(R_CB, R_BI);
    EXPECT_EIGEN_NEAR(R_CI * I_r, R_CB * (R_BI * I_r), 1e-14);
    EXPECT_TRUE(isRotationMatrix(R_CI));
    EXPECT_NEAR(R_CI.determinant(), 1.0, 1e-12);
    // I_r = R_IB B_r, B_r = R_BI I_r.
    const Eigen::Matrix3d R_IB = inverseRotation(R_BI);
    EXPECT_EIGEN_NEAR(R_IB * (R_BI * I_r), I_r, 1e-14);
    EXPECT_EIGEN_NEAR(R_IB, Eigen::Matrix3d(R_BI.inverse()), 1e-13);
  }
}

TEST(Rotation, RejectsMatricesThatAreNotRotations) {
  EXPECT_TRUE(isRotationMatrix(Eigen::Matrix3d::Identity()));
  EXPECT_FALSE(isRotationMatrix(-Eigen::Matrix3d::Identity()));  // det -1
  EXPECT_FALSE(isRotationMatrix(2.0 * Eigen::Matrix3d::Identity()));
  Eigen::Matrix3d nan = Eigen::Matrix3d::Identity();
  nan(1, 1) = std::nan("");
  EXPECT_FALSE(isRotationMatrix(nan));
  try {
    requireRotationMatrix(2.0 * Eigen::Matrix3d::Identity(), "scene.yaml:3:4");
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("scene.yaml:3:4"), std::string::npos) << what;
    EXPECT_NE(what.find("expected a rotation matrix"), std::string::npos) << what;
  }
  EXPECT_NO_THROW(requireRotationMatrix(rotX(1.0), "here"));
  EXPECT_THROW(nearestRotation(nan), std::invalid_argument);
}

TEST(Rotation, NearestRotationProjects) {
  std::mt19937 rng(3);
  for (int n = 0; n < 50; ++n) {
    const Eigen::Matrix3d R = randomRotation(rng);
    const Eigen::Matrix3d noisy = R + 1e-4 * Eigen::Matrix3d::Random();
    const Eigen::Matrix3d P = nearestRotation(noisy);
    EXPECT_TRUE(isRotationMatrix(P, 1e-12));
    EXPECT_EIGEN_NEAR(P, R, 1e-3);
    EXPECT_EIGEN_NEAR(nearestRotation(R), R, 1e-12);
  }
  EXPECT_TRUE(isRotationMatrix(nearestRotation(-Eigen::Matrix3d::Identity()), 1e-12));
}

TEST(Rotation, SeedAngularVelocityAboutZ) {
  // R_IB = Rz(phi): I_omega_IB = (0, 0, phidot) and hat = [0 -1 0; 1 0 0; 0 0 0] phidot.
  const double phi = 0.7;
  const double phidot = 1.3;
  const Eigen::Matrix3d R = rotZ(phi);
  Eigen::Matrix3d Rdot;
  Rdot << -std::sin(phi), -std::cos(phi), 0, std::cos(phi), -std::sin(phi), 0, 0, 0, 0;
  Rdot *= phidot;
  Eigen::Matrix3d expectedHat;
  expectedHat << 0, -1, 0, 1, 0, 0, 0, 0, 0;
  EXPECT_EIGEN_NEAR(Eigen::Matrix3d(Rdot * R.transpose()), Eigen::Matrix3d(expectedHat * phidot),
                    1e-15);
  EXPECT_EIGEN_NEAR(inertialAngularVelocity(R, Rdot), Eigen::Vector3d(0, 0, phidot), 1e-15);
  EXPECT_EIGEN_NEAR(bodyAngularVelocity(R, Rdot), Eigen::Vector3d(0, 0, phidot), 1e-15);
  EXPECT_EIGEN_NEAR(rotationRateFromInertial(R, Eigen::Vector3d(0, 0, phidot)), Rdot, 1e-15);
}

// R_IB(t) = exp(hat(t I_w)) R_0 has hat(I_omega_IB) = dR/dt R^T = hat(I_w) for all t.
TEST(Rotation, AngularVelocityMatchesFiniteDifferences) {
  std::mt19937 rng(4);
  const double h = 1e-5;
  for (int n = 0; n < 100; ++n) {
    const Eigen::Matrix3d R0 = randomRotation(rng);
    const Eigen::Vector3d I_w = randomVector(rng, 2.0);
    const double t = 0.4;
    auto R_IB = [&](double s) { return Eigen::Matrix3d(expSO3(s * I_w) * R0); };
    const Eigen::Matrix3d R = R_IB(t);
    const Eigen::Matrix3d RdotFd = (R_IB(t + h) - R_IB(t - h)) / (2 * h);
    EXPECT_EIGEN_NEAR(inertialAngularVelocity(R, RdotFd), I_w, 1e-8);
    // Body form: B_omega = R_IB^T I_omega, hat(B_omega) = R^T dR/dt.
    const Eigen::Vector3d B_w = R.transpose() * I_w;
    EXPECT_EIGEN_NEAR(bodyAngularVelocity(R, RdotFd), B_w, 1e-8);
    EXPECT_EIGEN_NEAR(rotationRateFromInertial(R, I_w), RdotFd, 1e-8);
    EXPECT_EIGEN_NEAR(rotationRateFromBody(R, B_w), RdotFd, 1e-8);
    // I_omega_IB = R_IB B_omega_IB.
    EXPECT_EIGEN_NEAR(Eigen::Vector3d(R * B_w), I_w, 1e-14);
  }
}

// I_omega_IC = I_omega_IB + I_omega_BC, checked on R_IC = R_IB R_BC by finite differences.
TEST(Rotation, ConsecutiveAngularVelocitiesAdd) {
  std::mt19937 rng(5);
  const double h = 1e-5;
  for (int n = 0; n < 50; ++n) {
    const Eigen::Matrix3d A0 = randomRotation(rng);
    const Eigen::Matrix3d C0 = randomRotation(rng);
    const Eigen::Vector3d wa = randomVector(rng, 2.0);
    const Eigen::Vector3d wc = randomVector(rng, 2.0);
    auto R_IB = [&](double s) { return Eigen::Matrix3d(expSO3(s * wa) * A0); };
    auto R_BC = [&](double s) { return Eigen::Matrix3d(C0 * expSO3(s * wc)); };
    auto R_IC = [&](double s) { return Eigen::Matrix3d(R_IB(s) * R_BC(s)); };
    const double t = -0.3;
    auto fd = [&](auto f) { return Eigen::Matrix3d((f(t + h) - f(t - h)) / (2 * h)); };
    const Eigen::Vector3d I_omega_IB = inertialAngularVelocity(R_IB(t), fd(R_IB));
    const Eigen::Vector3d B_omega_BC = inertialAngularVelocity(R_BC(t), fd(R_BC));
    const Eigen::Vector3d I_omega_IC = inertialAngularVelocity(R_IC(t), fd(R_IC));
    const Eigen::Vector3d I_omega_BC = R_IB(t) * B_omega_BC;
    EXPECT_EIGEN_NEAR(composeAngularVelocities(I_omega_IB, I_omega_BC), I_omega_IC, 1e-8);
    EXPECT_EIGEN_NEAR(composeAngularVelocities(I_omega_IB, R_IB(t), B_omega_BC), I_omega_IC, 1e-8);
  }
}

}  // namespace
}  // namespace kinviz
