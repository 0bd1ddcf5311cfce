#include "kinematics/spatial/transform.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>

#include "kinematics/spatial/rotation.hpp"
#include "kinematics/spatial/so3.hpp"
#include "tests/eigen_near.hpp"

namespace kinviz {
namespace {

constexpr double kPi = std::numbers::pi;

Eigen::Vector3d randomVector(std::mt19937& rng, double scale = 1.0) {
  std::uniform_real_distribution<double> u(-scale, scale);
  return {u(rng), u(rng), u(rng)};
}

Eigen::Vector3d randomUnit(std::mt19937& rng) {
  std::normal_distribution<double> n;
  return Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
}

Eigen::Matrix3d randomRotation(std::mt19937& rng) {
  std::normal_distribution<double> n;
  return Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
}

Transform randomTransform(std::mt19937& rng) {
  return Transform(randomRotation(rng), randomVector(rng, 5.0));
}

Eigen::Vector4d homogeneous(const Eigen::Vector3d& r) {
  return {r.x(), r.y(), r.z(), 1.0};
}

TEST(Transform, SeedFormulaAndHomogeneousForm) {
  std::mt19937 rng(41);
  for (int n = 0; n < 100; ++n) {
    const Eigen::Matrix3d R_IB = randomRotation(rng);
    const Eigen::Vector3d I_r_OB = randomVector(rng, 3.0);
    const Eigen::Vector3d B_r_BP = randomVector(rng, 3.0);
    const Transform T_IB(R_IB, I_r_OB);
    // I_r_OP = I_r_OB + R_IB B_r_BP, and (I_r_OP; 1) = [R_IB I_r_OB; 0 1] (B_r_BP; 1).
    const Eigen::Vector3d I_r_OP = I_r_OB + R_IB * B_r_BP;
    EXPECT_EIGEN_NEAR(T_IB.transformPoint(B_r_BP), I_r_OP, 1e-14);
    EXPECT_EIGEN_NEAR(Eigen::Vector4d(T_IB.matrix() * homogeneous(B_r_BP)), homogeneous(I_r_OP),
                      1e-14);
    // Directions do not feel the translation.
    EXPECT_EIGEN_NEAR(T_IB.transformDirection(B_r_BP), Eigen::Vector3d(R_IB * B_r_BP), 0.0);
  }
  Eigen::Matrix4d expected;
  expected << 0, -1, 0, 1,  //
      1, 0, 0, 2,           //
      0, 0, 1, 3,           //
      0, 0, 0, 1;
  EXPECT_EIGEN_NEAR(Transform(rotZ(kPi / 2), Eigen::Vector3d(1, 2, 3)).matrix(), expected, 1e-15);
  EXPECT_EIGEN_NEAR(Transform().matrix(), Eigen::Matrix4d::Identity(), 0.0);
  EXPECT_EIGEN_NEAR(
      Transform::fromTranslation(Eigen::Vector3d(1, 2, 3)).transformPoint(Eigen::Vector3d(1, 1, 1)),
      Eigen::Vector3d(2, 3, 4), 0.0);
  EXPECT_EIGEN_NEAR(Transform::fromRotation(rotX(0.3)).translation(), Eigen::Vector3d::Zero(), 0.0);
}

TEST(Transform, FromMatrixRoundTripsAndValidates) {
  std::mt19937 rng(42);
  const Transform T = randomTransform(rng);
  EXPECT_TRUE(Transform(T.matrix()).isApprox(T, 0.0));
  Eigen::Matrix4d bad = T.matrix();
  bad(3, 0) = 0.5;
  try {
    Transform t(bad);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("bottom row"), std::string::npos) << e.what();
  }
  Eigen::Matrix4d scaled = T.matrix();
  scaled.topLeftCorner<3, 3>() *= 2.0;
  try {
    Transform t(scaled);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("rotation part"), std::string::npos) << e.what();
  }
  EXPECT_THROW(Transform(Eigen::Matrix3d::Identity(), Eigen::Vector3d(std::nan(""), 0, 0)),
               std::invalid_argument);
}

TEST(Transform, CompositionAndInverse) {
  std::mt19937 rng(43);
  for (int n = 0; n < 100; ++n) {
    const Transform T_IB = randomTransform(rng);
    const Transform T_BC = randomTransform(rng);
    const Eigen::Vector3d C_r_CP = randomVector(rng, 2.0);
    // T_IC = T_IB T_BC acts like applying T_BC then T_IB, and like the 4x4 product.
    const Transform T_IC = T_IB * T_BC;
    EXPECT_EIGEN_NEAR(T_IC.transformPoint(C_r_CP), T_IB.transformPoint(T_BC.transformPoint(C_r_CP)),
                      1e-13);
    EXPECT_EIGEN_NEAR(T_IC.matrix(), Eigen::Matrix4d(T_IB.matrix() * T_BC.matrix()), 1e-13);
    EXPECT_TRUE(isRotationMatrix(T_IC.rotation(), 1e-12));
    // T_BI = T_IB^-1 = [R^T, -R^T r; 0 1].
    const Transform T_BI = T_IB.inverse();
    EXPECT_EIGEN_NEAR(T_BI.matrix(), Eigen::Matrix4d(T_IB.matrix().inverse()), 1e-13);
    EXPECT_TRUE((T_IB * T_BI).isApprox(Transform(), 1e-13));
    EXPECT_TRUE((T_BI * T_IB).isApprox(Transform(), 1e-13));
    EXPECT_EIGEN_NEAR(T_BI.transformPoint(T_IB.transformPoint(C_r_CP)), C_r_CP, 1e-13);
  }
}

// The angles swept for exp/log: zero, tiny, series thresholds, generic, near and at pi.
const double kAngles[] = {0.0,     1e-12, 1e-8, 1e-5, 9.9e-5, 1.01e-4,    9.9e-3,
                          1.01e-2, 0.5,   1.5,  2.5,  3.0,    kPi - 1e-4, kPi - 1e-9};

TEST(Se3, ExpMatchesTheMatrixExponential) {
  std::mt19937 rng(44);
  for (double t : kAngles) {
    for (int n = 0; n < 10; ++n) {
      const Se3Tangent xi{t * randomUnit(rng), randomVector(rng, 3.0)};
      const Eigen::Matrix4d reference = hatSE3(xi).exp();
      EXPECT_EIGEN_NEAR(expSE3(xi).matrix(), reference, 1e-13) << "t = " << t;
    }
  }
  // Pure translation and pure rotation.
  const Se3Tangent move{Eigen::Vector3d::Zero(), Eigen::Vector3d(1, 2, 3)};
  EXPECT_TRUE(expSE3(move).isApprox(Transform::fromTranslation(Eigen::Vector3d(1, 2, 3)), 0.0));
  const Se3Tangent turn{Eigen::Vector3d(0, 0, 0.4), Eigen::Vector3d::Zero()};
  EXPECT_TRUE(expSE3(turn).isApprox(Transform::fromRotation(rotZ(0.4)), 1e-15));
  // A screw about z: one full turn and advance 2 along the axis through the origin.
  const Se3Tangent screw{Eigen::Vector3d(0, 0, 2 * kPi), Eigen::Vector3d(0, 0, 2)};
  EXPECT_TRUE(expSE3(screw).isApprox(Transform::fromTranslation(Eigen::Vector3d(0, 0, 2)), 1e-14));
  EXPECT_THROW(expSE3(Se3Tangent{Eigen::Vector3d(std::nan(""), 0, 0), Eigen::Vector3d::Zero()}),
               std::invalid_argument);
}

TEST(Se3, LogInvertsExp) {
  std::mt19937 rng(45);
  for (double t : kAngles) {
    for (int n = 0; n < 20; ++n) {
      const Se3Tangent xi{t * randomUnit(rng), randomVector(rng, 3.0)};
      const Transform T = expSE3(xi);
      const Se3Tangent back = logSE3(T);
      ASSERT_TRUE(back.angular.allFinite() && back.linear.allFinite());
      EXPECT_TRUE(expSE3(back).isApprox(T, 1e-12)) << "t = " << t;
      if (t < 3.0) {
        EXPECT_EIGEN_NEAR(back.angular, xi.angular, 1e-12) << "t = " << t;
        EXPECT_EIGEN_NEAR(back.linear, xi.linear, 1e-12) << "t = " << t;
      }
    }
  }
}

TEST(Se3, ExpInvertsLogForRandomAndSingularTransforms) {
  std::mt19937 rng(46);
  for (int n = 0; n < 500; ++n) {
    const Transform T = randomTransform(rng);
    EXPECT_TRUE(expSE3(logSE3(T)).isApprox(T, 1e-12));
  }
  // Rotation by exactly pi, and no rotation at all.
  for (const Eigen::Vector3d& axis :
       {Eigen::Vector3d::UnitX().eval(), Eigen::Vector3d(1, -2, 2).normalized().eval()}) {
    const Transform T(2.0 * axis * axis.transpose() - Eigen::Matrix3d::Identity(),
                      Eigen::Vector3d(0.3, -1.0, 2.0));
    const Se3Tangent xi = logSE3(T);
    EXPECT_NEAR(xi.angular.norm(), kPi, 1e-15);
    EXPECT_TRUE(expSE3(xi).isApprox(T, 1e-13));
  }
  const Transform shift = Transform::fromTranslation(Eigen::Vector3d(4, 5, 6));
  const Se3Tangent xi = logSE3(shift);
  EXPECT_EIGEN_NEAR(xi.angular, Eigen::Vector3d::Zero(), 0.0);
  EXPECT_EIGEN_NEAR(xi.linear, Eigen::Vector3d(4, 5, 6), 0.0);
}

// T(t) = T0 exp(t xi) has dT/dt = T(t) hat(xi): R' = R hat(omega), p' = R v.
TEST(Se3, ExpDerivativeMatchesFiniteDifferences) {
  std::mt19937 rng(47);
  const double h = 1e-5;
  for (int n = 0; n < 50; ++n) {
    const Transform T0 = randomTransform(rng);
    const Se3Tangent xi{randomVector(rng, 2.0), randomVector(rng, 2.0)};
    const double t = 0.7;
    auto T = [&](double s) {
      return (T0 * expSE3(Se3Tangent{s * xi.angular, s * xi.linear})).matrix();
    };
    const Eigen::Matrix4d fd = (T(t + h) - T(t - h)) / (2 * h);
    EXPECT_EIGEN_NEAR(Eigen::Matrix4d(T(t) * hatSE3(xi)), fd, 1e-8);
  }
}

}  // namespace
}  // namespace kinviz
