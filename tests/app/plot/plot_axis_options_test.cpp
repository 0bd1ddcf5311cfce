#include "app/plot/plot_axis_options.hpp"

#include <gtest/gtest.h>

#include <numbers>

namespace kinviz {
namespace {

// The message of the UsageError `f` throws ("" when it throws none).
template <typename F>
std::string usageError(F&& f) {
  try {
    f();
  } catch (const UsageError& e) {
    return e.what();
  }
  return "";
}

TEST(PlotAxisOptions, RangesAreNumbersOrMultiplesOfPi) {
  const double pi = std::numbers::pi;
  const render::PlotRange a = parsePlotRange("-1.5:2", "yrange");
  EXPECT_EQ(a.lo, -1.5);
  EXPECT_EQ(a.hi, 2.0);
  const render::PlotRange b = parsePlotRange("-pi:pi", "xrange");
  EXPECT_EQ(b.lo, -pi);
  EXPECT_EQ(b.hi, pi);
  const render::PlotRange c = parsePlotRange("pi/2:3pi/2", "xrange");
  EXPECT_EQ(c.lo, pi / 2);  // exactly the ticks' k pi/2
  EXPECT_EQ(c.hi, 3 * (pi / 2));
  EXPECT_EQ(parsePlotRange("0:2pi", "xrange").hi, 2 * pi);
  EXPECT_EQ(parsePlotRange("0:1.5pi", "xrange").hi, 1.5 * pi);
  EXPECT_EQ(parsePlotRange("0:360", "xrange").hi, 360.0);
}

TEST(PlotAxisOptions, BadRangesNameTheirOption) {
  for (const std::string bad : {"1", "1:2:3", "a:1", "0:pi/0", "0:2pie", "0:", ":1", "0:inf"})
    EXPECT_EQ(usageError([&] {
                parsePlotRange(bad, "xrange");
              }).rfind("option --xrange: '" + bad + "' is not a range, expected A:B with A < B", 0),
              0u)
        << bad;
  EXPECT_EQ(usageError([] {
              parsePlotRange("2:1", "plot-yrange");
            }).rfind("option --plot-yrange: '2:1' does not end after it starts", 0),
            0u);
  EXPECT_NE(usageError([] { parsePlotRange("1:1", "yrange"); }), "");
}

TEST(PlotAxisOptions, TheOptionsOfAPrefixAreReadAndChecked) {
  Args args("kinviz render SCENE");
  declarePlotAxisOptions(args, "plot-");
  args.parse({"--plot-units", "deg", "--plot-xlabel", "theta_2", "--plot-ylabel", "",
              "--plot-yrange", "-90:90"});
  const PlotAxisOptions o = plotAxisOptions(args, "plot-");
  EXPECT_EQ(o.angles, AngleUnit::Degree);
  EXPECT_EQ(o.x.label, "theta_2");
  EXPECT_EQ(o.y.label, "");
  EXPECT_FALSE(o.x.range);
  ASSERT_TRUE(o.y.range);
  EXPECT_EQ(o.y.range->lo, -90.0);
  EXPECT_EQ(o.first_given, "plot-units");
  Args none("kinviz plot SCENE");
  declarePlotAxisOptions(none, "");
  none.parse({});
  const PlotAxisOptions d = plotAxisOptions(none, "");
  EXPECT_EQ(d.angles, AngleUnit::Radian);
  EXPECT_FALSE(d.x.label);
  EXPECT_EQ(d.first_given, "");
}

TEST(PlotAxisOptions, BadUnitsAndLabelsNameTheirOption) {
  Args args("kinviz plot SCENE");
  declarePlotAxisOptions(args, "");
  args.parse({"--units", "grad"});
  EXPECT_EQ(usageError([&] { plotAxisOptions(args, ""); }),
            "option --units: 'grad' is not a unit of angles, expected deg or rad");
  Args label("kinviz plot SCENE");
  declarePlotAxisOptions(label, "");
  label.parse({"--ylabel", "v_{Q"});
  EXPECT_EQ(usageError([&] {
              plotAxisOptions(label, "");
            }).rfind("option --ylabel: 'v_{Q': '{' opens a group that is not closed", 0),
            0u);
}

}  // namespace
}  // namespace kinviz
