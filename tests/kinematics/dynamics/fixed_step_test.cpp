#include "kinematics/dynamics/fixed_step.hpp"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

namespace kinviz {
namespace {

using Vec1 = Eigen::Matrix<double, 1, 1>;

// y' = y, y(0) = 1, integrated to t = 1 in n steps; the error against e.
double expError(int n) {
  const auto f = [](double, const Vec1& y) { return Vec1(y); };
  const double h = 1.0 / n;
  Vec1 y = Vec1::Constant(1.0);
  for (int k = 0; k < n; ++k) y = rk4Step(f, k * h, y, h);
  return std::abs(y(0) - std::exp(1.0));
}

TEST(FixedStep, Rk4IsFourthOrderOnExponentialGrowth) {
  const double e10 = expError(10), e20 = expError(20), e40 = expError(40);
  EXPECT_GT(e10, 1e-7);  // a real error, not rounding
  EXPECT_NEAR(e10 / e20, 16.0, 1.0);
  EXPECT_NEAR(e20 / e40, 16.0, 0.5);
}

TEST(FixedStep, Rk4IsExactOnACubicInTime) {
  // x' = 3 t^2 - 4 t + 1 (Simpson's rule is exact for cubics): x = t^3 - 2 t^2 + t + 2.
  const auto f = [](double t, const Vec1&) { return Vec1::Constant(3 * t * t - 4 * t + 1); };
  const auto exact = [](double t) { return t * t * t - 2 * t * t + t + 2; };
  const double h = 0.25;
  Vec1 x = Vec1::Constant(exact(-1.0));
  for (int k = 0; k < 12; ++k) {
    const double t = -1.0 + k * h;
    x = rk4Step(f, t, x, h);
    EXPECT_NEAR(x(0), exact(t + h), 1e-13) << "after step " << k;
  }
}

TEST(FixedStep, Rk4WorksOnDynamicSizeVectors) {
  // x' = A x with A a rotation generator: |x| is kept to O(h^4) per unit time.
  const auto f = [](double, const Eigen::VectorXd& x) {
    Eigen::VectorXd d(2);
    d << -x(1), x(0);
    return d;
  };
  Eigen::VectorXd x(2);
  x << 1.0, 0.0;
  const double h = 0.01;
  for (int k = 0; k < 100; ++k) x = rk4Step(f, k * h, x, h);
  EXPECT_NEAR(x(0), std::cos(1.0), 1e-10);
  EXPECT_NEAR(x(1), std::sin(1.0), 1e-10);
}

TEST(FixedStep, SecondOrderRk4IsTheStackedFirstOrderStepBitForBit) {
  // A damped, driven pendulum: qdd = -sin q - 0.3 qd + cos t (two uncoupled copies).
  const auto a = [](double t, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
    Eigen::VectorXd qdd = -0.3 * qd;
    for (Eigen::Index i = 0; i < q.size(); ++i) qdd(i) += -std::sin(q(i)) + std::cos(t);
    return qdd;
  };
  const auto f = [&](double t, const Eigen::VectorXd& x) {
    Eigen::VectorXd d(4);
    d.head(2) = x.tail(2);
    d.tail(2) = a(t, x.head(2), x.tail(2));
    return d;
  };
  Eigen::VectorXd q(2), qd(2), x(4);
  q(0) = x(0) = 0.4;
  q(1) = x(1) = -2.0;
  qd(0) = x(2) = 1.5;
  qd(1) = x(3) = 0.25;
  const double h = 0.05;
  for (int k = 0; k < 200; ++k) {
    rk4StepSecondOrder(a, k * h, q, qd, h);
    x = rk4Step(f, k * h, x, h);
  }
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(q(i), x(i));
    EXPECT_EQ(qd(i), x(2 + i));
  }
}

TEST(FixedStep, SemiImplicitEulerUsesTheNewVelocityForThePosition) {
  const auto a = [](double, const Eigen::VectorXd& q, const Eigen::VectorXd&) {
    return Eigen::VectorXd(-q);
  };
  Eigen::VectorXd q = Eigen::VectorXd::Constant(1, 1.0), qd = Eigen::VectorXd::Zero(1);
  semiImplicitEulerStep(a, 0.0, q, qd, 0.1);
  EXPECT_DOUBLE_EQ(qd(0), -0.1);
  EXPECT_DOUBLE_EQ(q(0), 1.0 - 0.01);
}

TEST(FixedStep, SemiImplicitEulerKeepsTheOscillatorsEnergyBounded) {
  // qdd = -q with E = (q^2 + qd^2) / 2: the symplectic step's energy error oscillates with
  // amplitude O(h) but does not grow over 10^4 steps (about 160 periods).
  const auto a = [](double, const Eigen::VectorXd& q, const Eigen::VectorXd&) {
    return Eigen::VectorXd(-q);
  };
  const double h = 0.1, e0 = 0.5;
  Eigen::VectorXd q = Eigen::VectorXd::Constant(1, 1.0), qd = Eigen::VectorXd::Zero(1);
  Eigen::VectorXd rq = q, rqd = qd;
  double first = 0.0, last = 0.0;
  for (int k = 0; k < 10000; ++k) {
    semiImplicitEulerStep(a, k * h, q, qd, h);
    rk4StepSecondOrder(a, k * h, rq, rqd, h);
    const double err = std::abs(0.5 * (q(0) * q(0) + qd(0) * qd(0)) - e0);
    if (k < 1000) first = std::max(first, err);
    if (k >= 9000) last = std::max(last, err);
  }
  EXPECT_GT(first, 0.01 * h * e0);  // not exact: a first-order method
  EXPECT_LT(first, h * e0);
  EXPECT_LT(last, 1.01 * first);  // bounded, not growing
  // RK4 is far more accurate per step but not symplectic: each step scales the energy by
  // |R(i h)|^2 = 1 - h^6 / 72 + O(h^8), so it loses e0 n h^6 / 72 steadily over n steps.
  const double rk4_drift = e0 - 0.5 * (rq(0) * rq(0) + rqd(0) * rqd(0));
  EXPECT_NEAR(rk4_drift / (e0 * 10000 * std::pow(h, 6) / 72.0), 1.0, 0.02);
}

}  // namespace
}  // namespace kinviz
