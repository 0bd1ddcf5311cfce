#include "app/plot/plot_units.hpp"

#include <gtest/gtest.h>

#include <numbers>
#include <random>

namespace kinviz {
namespace {

TEST(PlotUnits, DegreesAreExactlyQTimes180OverPi) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-20.0, 20.0);
  for (int k = 0; k < 1000; ++k) {
    const double q = u(rng);
    EXPECT_EQ(radiansToDegrees(q), q * 180.0 / std::numbers::pi) << q;
  }
  EXPECT_EQ(radiansToDegrees(std::numbers::pi), 180.0);
  EXPECT_EQ(radiansToDegrees(std::numbers::pi / 2), 90.0);
  EXPECT_EQ(radiansToDegrees(0.0), 0.0);
}

TEST(PlotUnits, AngleUnitsAreWrittenAsIso80000WritesThem) {
  EXPECT_EQ(shownAngleUnit("rad", AngleUnit::Degree), "°");
  EXPECT_EQ(shownAngleUnit("rad/s", AngleUnit::Degree), "°/s");
  EXPECT_EQ(shownAngleUnit("rad/s²", AngleUnit::Degree), "°/s²");
  EXPECT_EQ(shownAngleUnit("rad/s", AngleUnit::Radian), "rad/s");
  // Not angles: unchanged.
  EXPECT_EQ(shownAngleUnit("m", AngleUnit::Degree), "m");
  EXPECT_EQ(shownAngleUnit("m/rad", AngleUnit::Degree), "m/rad");
  EXPECT_EQ(shownAngleUnit("N m", AngleUnit::Degree), "N m");
  EXPECT_TRUE(isAngleUnit("rad/s²"));
  EXPECT_FALSE(isAngleUnit("m/rad"));
  EXPECT_EQ(parseAngleUnit("deg"), AngleUnit::Degree);
  EXPECT_EQ(parseAngleUnit("rad"), AngleUnit::Radian);
  EXPECT_FALSE(parseAngleUnit("degrees"));
  EXPECT_FALSE(parseAngleUnit("°"));
}

}  // namespace
}  // namespace kinviz
