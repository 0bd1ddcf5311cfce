#include "render/view/construction_line.hpp"

#include <gtest/gtest.h>

namespace kinviz::render {
namespace {

TEST(ConstructionLine, RunsFromPastTheCentreThroughThePointAndPastIt) {
  const Eigen::Vector3f centre(1, 2, 0), point(1, 5, 0);
  const float px = 0.01f;  // world units per pixel
  const Polyline l = icrConstructionLine(centre, point, {1, 0, 0, 1}, px);
  ASSERT_EQ(l.points.size(), 2u);
  EXPECT_NEAR(l.points[0].y(), 2.0f - kPastCentrePx * px, 1e-5f);
  EXPECT_NEAR(l.points[1].y(), 5.0f + kPastPointPx * px, 1e-5f);
  EXPECT_FLOAT_EQ(l.points[0].x(), 1.0f);
  EXPECT_FLOAT_EQ(l.points[1].x(), 1.0f);
  EXPECT_TRUE(l.dashed);
  EXPECT_FLOAT_EQ(l.width_px, kConstructionWidthPx);
  EXPECT_FLOAT_EQ(l.color.a, kConstructionAlpha);
  EXPECT_FLOAT_EQ(l.color.r, 1.0f);
}

TEST(ConstructionLine, APointAtTheCentreHasNoLine) {
  const Eigen::Vector3f c(0, 0, 0);
  EXPECT_TRUE(icrConstructionLine(c, c, {}, 0.01f).points.empty());
  EXPECT_TRUE(icrConstructionLine(c, {0.005f, 0, 0}, {}, 0.01f).points.empty());
  EXPECT_EQ(icrConstructionLine(c, {0.05f, 0, 0}, {}, 0.01f).points.size(), 2u);
}

}  // namespace
}  // namespace kinviz::render
