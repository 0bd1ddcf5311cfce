#include "render/plot/plot_ticks.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace kinviz::render {
namespace {

bool hasNiceStep(const AxisTicks& t) {
  const double m = t.step / std::pow(10.0, t.exponent);
  return std::abs(m - 1) < 1e-12 || std::abs(m - 2) < 1e-12 || std::abs(m - 5) < 1e-12;
}

void expectGood(double lo, double hi) {
  SCOPED_TRACE(testing::Message() << "range [" << lo << ", " << hi << "]");
  const AxisTicks t = niceTicks(lo, hi);
  ASSERT_GE(t.values.size(), 4u);
  ASSERT_LE(t.values.size(), 8u);
  EXPECT_EQ(t.values.size(), t.labels.size());
  EXPECT_TRUE(hasNiceStep(t)) << t.step;
  // Covers the data: the first tick at or below lo, the last at or above hi.
  EXPECT_LE(t.lo, lo + 1e-9 * t.step);
  EXPECT_GE(t.hi, hi - 1e-9 * t.step);
  EXPECT_EQ(t.values.front(), t.lo);
  EXPECT_EQ(t.values.back(), t.hi);
  for (std::size_t k = 0; k < t.values.size(); ++k) {
    // Evenly spaced, and each label reads back as its value (no noise digits in the label).
    EXPECT_NEAR(t.values[k], t.lo + double(k) * t.step, 1e-9 * t.step);
    EXPECT_NEAR(std::stod(t.labels[k]), t.values[k], 1e-12 * std::abs(t.step));
    const std::string& l = t.labels[k];
    const std::size_t point = l.find('.');
    if (point != std::string::npos && l.find('e') == std::string::npos) {
      EXPECT_LE(l.size() - point - 1, std::size_t(std::max(0, -t.exponent))) << l;
    }
    EXPECT_EQ(t.labels[k].find("0000000"), std::string::npos) << t.labels[k];
  }
}

TEST(NiceTicks, UnitRangeUsesSteps0point2) {
  const AxisTicks t = niceTicks(0.0, 1.0);
  EXPECT_DOUBLE_EQ(t.step, 0.2);
  EXPECT_EQ(t.labels, (std::vector<std::string>{"0.0", "0.2", "0.4", "0.6", "0.8", "1.0"}));
}

TEST(NiceTicks, LabelsHaveNoFloatingNoise) {
  // 0.1 + 0.2 is 0.30000000000000004 in doubles; the label of the tick is "0.3".
  const AxisTicks t = niceTicks(0.1, 0.1 + 0.2 + 0.4);
  for (const std::string& l : t.labels) EXPECT_LE(l.size(), 4u) << l;
  EXPECT_NE(std::find(t.labels.begin(), t.labels.end(), "0.3"), t.labels.end());
}

TEST(NiceTicks, SymmetricRangeHasZero) {
  const AxisTicks t = niceTicks(-3.14159, 3.14159);
  EXPECT_EQ(t.labels, (std::vector<std::string>{"-4", "-2", "0", "2", "4"}));
}

TEST(NiceTicks, ZeroHasNoSignAndAxesShareTheirDecimals) {
  EXPECT_EQ(tickLabel(0, 5, -1, 1.0), "0.0");
  EXPECT_EQ(tickLabel(0, 2, 1, 100.0), "0");
  EXPECT_EQ(tickLabel(-3, 5, -2, 1.0), "-0.15");
  EXPECT_EQ(tickLabel(7, 2, 2, 1000.0), "1400");
}

TEST(NiceTicks, ConstantDataGetsARangeAroundIt) {
  const AxisTicks zero = niceTicks(0.0, 0.0);
  EXPECT_LE(zero.lo, -1.0);
  EXPECT_GE(zero.hi, 1.0);
  const AxisTicks two = niceTicks(2.0, 2.0);
  EXPECT_LE(two.lo, 1.8 + 1e-12);
  EXPECT_GE(two.hi, 2.2 - 1e-12);
  expectGood(2.0, 2.0);
  expectGood(5.0 - 1e-15, 5.0 + 1e-15);  // rounding noise around a constant
}

TEST(NiceTicks, VeryLargeAndVerySmallValuesAreScientific) {
  const AxisTicks small = niceTicks(0.0, 3e-6);
  EXPECT_EQ(small.labels[1].find("e-0"), 1u) << small.labels[1];
  const AxisTicks large = niceTicks(0.0, 4.2e7);
  EXPECT_NE(large.labels.back().find("e+07"), std::string::npos) << large.labels.back();
}

TEST(NiceTicks, ManyRandomRangesAreCoveredWith4To8NiceTicks) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<int> e(-3, 5);
  for (int k = 0; k < 2000; ++k) {
    const double scale = std::pow(10.0, e(rng));
    double a = u(rng) * scale, b = u(rng) * scale;
    if (a > b) std::swap(a, b);
    expectGood(a, b);
  }
}

// Angles in radians over a few multiples of pi/2: ticks at exactly k pi/2, labelled in pi.
TEST(AngleTicks, RadiansOverAFewQuarterTurnsAreMultiplesOfHalfPi) {
  const double pi = std::numbers::pi;
  const AxisTicks t = niceTicks(0.0, 2 * pi, 8, TickScale::HalfPi);
  EXPECT_EQ(t.labels, (std::vector<std::string>{"0", "π/2", "π", "3π/2", "2π"}));
  ASSERT_EQ(t.values.size(), 5u);
  for (std::size_t k = 0; k < t.values.size(); ++k) EXPECT_EQ(t.values[k], double(k) * (pi / 2));
  EXPECT_EQ(t.values.back(), 2 * pi);
  EXPECT_EQ(t.step, pi / 2);
  // Negative multiples, and pi as the step when pi/2 gives too many.
  EXPECT_EQ(niceTicks(-pi, pi, 8, TickScale::HalfPi).labels,
            (std::vector<std::string>{"-π", "-π/2", "0", "π/2", "π"}));
  EXPECT_EQ(niceTicks(0.0, 4 * pi, 6, TickScale::HalfPi).labels,
            (std::vector<std::string>{"0", "π", "2π", "3π", "4π"}));
  EXPECT_EQ(niceTicks(0.0, 40 * pi, 6, TickScale::HalfPi).labels,
            (std::vector<std::string>{"0", "10π", "20π", "30π", "40π"}));
  EXPECT_EQ(halfPiLabel(-3), "-3π/2");
  EXPECT_EQ(halfPiLabel(5), "5π/2");
  EXPECT_EQ(halfPiLabel(-2), "-π");
}

// An axis that ends at the data (four_bar's crank from 0.6 rad through one turn): the
// multiples of pi/2 inside it, the ends at the data.
TEST(AngleTicks, AnExactAxisKeepsTheMultiplesOfHalfPiInsideIt) {
  const double pi = std::numbers::pi;
  const AxisTicks t = exactTicks(0.6, 0.6 + 2 * pi, 8, TickScale::HalfPi);
  EXPECT_EQ(t.lo, 0.6);
  EXPECT_EQ(t.hi, 0.6 + 2 * pi);
  EXPECT_EQ(t.labels, (std::vector<std::string>{"π/2", "π", "3π/2", "2π"}));
  EXPECT_EQ(t.values[3], 2 * pi);
}

// Degrees: multiples of 90 over a turn, 45 or 30 when they fit better, decimal over a few
// degrees; labels are whole numbers without noise.
TEST(AngleTicks, DegreesAreMultiplesOf90Or45Or30) {
  EXPECT_EQ(niceTicks(0.0, 360.0, 8, TickScale::Degrees).labels,
            (std::vector<std::string>{"0", "90", "180", "270", "360"}));
  EXPECT_EQ(niceTicks(0.0, 270.0, 8, TickScale::Degrees).step, 45.0);
  EXPECT_EQ(niceTicks(-90.0, 90.0, 8, TickScale::Degrees).labels,
            (std::vector<std::string>{"-90", "-60", "-30", "0", "30", "60", "90"}));
  EXPECT_EQ(niceTicks(0.0, 90.0, 8, TickScale::Degrees).step, 15.0);
  EXPECT_EQ(niceTicks(40.0, 100.0, 8, TickScale::Degrees).step, 10.0);
  EXPECT_EQ(niceTicks(0.0, 4.0, 8, TickScale::Degrees).labels,
            niceTicks(0.0, 4.0, 8, TickScale::Decimal).labels);
  EXPECT_EQ(niceTicks(0.0, 1440.0, 8, TickScale::Degrees).step, 360.0);
  EXPECT_EQ(niceTicks(0.0, 5000.0, 8, TickScale::Degrees).step, 720.0);
  // Crank angle from 34.4° through one turn on an axis that ends at the data, at most 5 ticks.
  const AxisTicks x = exactTicks(34.377, 394.377, 5, TickScale::Degrees);
  EXPECT_EQ(x.labels, (std::vector<std::string>{"90", "180", "270", "360"}));
}

// Which ladder an axis takes from its unit and its data.
TEST(AngleTicks, TheLadderFollowsTheUnitAndTheSpan) {
  const double pi = std::numbers::pi;
  EXPECT_EQ(tickScaleFor("°", 40.0, 100.0, true), TickScale::Degrees);
  EXPECT_EQ(tickScaleFor("°/s", 0.0, 360.0, true), TickScale::Decimal);
  EXPECT_EQ(tickScaleFor("rad", 0.2, 1.7, true), TickScale::Decimal);  // less than 3 multiples
  EXPECT_EQ(tickScaleFor("rad", 0.0, pi, true), TickScale::HalfPi);
  EXPECT_EQ(tickScaleFor("rad", 0.6, 0.6 + 2 * pi, true), TickScale::HalfPi);
  EXPECT_EQ(tickScaleFor("rad/s", 0.0, 2 * pi, true), TickScale::Decimal);
  // -1.6..1.6 holds -pi/2, 0, pi/2, but covering it with them takes -pi..pi: decimal ticks for a
  // y axis, pi/2 ticks inside an x axis that ends at the data.
  EXPECT_EQ(tickScaleFor("rad", -1.6, 1.6, true), TickScale::Decimal);
  EXPECT_EQ(tickScaleFor("rad", -1.6, 1.6, false), TickScale::HalfPi);
}

TEST(NiceTicks, RejectsBadRanges) {
  EXPECT_THROW(niceTicks(1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(niceTicks(0.0, INFINITY), std::invalid_argument);
  EXPECT_THROW(niceTicks(NAN, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace kinviz::render
