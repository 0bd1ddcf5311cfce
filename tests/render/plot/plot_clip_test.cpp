#include "render/plot/plot_clip.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace kinviz::render {
namespace {

const DataRect kUnit{0.0, 1.0, 0.0, 1.0};

TEST(PlotClip, PointsInsideAreKeptAsTheyAre) {
  const std::vector<double> x = {0.0, 0.25, 0.5, 1.0}, y = {0.0, 0.3, 1.0, 0.7};
  const auto runs = clipSeries(x, y, kUnit);
  ASSERT_EQ(runs.size(), 1u);
  ASSERT_EQ(runs[0].size(), 4u);
  for (std::size_t k = 0; k < x.size(); ++k) {
    EXPECT_EQ(runs[0][k].x(), x[k]);  // exactly: the edges count as inside
    EXPECT_EQ(runs[0][k].y(), y[k]);
  }
}

// A series that leaves the rectangle through the top and comes back: two runs, cut where the
// segments cross y = 1.
TEST(PlotClip, ASegmentThatCrossesAnEdgeIsCutThere) {
  const std::vector<double> x = {0.0, 0.2, 0.4, 0.6, 0.8}, y = {0.5, 0.9, 1.3, 0.9, 0.5};
  const auto runs = clipSeries(x, y, kUnit);
  ASSERT_EQ(runs.size(), 2u);
  ASSERT_EQ(runs[0].size(), 3u);
  EXPECT_NEAR(runs[0][2].x(), 0.25, 1e-8);
  EXPECT_NEAR(runs[0][2].y(), 1.0, 1e-8);
  ASSERT_EQ(runs[1].size(), 3u);
  EXPECT_NEAR(runs[1][0].x(), 0.55, 1e-8);
  EXPECT_NEAR(runs[1][0].y(), 1.0, 1e-8);
  EXPECT_EQ(runs[1][2].x(), 0.8);
  // A segment that passes through the rectangle with both ends outside keeps its middle.
  const auto through = clipSeries({-1.0, 2.0}, {0.5, 0.5}, kUnit);
  ASSERT_EQ(through.size(), 1u);
  EXPECT_NEAR(through[0][0].x(), 0.0, 1e-8);
  EXPECT_NEAR(through[0][1].x(), 1.0, 1e-8);
  // One wholly outside is left out.
  EXPECT_TRUE(clipSeries({-1.0, -0.5}, {0.5, 0.5}, kUnit).empty());
}

TEST(PlotClip, AMissingValueEndsARun) {
  const auto runs =
      clipSeries({0.1, 0.2, 0.3, 0.4, 0.5, 0.6}, {0.1, 0.2, NAN, 0.4, 0.5, 0.6}, kUnit);
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[0].size(), 2u);
  EXPECT_EQ(runs[1].size(), 3u);
  // A lone point is no line.
  EXPECT_TRUE(clipSeries({0.1, 0.2}, {0.1, NAN}, kUnit).empty());
}

}  // namespace
}  // namespace kinviz::render
