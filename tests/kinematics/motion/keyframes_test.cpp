#include "kinematics/motion/keyframes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace kinviz {
namespace {

const std::vector<Interpolation> kBoth = {Interpolation::Cubic, Interpolation::Quintic};

std::string nameOf(Interpolation i) {
  return std::string(interpolationName(i));
}

// Uneven spacing and a sign change on purpose.
Keyframes sampleTrack(Interpolation i) {
  return Keyframes({0.0, 0.4, 1.5, 1.9, 3.0, 4.2}, {0.0, 1.0, -0.5, 0.2, 2.0, 1.0}, i);
}

// The message of the std::invalid_argument thrown by f, or a failure if none is thrown.
template <typename F>
std::string invalidArgumentMessage(F f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  ADD_FAILURE() << "no std::invalid_argument thrown";
  return {};
}

TEST(Keyframes, PassesThroughEveryKey) {
  for (Interpolation i : kBoth) {
    const Keyframes k = sampleTrack(i);
    for (std::size_t j = 0; j < k.size(); ++j) {
      EXPECT_NEAR(k.evaluate(k.times()[j]).v, k.values()[j], 1e-12) << nameOf(i) << " key " << j;
    }
    EXPECT_EQ(k.interpolation(), i);
    EXPECT_EQ(k.startTime(), 0.0);
    EXPECT_EQ(k.endTime(), 4.2);
  }
}

// Left limits (just before the knot, on the earlier piece) agree with the values at the knot.
TEST(Keyframes, ContinuousDerivativesAtInnerKeys) {
  for (Interpolation i : kBoth) {
    const Keyframes k = sampleTrack(i);
    for (std::size_t j = 1; j + 1 < k.size(); ++j) {
      const double tk = k.times()[j];
      const Jet left = k.evaluate(std::nextafter(tk, -1e300));
      const Jet right = k.evaluate(tk);
      EXPECT_NEAR(left.v, right.v, 1e-9) << nameOf(i) << " knot " << j;
      EXPECT_NEAR(left.d, right.d, 1e-9) << nameOf(i) << " knot " << j;
      EXPECT_NEAR(left.dd, right.dd, 1e-9) << nameOf(i) << " knot " << j;
    }
  }
}

// The quintic spline is C4: its third derivative, estimated by one-sided second-order
// differences of q'' on each side of a knot, is continuous too; the cubic's jumps.
TEST(Keyframes, QuinticHasContinuousJerkCubicDoesNot) {
  const double h = 1e-4;
  auto jerkLeft = [h](const Keyframes& k, double tk) {
    const double a0 = k.evaluate(std::nextafter(tk, -1e300)).dd;
    return (3 * a0 - 4 * k.evaluate(tk - h).dd + k.evaluate(tk - 2 * h).dd) / (2 * h);
  };
  auto jerkRight = [h](const Keyframes& k, double tk) {
    return (-3 * k.evaluate(tk).dd + 4 * k.evaluate(tk + h).dd - k.evaluate(tk + 2 * h).dd) /
           (2 * h);
  };
  const Keyframes quintic = sampleTrack(Interpolation::Quintic);
  const Keyframes cubic = sampleTrack(Interpolation::Cubic);
  double cubic_jump = 0.0;
  for (std::size_t j = 1; j + 1 < quintic.size(); ++j) {
    const double tk = quintic.times()[j];
    const double jl = jerkLeft(quintic, tk);
    const double jr = jerkRight(quintic, tk);
    EXPECT_NEAR(jl, jr, 1e-4 * std::max(1.0, std::fabs(jl))) << "quintic knot " << j;
    cubic_jump = std::max(cubic_jump, std::fabs(jerkLeft(cubic, tk) - jerkRight(cubic, tk)));
  }
  EXPECT_GT(cubic_jump, 1.0);
}

TEST(Keyframes, DerivativesMatchFiniteDifferences) {
  const double h = 1e-6;
  for (Interpolation i : kBoth) {
    const Keyframes k = sampleTrack(i);
    for (double t = 0.05; t < 4.2; t += 0.173) {
      const Jet j = k.evaluate(t);
      const Jet jp = k.evaluate(t + h);
      const Jet jm = k.evaluate(t - h);
      EXPECT_NEAR(j.d, (jp.v - jm.v) / (2 * h), 1e-6 * std::max(1.0, std::fabs(j.d)))
          << nameOf(i) << " t = " << t;
      EXPECT_NEAR(j.dd, (jp.d - jm.d) / (2 * h), 1e-6 * std::max(1.0, std::fabs(j.dd)))
          << nameOf(i) << " t = " << t;
    }
  }
}

TEST(Keyframes, EndConditionsAndHolding) {
  for (Interpolation i : kBoth) {
    const Keyframes k = sampleTrack(i);
    const Jet start = k.evaluate(0.0);
    const Jet end_inside = k.evaluate(std::nextafter(4.2, 0.0));
    EXPECT_NEAR(end_inside.v, 1.0, 1e-12) << nameOf(i);
    // Zero velocity at both ends (from the inside).
    EXPECT_NEAR(k.evaluate(1e-300).d, 0.0, 1e-12) << nameOf(i);
    EXPECT_NEAR(end_inside.d, 0.0, 1e-12) << nameOf(i);
    if (i == Interpolation::Quintic) {
      EXPECT_NEAR(k.evaluate(1e-300).dd, 0.0, 1e-12);
      EXPECT_NEAR(end_inside.dd, 0.0, 1e-12);
    } else {
      // The clamped cubic accelerates from rest: q'' != 0 at the first key from the inside.
      EXPECT_GT(std::fabs(k.evaluate(1e-300).dd), 1.0);
    }
    // Holding outside, with zero derivatives, and at the end keys themselves.
    for (double t : {-100.0, -1e-9}) {
      const Jet j = k.evaluate(t);
      EXPECT_EQ(j.v, 0.0);
      EXPECT_EQ(j.d, 0.0);
      EXPECT_EQ(j.dd, 0.0);
    }
    // At the first key itself: the first piece (rest, but the cubic already accelerates).
    EXPECT_EQ(start.v, 0.0);
    EXPECT_EQ(start.d, 0.0);
    EXPECT_NEAR(start.dd, k.evaluate(1e-300).dd, 1e-12);
    for (double t : {4.2, 4.2 + 1e-9, 1e6}) {
      const Jet j = k.evaluate(t);
      EXPECT_EQ(j.v, 1.0);
      EXPECT_EQ(j.d, 0.0);
      EXPECT_EQ(j.dd, 0.0);
    }
    EXPECT_TRUE(std::isnan(k.evaluate(std::nan("")).v));
  }
}

TEST(Keyframes, TwoKeysAreSmoothsteps) {
  const Keyframes cubic = Keyframes::fromPairs({{1.0, 2.0}, {3.0, 6.0}}, Interpolation::Cubic);
  const Keyframes quintic = Keyframes::fromPairs({{1.0, 2.0}, {3.0, 6.0}}, Interpolation::Quintic);
  for (double t = 1.0; t < 3.0; t += 0.125) {
    const double s = (t - 1.0) / 2.0;  // in [0, 1), ds/dt = 1/2
    const Jet c = cubic.evaluate(t);
    EXPECT_NEAR(c.v, 2.0 + 4.0 * (3 * s * s - 2 * s * s * s), 1e-13);
    EXPECT_NEAR(c.d, 4.0 * (6 * s - 6 * s * s) / 2.0, 1e-13);
    EXPECT_NEAR(c.dd, 4.0 * (6 - 12 * s) / 4.0, 1e-13);
    const Jet q = quintic.evaluate(t);
    const double s3 = s * s * s;
    EXPECT_NEAR(q.v, 2.0 + 4.0 * (10 * s3 - 15 * s3 * s + 6 * s3 * s * s), 1e-13);
    EXPECT_NEAR(q.d, 4.0 * (30 * s * s - 60 * s3 + 30 * s3 * s) / 2.0, 1e-13);
    EXPECT_NEAR(q.dd, 4.0 * (60 * s - 180 * s * s + 120 * s3) / 4.0, 1e-13);
  }
}

TEST(Keyframes, SingleKeyIsConstant) {
  for (Interpolation i : kBoth) {
    const Keyframes k = Keyframes::fromPairs({{2.0, 0.7}}, i);
    for (double t : {-5.0, 2.0, 9.0}) {
      const Jet j = k.evaluate(t);
      EXPECT_EQ(j.v, 0.7);
      EXPECT_EQ(j.d, 0.0);
      EXPECT_EQ(j.dd, 0.0);
    }
  }
}

// Constant values give the constant track; the time unit does not change the shape.
TEST(Keyframes, ConstantDataAndTimeScaling) {
  for (Interpolation i : kBoth) {
    const Keyframes flat({0.0, 1.0, 2.5, 3.0}, {4.0, 4.0, 4.0, 4.0}, i);
    for (double t = 0.0; t < 3.0; t += 0.1) {
      const Jet j = flat.evaluate(t);
      EXPECT_NEAR(j.v, 4.0, 1e-14);
      EXPECT_NEAR(j.d, 0.0, 1e-13);
      EXPECT_NEAR(j.dd, 0.0, 1e-12);
    }
    const Keyframes k = sampleTrack(i);
    std::vector<double> slow_times = k.times();
    const double scale = 1000.0;
    for (double& t : slow_times) t *= scale;
    const Keyframes slow(slow_times, k.values(), i);
    for (double t = 0.0; t < 4.2; t += 0.21) {
      const Jet a = k.evaluate(t);
      const Jet b = slow.evaluate(t * scale);
      EXPECT_NEAR(b.v, a.v, 1e-11) << nameOf(i);
      EXPECT_NEAR(b.d * scale, a.d, 1e-9) << nameOf(i);
      EXPECT_NEAR(b.dd * scale * scale, a.dd, 1e-7) << nameOf(i);
    }
  }
}

TEST(Keyframes, ManyIrregularKeysStayInterpolatingAndSmooth) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> gap(0.01, 2.0);
  std::uniform_real_distribution<double> value(-3.0, 3.0);
  std::vector<double> times{0.0}, values{value(rng)};
  for (int j = 1; j < 300; ++j) {
    times.push_back(times.back() + gap(rng));
    values.push_back(value(rng));
  }
  for (Interpolation i : kBoth) {
    const Keyframes k(times, values, i);
    for (std::size_t j = 0; j < times.size(); ++j) {
      const Jet at = k.evaluate(times[j]);
      ASSERT_NEAR(at.v, values[j], 1e-9) << nameOf(i) << " key " << j;
      if (j == 0 || j + 1 == times.size()) continue;
      const Jet left = k.evaluate(std::nextafter(times[j], -1e300));
      const double tol = 1e-9 * std::max({1.0, std::fabs(at.d), std::fabs(at.dd)});
      ASSERT_NEAR(left.d, at.d, tol) << nameOf(i) << " key " << j;
      ASSERT_NEAR(left.dd, at.dd, tol) << nameOf(i) << " key " << j;
    }
  }
}

TEST(Keyframes, BadInputThrowsNamingTheKey) {
  std::string m =
      invalidArgumentMessage([] { Keyframes(std::vector<double>{}, std::vector<double>{}); });
  EXPECT_NE(m.find("at least one key"), std::string::npos) << m;
  m = invalidArgumentMessage([] {
    Keyframes(std::vector<double>{0.0, 1.0}, std::vector<double>{1.0});
  });
  EXPECT_NE(m.find("2 times but 1 values"), std::string::npos) << m;
  m = invalidArgumentMessage([] { Keyframes::fromPairs({{0.0, 1.0}, {1.0, 2.0}, {1.0, 3.0}}); });
  EXPECT_NE(m.find("key index 2: time 1 is not after the previous key's time 1"), std::string::npos)
      << m;
  m = invalidArgumentMessage([] { Keyframes::fromPairs({{0.0, 1.0}, {2.0, 2.0}, {1.5, 3.0}}); });
  EXPECT_NE(m.find("key index 2"), std::string::npos) << m;
  m = invalidArgumentMessage([] { Keyframes::fromPairs({{0.0, 1.0}, {1.0, std::nan("")}}); });
  EXPECT_NE(m.find("key index 1: value nan is not finite"), std::string::npos) << m;
  m = invalidArgumentMessage([] {
    Keyframes::fromPairs({{std::numeric_limits<double>::infinity(), 1.0}});
  });
  EXPECT_NE(m.find("key index 0: time inf is not finite"), std::string::npos) << m;
  m = invalidArgumentMessage([] { interpolationFromName("linear"); });
  EXPECT_NE(m.find("unknown interpolation 'linear', expected 'cubic' or 'quintic'"),
            std::string::npos)
      << m;
  EXPECT_EQ(interpolationFromName("cubic"), Interpolation::Cubic);
  EXPECT_EQ(interpolationFromName("quintic"), Interpolation::Quintic);
}

}  // namespace
}  // namespace kinviz

namespace kinviz {
namespace {

// A spline is linear in its key values: the track through c * q_k is c times the track through
// q_k. At c = 1e16 the quintic system's linear part used to be taken as a difference of two
// evaluations at the key values, which was zero in roundoff and left the sparse LU singular
// (SIGSEGV in the solve).
TEST(Keyframes, HugeValuesScaleExactly) {
  const std::vector<double> times = {0.0, 1.0, 2.0, 3.5};
  const std::vector<double> unit = {0.0, 1.0, 0.0, -0.5};
  for (Interpolation i : kBoth) {
    const Keyframes one(times, unit, i);
    for (double c : {3e15, 1e16, 1.3e17, 1e100, 1e300}) {
      std::vector<double> big = unit;
      for (double& v : big) v *= c;
      const Keyframes scaled(times, big, i);
      for (double t = -0.5; t < 4.0; t += 0.125) {
        const Jet a = one.evaluate(t);
        const Jet b = scaled.evaluate(t);
        EXPECT_NEAR(b.v / c, a.v, 1e-12) << nameOf(i) << " c=" << c << " t=" << t;
        EXPECT_NEAR(b.d / c, a.d, 1e-11) << nameOf(i) << " c=" << c << " t=" << t;
        EXPECT_NEAR(b.dd / c, a.dd, 1e-10) << nameOf(i) << " c=" << c << " t=" << t;
      }
    }
  }
}

// Every finite key set gives finite q, q', q'' everywhere or a std::invalid_argument naming the
// key: values up to the largest double, spacings down to 1e-300.
TEST(Keyframes, AnyFiniteKeysGiveFiniteNumbersOrAnError) {
  int refused = 0;
  for (Interpolation i : kBoth) {
    for (int e = 0; e <= 308; e += 4) {
      for (double h : {1.0, 1e-3, 1e-300}) {
        const double q = std::pow(10.0, e);
        try {
          const Keyframes k({0.0, h, 2 * h, 3 * h}, {0.0, q, -q, 0.0}, i);
          for (int j = 0; j <= 48; ++j) {
            const Jet r = k.evaluate(-h + j * h / 12.0);
            ASSERT_TRUE(std::isfinite(r.v) && std::isfinite(r.d) && std::isfinite(r.dd))
                << nameOf(i) << " q=" << q << " h=" << h;
          }
        } catch (const std::invalid_argument& ex) {
          ++refused;
          // Refused by the overflow check, or as a quintic system no double can solve.
          const std::string what = ex.what();
          EXPECT_TRUE(what.find("overflows a double") != std::string::npos ||
                      what.find("quintic spline system could not be solved") != std::string::npos)
              << what;
        }
      }
    }
  }
  EXPECT_GT(refused, 0);  // 1e308 in 1e-300 s overflows
  const std::string m = invalidArgumentMessage([] {
    Keyframes::fromPairs({{0.0, 0.0}, {1.0, 1.7e308}, {2.0, -1.7e308}}, Interpolation::Quintic);
  });
  EXPECT_NE(m.find("key index 1: the quintic spline from value 0 to 1.7e+308 in 1 s "
                   "overflows a double"),
            std::string::npos)
      << m;
}

}  // namespace
}  // namespace kinviz
