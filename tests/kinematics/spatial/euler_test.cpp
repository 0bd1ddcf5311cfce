#include "kinematics/spatial/euler.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <cmath>
#include <numbers>
#include <random>
#include <set>
#include <stdexcept>
#include <string>

#include "tests/eigen_near.hpp"

namespace kinviz {
namespace {

constexpr double kPi = std::numbers::pi;
using enum Axis;

Eigen::Vector3d randomVector(std::mt19937& rng, double lo, double hi) {
  std::uniform_real_distribution<double> u(lo, hi);
  return {u(rng), u(rng), u(rng)};
}

Eigen::Matrix3d randomRotation(std::mt19937& rng) {
  std::normal_distribution<double> n;
  return Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
}

// A middle angle at which the sequence is in gimbal lock.
double lockedMiddleAngle(const EulerSequence& s, int which) {
  if (s.isTaitBryan()) return which == 0 ? kPi / 2 : -kPi / 2;
  return which == 0 ? 0.0 : kPi;
}

std::string label(const EulerSequence& s) {
  return s.name();
}

// ---------------------------------------------------------------------------------------------
// EulerSequence
// ---------------------------------------------------------------------------------------------

TEST(EulerSequence, ParsesTheAcceptedForms) {
  EXPECT_EQ(EulerSequence::parse("zxz"), (EulerSequence{{Z, X, Z}, true}));
  EXPECT_EQ(EulerSequence::parse("ZYX"), (EulerSequence{{Z, Y, X}, true}));
  EXPECT_EQ(EulerSequence::parse("z-y-x"), (EulerSequence{{Z, Y, X}, true}));
  EXPECT_EQ(EulerSequence::parse("  intrinsic zyx "), (EulerSequence{{Z, Y, X}, true}));
  EXPECT_EQ(EulerSequence::parse("extrinsic xyz"), (EulerSequence{{X, Y, Z}, false}));
  EXPECT_EQ(EulerSequence::parse("Extrinsic-x-y-z"), (EulerSequence{{X, Y, Z}, false}));
  for (const char* bad : {"", "zz", "zzx", "xyzx", "abc", "x-y", "xy-", "-xyz", "intrinsic",
                          "intrinsicxyz", "extrinsic zzy", "x--yz", "inertial xyz"}) {
    EXPECT_FALSE(EulerSequence::parse(bad).has_value()) << bad;
  }
  try {
    EulerSequence::fromName("zzy");
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'zzy'"), std::string::npos) << e.what();
  }
  EXPECT_EQ(EulerSequence::fromName("zyz"), (EulerSequence{{Z, Y, Z}, true}));
}

TEST(EulerSequence, AllTwentyFourConventions) {
  const auto all = EulerSequence::all();
  ASSERT_EQ(all.size(), 24u);
  std::set<std::string> names;
  int taitBryan = 0;
  for (const EulerSequence& s : all) {
    EXPECT_TRUE(s.isValid());
    names.insert(s.name());
    taitBryan += s.isTaitBryan() ? 1 : 0;
    EXPECT_EQ(EulerSequence::parse(s.name()), s) << s.name();
  }
  EXPECT_EQ(names.size(), 24u);
  EXPECT_EQ(taitBryan, 12);
  EXPECT_EQ(kEulerZxz.name(), "intrinsic zxz");
  EXPECT_EQ(kTaitBryanZyx.name(), "intrinsic zyx");
  EXPECT_FALSE((EulerSequence{{X, X, Y}, true}).isValid());
}

// ---------------------------------------------------------------------------------------------
// Angles -> matrix
// ---------------------------------------------------------------------------------------------

TEST(EulerToRotation, MatchesTheDefinitions) {
  const double a = 0.3;
  const double b = -1.1;
  const double c = 2.4;
  const Eigen::Vector3d q(a, b, c);
  EXPECT_EIGEN_NEAR(eulerToRotation(kEulerZxz, q), Eigen::Matrix3d(rotZ(a) * rotX(b) * rotZ(c)),
                    1e-15);
  EXPECT_EIGEN_NEAR(eulerToRotation(kTaitBryanZyx, q), Eigen::Matrix3d(rotZ(a) * rotY(b) * rotX(c)),
                    1e-15);
  EXPECT_EIGEN_NEAR(eulerToRotation(EulerSequence{{X, Y, Z}, false}, q),
                    Eigen::Matrix3d(rotZ(c) * rotY(b) * rotX(a)), 1e-15);
  for (const EulerSequence& s : EulerSequence::all()) {
    const Eigen::Matrix3d R1 = rotAbout(s.axes[0], a);
    const Eigen::Matrix3d R2 = rotAbout(s.axes[1], b);
    const Eigen::Matrix3d R3 = rotAbout(s.axes[2], c);
    const Eigen::Matrix3d expected =
        s.intrinsic ? Eigen::Matrix3d(R1 * R2 * R3) : Eigen::Matrix3d(R3 * R2 * R1);
    EXPECT_EIGEN_NEAR(eulerToRotation(s, q), expected, 1e-15) << label(s);
    // Extrinsic a-b-c (q1, q2, q3) is intrinsic c-b-a (q3, q2, q1).
    if (!s.intrinsic) {
      const EulerSequence reversed{{s.axes[2], s.axes[1], s.axes[0]}, true};
      EXPECT_EIGEN_NEAR(eulerToRotation(s, q), eulerToRotation(reversed, Eigen::Vector3d(c, b, a)),
                        1e-15);
    }
  }
  EXPECT_THROW(eulerToRotation(EulerSequence{{X, X, Z}, true}, q), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------
// Matrix -> angles
// ---------------------------------------------------------------------------------------------

TEST(RotationToEuler, RoundTripsRandomMatrices) {
  std::mt19937 rng(11);
  for (const EulerSequence& s : EulerSequence::all()) {
    for (int n = 0; n < 300; ++n) {
      const Eigen::Matrix3d R = randomRotation(rng);
      const EulerAngles e = rotationToEuler(s, R);
      ASSERT_TRUE(e.angles.allFinite()) << label(s);
      EXPECT_FALSE(e.singular) << label(s);
      const Eigen::Matrix3d back = eulerToRotation(s, e.angles);
      EXPECT_EIGEN_NEAR(back, R, 1e-12) << label(s);
      EXPECT_NEAR(back.determinant(), 1.0, 1e-12);
      EXPECT_LE(std::abs(e.angles(0)), kPi);
      EXPECT_LE(std::abs(e.angles(2)), kPi);
      if (s.isTaitBryan()) {
        EXPECT_LE(std::abs(e.angles(1)), kPi / 2);
      } else {
        EXPECT_GE(e.angles(1), 0.0);
        EXPECT_LE(e.angles(1), kPi);
      }
    }
  }
}

TEST(RotationToEuler, RecoversAnglesInTheCanonicalRange) {
  std::mt19937 rng(12);
  for (const EulerSequence& s : EulerSequence::all()) {
    for (int n = 0; n < 200; ++n) {
      Eigen::Vector3d q = randomVector(rng, -3.1, 3.1);
      q(1) = s.isTaitBryan()
                 ? std::asin(std::uniform_real_distribution<double>(-0.999, 0.999)(rng))
                 : std::acos(std::uniform_real_distribution<double>(-0.999, 0.999)(rng));
      const EulerAngles e = rotationToEuler(s, eulerToRotation(s, q));
      EXPECT_EIGEN_NEAR(e.angles, q, 1e-9) << label(s);
    }
  }
}

TEST(RotationToEuler, FullRangeOfInputAngles) {
  std::mt19937 rng(13);
  for (const EulerSequence& s : EulerSequence::all()) {
    for (int n = 0; n < 200; ++n) {
      const Eigen::Vector3d q = randomVector(rng, -10.0, 10.0);
      const Eigen::Matrix3d R = eulerToRotation(s, q);
      EXPECT_TRUE(isRotationMatrix(R, 1e-12));
      EXPECT_EIGEN_NEAR(eulerToRotation(s, rotationToEuler(s, R).angles), R, 1e-12) << label(s);
    }
  }
}

TEST(RotationToEuler, GimbalLockInEveryConvention) {
  std::mt19937 rng(14);
  for (const EulerSequence& s : EulerSequence::all()) {
    for (int which = 0; which < 2; ++which) {
      for (int n = 0; n < 50; ++n) {
        Eigen::Vector3d q = randomVector(rng, -3.0, 3.0);
        q(1) = lockedMiddleAngle(s, which);
        const Eigen::Matrix3d R = eulerToRotation(s, q);
        const EulerAngles e = rotationToEuler(s, R);
        ASSERT_TRUE(e.angles.allFinite()) << label(s);
        EXPECT_TRUE(e.singular) << label(s) << " q = " << q.transpose();
        EXPECT_NEAR(e.angles(2), 0.0, 1e-9) << label(s);
        EXPECT_EIGEN_NEAR(eulerToRotation(s, e.angles), R, 1e-12) << label(s);
      }
    }
    // Exactly the identity (proper Euler: locked; Tait-Bryan: regular, all zero).
    const EulerAngles id = rotationToEuler(s, Eigen::Matrix3d::Identity());
    EXPECT_EQ(id.singular, !s.isTaitBryan()) << label(s);
    EXPECT_EIGEN_NEAR(id.angles, Eigen::Vector3d::Zero(), 1e-15) << label(s);
  }
}

TEST(RotationToEuler, NearGimbalLockStillReconstructs) {
  std::mt19937 rng(15);
  for (const EulerSequence& s : EulerSequence::all()) {
    for (double offset : {1e-6, 1e-8, 1e-10, 1e-11, 1e-13, 1e-14}) {
      Eigen::Vector3d q = randomVector(rng, -3.0, 3.0);
      q(1) = lockedMiddleAngle(s, 0) + offset;
      const Eigen::Matrix3d R = eulerToRotation(s, q);
      const EulerAngles e = rotationToEuler(s, R);
      ASSERT_TRUE(e.angles.allFinite());
      EXPECT_EIGEN_NEAR(eulerToRotation(s, e.angles), R, 2e-12) << label(s) << " " << offset;
      EXPECT_EQ(e.singular, offset < kEulerSingularityTolerance) << label(s) << " " << offset;
    }
  }
}

TEST(RotationToEuler, RejectsBadInput) {
  EXPECT_THROW(rotationToEuler(kEulerZxz, 2.0 * Eigen::Matrix3d::Identity()),
               std::invalid_argument);
  EXPECT_THROW(rotationToEuler(EulerSequence{{Y, Y, Z}, true}, Eigen::Matrix3d::Identity()),
               std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------
// Rates
// ---------------------------------------------------------------------------------------------

TEST(EulerRates, SeedZxzClosedForm) {
  // I_omega = e_z a' + Rz(a) e_x b' + Rz(a) Rx(b) e_z c'.
  const double a = 0.4;
  const double b = 1.2;
  Eigen::Matrix3d expected;
  expected << 0, std::cos(a), std::sin(a) * std::sin(b),  //
      0, std::sin(a), -std::cos(a) * std::sin(b),         //
      1, 0, std::cos(b);
  EXPECT_EIGEN_NEAR(eulerRateMatrix(kEulerZxz, Eigen::Vector3d(a, b, -0.7), ExpressedIn::Inertial),
                    expected, 1e-15);
  // Body z-y-x (yaw psi, pitch theta, roll phi): B_omega = (phi' - s_th psi',
  // c_ph th' + s_ph c_th psi', -s_ph th' + c_ph c_th psi').
  const double th = 0.3;
  const double ph = -0.8;
  Eigen::Matrix3d body;
  body << -std::sin(th), 0, 1,                       //
      std::sin(ph) * std::cos(th), std::cos(ph), 0,  //
      std::cos(ph) * std::cos(th), -std::sin(ph), 0;
  EXPECT_EIGEN_NEAR(eulerRateMatrix(kTaitBryanZyx, Eigen::Vector3d(0.5, th, ph), ExpressedIn::Body),
                    body, 1e-15);
}

// R(t) = R(q + t q') differentiated numerically: hat(I_omega) = R' R^T, hat(B_omega) = R^T R'.
TEST(EulerRates, RateMatrixMatchesFiniteDifferences) {
  std::mt19937 rng(21);
  const double h = 1e-5;
  for (const EulerSequence& s : EulerSequence::all()) {
    for (int n = 0; n < 40; ++n) {
      const Eigen::Vector3d q = randomVector(rng, -3.0, 3.0);
      const Eigen::Vector3d qd = randomVector(rng, -2.0, 2.0);
      const Eigen::Matrix3d R = eulerToRotation(s, q);
      const Eigen::Matrix3d Rdot =
          (eulerToRotation(s, q + h * qd) - eulerToRotation(s, q - h * qd)) / (2 * h);
      EXPECT_EIGEN_NEAR(eulerRatesToAngularVelocity(s, q, qd, ExpressedIn::Inertial),
                        inertialAngularVelocity(R, Rdot), 1e-8)
          << label(s);
      EXPECT_EIGEN_NEAR(eulerRatesToAngularVelocity(s, q, qd, ExpressedIn::Body),
                        bodyAngularVelocity(R, Rdot), 1e-8)
          << label(s);
      EXPECT_EIGEN_NEAR(
          eulerRateMatrix(s, q, ExpressedIn::Body),
          Eigen::Matrix3d(R.transpose() * eulerRateMatrix(s, q, ExpressedIn::Inertial)), 1e-14);
    }
  }
}

TEST(EulerRates, RateMatrixDerivativeMatchesFiniteDifferences) {
  std::mt19937 rng(22);
  const double h = 1e-5;
  for (const EulerSequence& s : EulerSequence::all()) {
    for (ExpressedIn frame : {ExpressedIn::Inertial, ExpressedIn::Body}) {
      for (int n = 0; n < 40; ++n) {
        const Eigen::Vector3d q = randomVector(rng, -3.0, 3.0);
        const Eigen::Vector3d qd = randomVector(rng, -2.0, 2.0);
        const Eigen::Matrix3d fd =
            (eulerRateMatrix(s, q + h * qd, frame) - eulerRateMatrix(s, q - h * qd, frame)) /
            (2 * h);
        EXPECT_EIGEN_NEAR(eulerRateMatrixDerivative(s, q, qd, frame), fd, 1e-8) << label(s);
      }
    }
  }
}

// q(t) = q + t q' + t^2/2 q'': alpha = d/dt (E(q(t)) q'(t)) at t = 0.
TEST(EulerRates, AngularAccelerationMatchesFiniteDifferences) {
  std::mt19937 rng(23);
  const double h = 1e-5;
  for (const EulerSequence& s : EulerSequence::all()) {
    for (ExpressedIn frame : {ExpressedIn::Inertial, ExpressedIn::Body}) {
      for (int n = 0; n < 40; ++n) {
        const Eigen::Vector3d q = randomVector(rng, -3.0, 3.0);
        const Eigen::Vector3d qd = randomVector(rng, -2.0, 2.0);
        const Eigen::Vector3d qdd = randomVector(rng, -2.0, 2.0);
        auto omega = [&](double t) {
          return eulerRatesToAngularVelocity(s, q + t * qd + 0.5 * t * t * qdd, qd + t * qdd,
                                             frame);
        };
        const Eigen::Vector3d fd = (omega(h) - omega(-h)) / (2 * h);
        const Eigen::Vector3d alpha = eulerAccelerationsToAngularAcceleration(s, q, qd, qdd, frame);
        EXPECT_EIGEN_NEAR(alpha, fd, 1e-8) << label(s);
        // Back again.
        const EulerRates back = angularAccelerationToEulerAccelerations(s, q, qd, alpha, frame);
        EXPECT_FALSE(back.singular);
        EXPECT_EIGEN_NEAR(back.rates, qdd, 1e-9) << label(s);
      }
    }
    // The body angular acceleration is the inertial one in body coordinates.
    const Eigen::Vector3d q(0.3, 0.5, -0.2);
    const Eigen::Vector3d qd(1.0, -0.5, 2.0);
    const Eigen::Vector3d qdd(0.2, 0.1, -0.3);
    EXPECT_EIGEN_NEAR(eulerAccelerationsToAngularAcceleration(s, q, qd, qdd, ExpressedIn::Body),
                      Eigen::Vector3d(eulerToRotation(s, q).transpose() *
                                      eulerAccelerationsToAngularAcceleration(
                                          s, q, qd, qdd, ExpressedIn::Inertial)),
                      1e-13);
  }
}

TEST(EulerRates, InverseRoundTrips) {
  std::mt19937 rng(24);
  for (const EulerSequence& s : EulerSequence::all()) {
    for (ExpressedIn frame : {ExpressedIn::Inertial, ExpressedIn::Body}) {
      for (int n = 0; n < 50; ++n) {
        Eigen::Vector3d q = randomVector(rng, -3.0, 3.0);
        q(1) = s.isTaitBryan() ? std::uniform_real_distribution<double>(-1.5, 1.5)(rng)
                               : std::uniform_real_distribution<double>(0.07, 3.07)(rng);
        const Eigen::Vector3d qd = randomVector(rng, -2.0, 2.0);
        const Eigen::Vector3d w = eulerRatesToAngularVelocity(s, q, qd, frame);
        const EulerRates r = angularVelocityToEulerRates(s, q, w, frame);
        EXPECT_FALSE(r.singular);
        EXPECT_EIGEN_NEAR(r.rates, qd, 1e-9) << label(s);
      }
      // omega = 0 gives zero rates.
      const EulerRates zero = angularVelocityToEulerRates(s, Eigen::Vector3d(0.1, 0.2, 0.3),
                                                          Eigen::Vector3d::Zero(), frame);
      EXPECT_EIGEN_NEAR(zero.rates, Eigen::Vector3d::Zero(), 0.0);
    }
  }
}

TEST(EulerRates, GimbalLockGivesLeastSquaresRates) {
  std::mt19937 rng(25);
  for (const EulerSequence& s : EulerSequence::all()) {
    for (ExpressedIn frame : {ExpressedIn::Inertial, ExpressedIn::Body}) {
      for (int which = 0; which < 2; ++which) {
        Eigen::Vector3d q = randomVector(rng, -3.0, 3.0);
        q(1) = lockedMiddleAngle(s, which);
        const Eigen::Matrix3d E = eulerRateMatrix(s, q, frame);
        EXPECT_NEAR(E.determinant(), 0.0, 1e-15) << label(s);
        // An omega the angles cannot produce: least squares, E^T (E r - w) = 0.
        const Eigen::Vector3d w = randomVector(rng, -2.0, 2.0);
        const EulerRates r = angularVelocityToEulerRates(s, q, w, frame);
        EXPECT_TRUE(r.singular) << label(s);
        ASSERT_TRUE(r.rates.allFinite());
        EXPECT_EIGEN_NEAR(Eigen::Vector3d(E.transpose() * (E * r.rates - w)),
                          Eigen::Vector3d::Zero(), 1e-9)
            << label(s);
        // An omega it can produce is reproduced exactly, by the minimum-norm rates.
        const Eigen::Vector3d qd = randomVector(rng, -2.0, 2.0);
        const EulerRates r2 = angularVelocityToEulerRates(s, q, E * qd, frame);
        EXPECT_TRUE(r2.singular);
        EXPECT_EIGEN_NEAR(Eigen::Vector3d(E * r2.rates), Eigen::Vector3d(E * qd), 1e-9);
        EXPECT_LE(r2.rates.norm(), qd.norm() + 1e-12);
        // omega = 0: zero rates.
        const EulerRates r0 = angularVelocityToEulerRates(s, q, Eigen::Vector3d::Zero(), frame);
        EXPECT_EIGEN_NEAR(r0.rates, Eigen::Vector3d::Zero(), 0.0);
        const EulerRates a0 = angularAccelerationToEulerAccelerations(
            s, q, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), frame);
        EXPECT_TRUE(a0.singular);
        EXPECT_EIGEN_NEAR(a0.rates, Eigen::Vector3d::Zero(), 0.0);
      }
    }
  }
}

}  // namespace
}  // namespace kinviz
