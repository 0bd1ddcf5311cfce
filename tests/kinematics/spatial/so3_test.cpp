#include "kinematics/spatial/so3.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

#include "kinematics/spatial/rotation.hpp"
#include "tests/eigen_near.hpp"

namespace kinviz {
namespace {

constexpr double kPi = std::numbers::pi;

Eigen::Vector3d randomUnit(std::mt19937& rng) {
  std::normal_distribution<double> n;
  return Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
}

Eigen::Matrix3d randomRotation(std::mt19937& rng) {
  std::normal_distribution<double> n;
  return Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
}

// Independent reference: R = cos t I + sin t hat(n) + (1 - cos t) n n^T via Eigen's AngleAxisd.
Eigen::Matrix3d reference(const Eigen::Vector3d& phi) {
  const double t = phi.norm();
  if (t == 0.0) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(t, phi / t).toRotationMatrix();
}

// The angles the tests sweep: zero, tiny, around the series thresholds, generic, near and at pi.
const double kAngles[] = {0.0,  1e-300, 1e-12,      1e-8,       1e-5,        9.9e-5, 1.01e-4,
                          1e-3, 9.9e-3, 1.01e-2,    0.1,        1.0,         2.0,    2.0943951,
                          2.5,  3.0,    kPi - 1e-4, kPi - 1e-8, kPi - 1e-12, kPi};

TEST(So3, ExpMatchesRodriguesAndIsARotation) {
  std::mt19937 rng(31);
  for (double t : kAngles) {
    for (int n = 0; n < 20; ++n) {
      const Eigen::Vector3d phi = t * randomUnit(rng);
      const Eigen::Matrix3d R = expSO3(phi);
      EXPECT_EIGEN_NEAR(R, reference(phi), 1e-15) << "t = " << t;
      EXPECT_TRUE(isRotationMatrix(R, 1e-14));
      EXPECT_NEAR(R.determinant(), 1.0, 1e-14);
    }
  }
  EXPECT_EIGEN_NEAR(expSO3(Eigen::Vector3d::Zero()), Eigen::Matrix3d::Identity(), 0.0);
  EXPECT_EIGEN_NEAR(expSO3(Eigen::Vector3d(0, 0, kPi / 2)), rotZ(kPi / 2), 1e-15);
  EXPECT_EIGEN_NEAR(expSO3(Eigen::Vector3d(0, 0, 7.0)), rotZ(7.0), 1e-14);
}

TEST(So3, LogInvertsExp) {
  std::mt19937 rng(32);
  for (double t : kAngles) {
    for (int n = 0; n < 50; ++n) {
      const Eigen::Vector3d phi = t * randomUnit(rng);
      const Eigen::Matrix3d R = expSO3(phi);
      const Eigen::Vector3d back = logSO3(R);
      ASSERT_TRUE(back.allFinite());
      EXPECT_EIGEN_NEAR(expSO3(back), R, 1e-14) << "t = " << t;
      if (t < kPi - 1e-6) {
        EXPECT_EIGEN_NEAR(back, phi, 1e-13 * std::max(1.0, 1.0 / (kPi - t) * 1e-3)) << "t = " << t;
      } else {
        // Within 1e-6 of pi the direction of a turn is barely determined: log may flip it.
        EXPECT_NEAR(back.norm(), t, 1e-9);
        EXPECT_NEAR(std::abs(back.normalized().dot(phi.normalized())), 1.0, 1e-9);
      }
      // Relative accuracy for tiny angles.
      if (t > 0.0 && t < 1e-4) {
        EXPECT_NEAR((back - phi).norm() / t, 0.0, 1e-14) << "t = " << t;
      }
    }
  }
}

TEST(So3, ExpInvertsLogForRandomMatrices) {
  std::mt19937 rng(33);
  for (int n = 0; n < 1000; ++n) {
    const Eigen::Matrix3d R = randomRotation(rng);
    const Eigen::Vector3d phi = logSO3(R);
    EXPECT_LE(phi.norm(), kPi + 1e-15);
    EXPECT_EIGEN_NEAR(expSO3(phi), R, 1e-14);
  }
}

TEST(So3, LogAtExactlyPi) {
  // Turns by pi about the axes and a diagonal: R = 2 n n^T - I.
  for (const Eigen::Vector3d& n :
       {Eigen::Vector3d::UnitX().eval(), Eigen::Vector3d::UnitY().eval(),
        Eigen::Vector3d::UnitZ().eval(), Eigen::Vector3d(1, 1, 1).normalized().eval(),
        Eigen::Vector3d(-1, 2, 0.5).normalized().eval()}) {
    const Eigen::Matrix3d R = 2.0 * n * n.transpose() - Eigen::Matrix3d::Identity();
    const Eigen::Vector3d phi = logSO3(R);
    EXPECT_NEAR(phi.norm(), kPi, 1e-15);
    EXPECT_NEAR(std::abs(phi.normalized().dot(n)), 1.0, 1e-15);
    EXPECT_EIGEN_NEAR(expSO3(phi), R, 1e-15);
  }
}

TEST(So3, LogRejectsNonRotations) {
  EXPECT_THROW(logSO3(Eigen::Matrix3d::Zero()), std::invalid_argument);
  EXPECT_THROW(logSO3(-Eigen::Matrix3d::Identity()), std::invalid_argument);
}

// J_l(phi) = sum_k hat(phi)^k / (k+1)!, summed term by term.
Eigen::Matrix3d leftJacobianBySeries(const Eigen::Vector3d& phi) {
  const Eigen::Matrix3d W = hat(phi);
  Eigen::Matrix3d term = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d sum = term;
  for (int k = 1; k < 60; ++k) {
    term = term * W / static_cast<double>(k + 1);
    sum += term;
  }
  return sum;
}

TEST(So3, LeftJacobianAndInverse) {
  std::mt19937 rng(34);
  for (double t : kAngles) {
    for (int n = 0; n < 10; ++n) {
      const Eigen::Vector3d phi = t * randomUnit(rng);
      const Eigen::Matrix3d J = leftJacobianSO3(phi);
      EXPECT_EIGEN_NEAR(J, leftJacobianBySeries(phi), 1e-14) << "t = " << t;
      EXPECT_EIGEN_NEAR(Eigen::Matrix3d(J * leftJacobianInverseSO3(phi)),
                        Eigen::Matrix3d::Identity(), 1e-14)
          << "t = " << t;
    }
  }
}

// d/ds exp(phi + s d) at s = 0 equals hat(J_l(phi) d) exp(phi).
TEST(So3, LeftJacobianMatchesFiniteDifferences) {
  std::mt19937 rng(35);
  const double h = 1e-6;
  for (double t : {1e-3, 0.5, 1.5, 3.0}) {
    for (int n = 0; n < 20; ++n) {
      const Eigen::Vector3d phi = t * randomUnit(rng);
      const Eigen::Vector3d d = randomUnit(rng);
      const Eigen::Matrix3d dR = (expSO3(phi + h * d) - expSO3(phi - h * d)) / (2 * h);
      EXPECT_EIGEN_NEAR(vee(dR * expSO3(phi).transpose()),
                        Eigen::Vector3d(leftJacobianSO3(phi) * d), 1e-8);
    }
  }
}

TEST(So3, AngleAxis) {
  std::mt19937 rng(36);
  for (double t : kAngles) {
    const Eigen::Vector3d n = randomUnit(rng);
    const Eigen::Matrix3d R = rotationFromAngleAxis(t, 3.0 * n);  // axis normalised
    EXPECT_EIGEN_NEAR(R, reference(t * n), 1e-15);
    const AngleAxis aa = angleAxisFromRotation(R);
    EXPECT_GE(aa.angle, 0.0);
    EXPECT_LE(aa.angle, kPi);
    EXPECT_NEAR(aa.axis.norm(), 1.0, 1e-15);
    EXPECT_EIGEN_NEAR(rotationFromAngleAxis(aa), R, 1e-14);
  }
  const AngleAxis none = angleAxisFromRotation(Eigen::Matrix3d::Identity());
  EXPECT_EQ(none.angle, 0.0);
  EXPECT_EIGEN_NEAR(none.axis, Eigen::Vector3d::UnitX(), 0.0);
  // A turn by -t about n is a turn by t about -n.
  const AngleAxis neg =
      angleAxisFromRotation(rotationFromAngleAxis(-0.5, Eigen::Vector3d::UnitZ()));
  EXPECT_NEAR(neg.angle, 0.5, 1e-15);
  EXPECT_EIGEN_NEAR(neg.axis, Eigen::Vector3d(0, 0, -1), 1e-15);
  EXPECT_THROW(rotationFromAngleAxis(1.0, Eigen::Vector3d::Zero()), std::invalid_argument);
  EXPECT_THROW(rotationFromAngleAxis(std::nan(""), Eigen::Vector3d::UnitX()),
               std::invalid_argument);
}

TEST(So3, Quaternions) {
  std::mt19937 rng(37);
  for (double t : kAngles) {
    for (int n = 0; n < 20; ++n) {
      const Eigen::Vector3d phi = t * randomUnit(rng);
      const Eigen::Matrix3d R = expSO3(phi);
      const Eigen::Quaterniond q = quaternionFromRotation(R);
      EXPECT_GE(q.w(), 0.0);
      EXPECT_NEAR(q.norm(), 1.0, 1e-15);
      EXPECT_EIGEN_NEAR(rotationFromQuaternion(q), R, 1e-15);
      // (cos(t/2), sin(t/2) n) from the rotation vector.
      const Eigen::Quaterniond qv = quaternionFromRotationVector(phi);
      EXPECT_EIGEN_NEAR(qv.coeffs(), q.coeffs(), t > kPi - 1e-6 ? 1e-6 : 1e-15) << "t = " << t;
      EXPECT_NEAR(qv.w(), std::cos(t / 2), 1e-15);
    }
  }
  // The seed-style turn about z by 90 deg: q = (cos 45, 0, 0, sin 45).
  const Eigen::Quaterniond qz = quaternionFromRotation(rotZ(kPi / 2));
  EXPECT_EIGEN_NEAR(Eigen::Vector4d(qz.w(), qz.x(), qz.y(), qz.z()),
                    Eigen::Vector4d(std::sqrt(0.5), 0, 0, std::sqrt(0.5)), 1e-15);
  // Canonical form: w >= 0; at w = 0 the first nonzero vector entry is positive.
  const Eigen::Quaterniond flipped = canonicalQuaternion(Eigen::Quaterniond(-0.5, 0.5, -0.5, 0.5));
  EXPECT_EIGEN_NEAR(flipped.coeffs(), Eigen::Quaterniond(0.5, -0.5, 0.5, -0.5).coeffs(), 0.0);
  const Eigen::Quaterniond half = canonicalQuaternion(Eigen::Quaterniond(0.0, 0.0, -1.0, 0.0));
  EXPECT_EIGEN_NEAR(half.coeffs(), Eigen::Quaterniond(0.0, 0.0, 1.0, 0.0).coeffs(), 0.0);
  EXPECT_GE(quaternionFromRotation(rotX(kPi)).x(), 0.0);
  // Non-unit quaternions are normalised; zero is rejected.
  EXPECT_EIGEN_NEAR(rotationFromQuaternion(Eigen::Quaterniond(2.0, 0.0, 0.0, 2.0)), rotZ(kPi / 2),
                    1e-15);
  EXPECT_THROW(rotationFromQuaternion(Eigen::Quaterniond(0, 0, 0, 0)), std::invalid_argument);
  EXPECT_THROW(quaternionFromRotation(2.0 * Eigen::Matrix3d::Identity()), std::invalid_argument);
}

}  // namespace
}  // namespace kinviz
