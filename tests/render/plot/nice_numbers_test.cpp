#include "render/plot/nice_numbers.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace kinviz::render {
namespace {

// The rule of niceStep with its thresholds written out: niceStep must give exactly these doubles.
double nearestByThresholds(double raw) {
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  const double m = raw / p;
  return (m < 1.5 ? 1.0 : m < 3.5 ? 2.0 : m < 7.5 ? 5.0 : 10.0) * p;
}

// How many multiples of the rung cover [lo, hi], as niceCover counts them.
long count(const NiceNumber& rung, double lo, double hi) {
  const double step = niceMultiple(1, rung.mantissa, rung.exponent);
  return long(std::ceil(hi / step - 1e-9)) - long(std::floor(lo / step + 1e-9)) + 1;
}

// The rung below: 5 -> 2 -> 1 -> 5 of the decade below.
NiceNumber below(const NiceNumber& rung) {
  if (rung.mantissa == 1) return {5, rung.exponent - 1};
  return {rung.mantissa == 5 ? 2 : 1, rung.exponent};
}

TEST(NiceNumbers, NiceStepIsTheNearestRungAtTheMidpoints) {
  EXPECT_EQ(niceStep(1.0), 1.0);
  EXPECT_EQ(niceStep(1.49), 1.0);
  EXPECT_EQ(niceStep(1.5), 2.0);
  EXPECT_EQ(niceStep(3.49), 2.0);
  EXPECT_EQ(niceStep(3.5), 5.0);
  EXPECT_EQ(niceStep(7.49), 5.0);
  EXPECT_EQ(niceStep(7.5), 10.0);
  EXPECT_EQ(niceStep(9.99), 10.0);
  EXPECT_DOUBLE_EQ(niceStep(0.07), 0.05);
  EXPECT_DOUBLE_EQ(niceStep(240.0), 200.0);
}

TEST(NiceNumbers, NiceStepGivesTheSameDoublesAsTheThresholds) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> decades(-12.0, 12.0);
  for (int k = 0; k < 20000; ++k) {
    const double raw = std::pow(10.0, decades(rng));
    EXPECT_EQ(niceStep(raw), nearestByThresholds(raw)) << raw;
  }
  for (int e = -12; e <= 12; ++e)
    for (const double m : {1.0, 1.5, 2.0, 3.5, 5.0, 7.5, 9.999999})
      for (const double raw : {m * std::pow(10.0, e), std::nextafter(m * std::pow(10.0, e), 0.0)})
        EXPECT_EQ(niceStep(raw), nearestByThresholds(raw)) << raw;
}

TEST(NiceNumbers, MultiplesComeFromIntegers) {
  EXPECT_EQ(niceMultiple(3, 1, -1), 0.3);
  EXPECT_EQ(niceMultiple(-3, 5, -2), -0.15);
  EXPECT_EQ(niceMultiple(7, 2, 2), 1400.0);
  EXPECT_EQ(niceMultiple(0, 5, -3), 0.0);
  EXPECT_EQ(niceMultiple(1, 2, 0), 2.0);
}

TEST(NiceNumbers, CoverOfTheUnitRangeIsSixTicksOf0point2) {
  const NiceCover c = niceCover(0.0, 1.0, 8);
  EXPECT_EQ(c.step.mantissa, 2);
  EXPECT_EQ(c.step.exponent, -1);
  EXPECT_EQ(c.first, 0);
  EXPECT_EQ(c.last, 5);
  const NiceCover pi = niceCover(-3.14159, 3.14159, 8);
  EXPECT_EQ(pi.step.mantissa, 2);
  EXPECT_EQ(pi.step.exponent, 0);
  EXPECT_EQ(pi.first, -2);
  EXPECT_EQ(pi.last, 2);
}

TEST(NiceNumbers, CoverIsTheSmallestRungWithFewEnoughMultiples) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<int> e(-6, 6), n(2, 12);
  for (int k = 0; k < 5000; ++k) {
    const double scale = std::pow(10.0, e(rng));
    double lo = u(rng) * scale, hi = u(rng) * scale;
    if (lo > hi) std::swap(lo, hi);
    if (!(lo < hi)) continue;
    const int max_count = n(rng);
    const NiceCover c = niceCover(lo, hi, max_count);
    SCOPED_TRACE(testing::Message() << "[" << lo << ", " << hi << "], at most " << max_count);
    EXPECT_TRUE(c.step.mantissa == 1 || c.step.mantissa == 2 || c.step.mantissa == 5);
    EXPECT_EQ(c.last - c.first + 1, count(c.step, lo, hi));
    EXPECT_LE(c.last - c.first + 1, max_count);
    EXPECT_GT(count(below(c.step), lo, hi), max_count);
    const double step = niceMultiple(1, c.step.mantissa, c.step.exponent);
    EXPECT_LE(niceMultiple(c.first, c.step.mantissa, c.step.exponent), lo + 1e-9 * step);
    EXPECT_GE(niceMultiple(c.last, c.step.mantissa, c.step.exponent), hi - 1e-9 * step);
  }
}

}  // namespace
}  // namespace kinviz::render
