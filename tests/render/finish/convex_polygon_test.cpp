#include "render/finish/convex_polygon.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace kinviz::render {
namespace {

Box2 box(float x, float y, float w = 40, float h = 20) {
  return {x, y, x + w, y + h};
}

TEST(ConvexHull, KeepsTheOutlineAndCoveredAreaClipsItToTheBox) {
  // A square with a point inside and one on an edge: the hull is the four corners.
  const std::vector<Eigen::Vector2f> hull =
      convexHull({{0, 0}, {10, 0}, {10, 10}, {0, 10}, {5, 5}, {5, 0}});
  EXPECT_EQ(hull.size(), 4u);
  EXPECT_FLOAT_EQ(coveredArea(box(-5, -5, 10, 10), hull), 25.0f);  // a corner
  EXPECT_FLOAT_EQ(coveredArea(box(2, 2, 4, 4), hull), 16.0f);      // inside
  EXPECT_FLOAT_EQ(coveredArea(box(20, 20), hull), 0.0f);           // apart
  // A diamond: the box over its right half covers half of it.
  const auto diamond = convexHull({{0, -10}, {10, 0}, {0, 10}, {-10, 0}});
  EXPECT_NEAR(coveredArea(box(0, -20, 40, 40), diamond), 100.0f, 1e-3f);
}

TEST(BoxMeetsPolygon, SeparatesByTheBoxsAndThePolygonsAxes) {
  const std::vector<Eigen::Vector2f> diamond = {{0, -10}, {10, 0}, {0, 10}, {-10, 0}};
  EXPECT_TRUE(boxMeetsPolygon(box(-2, -2, 4, 4), diamond));  // inside
  EXPECT_TRUE(boxMeetsPolygon(box(5, -1, 10, 2), diamond));  // across the right corner
  // Beside the diamond's upper-right edge, inside its bounds: apart only along the edge's normal.
  EXPECT_FALSE(boxMeetsPolygon(box(6, -9, 3, 3), diamond));
  EXPECT_FALSE(boxMeetsPolygon(box(20, 0, 4, 4), diamond));
  EXPECT_TRUE(boxMeetsPolygon(box(10, -1, 4, 2), diamond));  // touching the corner
  // A segment (two points) across the box, and one beside it.
  EXPECT_TRUE(boxMeetsPolygon(box(0, 0, 10, 10), {{-5, 5}, {15, 6}}));
  EXPECT_FALSE(boxMeetsPolygon(box(0, 0, 10, 10), {{-6, 5}, {5, -6}}));
}

TEST(BoxToPolygon, IsZeroWhenTheyMeetElseTheGap) {
  const std::vector<Eigen::Vector2f> square = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  EXPECT_FLOAT_EQ(boxToPolygon(box(5, 5, 2, 2), square), 0.0f);
  EXPECT_NEAR(boxToPolygon(box(13, 2, 4, 4), square), 3.0f, 1e-5f);   // to the right
  EXPECT_NEAR(boxToPolygon(box(13, 14, 4, 4), square), 5.0f, 1e-5f);  // off a corner: 3, 4
  const std::vector<Eigen::Vector2f> diamond = {{0, -10}, {10, 0}, {0, 10}, {-10, 0}};
  // The box's corner (10, -10) is 10 / sqrt 2 from the edge x + (-y) = 10.
  EXPECT_NEAR(boxToPolygon(box(10, -14, 4, 4), diamond), 10.0f / std::sqrt(2.0f), 1e-4f);
}

TEST(GrownPolygon, HoldsTheDiscOfTheMarginRoundEveryPoint) {
  const std::vector<Eigen::Vector2f> triangle = {{0, 0}, {20, 0}, {10, 15}};
  const std::vector<Eigen::Vector2f> grown = grownPolygon(triangle, 3.0f);
  for (int k = 0; k < 64; ++k) {
    const float a = 2.0f * 3.14159265f * float(k) / 64.0f;
    for (const Eigen::Vector2f& q : triangle) {
      const Eigen::Vector2f p = q + 2.99f * Eigen::Vector2f(std::cos(a), std::sin(a));
      EXPECT_TRUE(boxMeetsPolygon({p.x(), p.y(), p.x(), p.y()}, grown)) << p.transpose();
    }
  }
  // ... and not much more: 3.5 px beyond the bottom edge is outside.
  EXPECT_FALSE(boxMeetsPolygon({10, -3.5f, 10, -3.5f}, grown));
}

TEST(ThickSegmentAndDisc, CoverTheStrokeAndTheDisc) {
  const auto s = thickSegment({0, 0}, {10, 0}, 2.0f);
  EXPECT_TRUE(boxMeetsPolygon({5, 1.9f, 5, 1.9f}, s));
  EXPECT_TRUE(boxMeetsPolygon({11.9f, 0, 11.9f, 0}, s));  // the squared end
  EXPECT_FALSE(boxMeetsPolygon({5, 2.1f, 5, 2.1f}, s));
  const auto d = discPolygon({0, 0}, 5.0f);
  for (int k = 0; k < 32; ++k) {
    const float a = 2.0f * 3.14159265f * float(k) / 32.0f;
    const Eigen::Vector2f p = 4.99f * Eigen::Vector2f(std::cos(a), std::sin(a));
    EXPECT_TRUE(boxMeetsPolygon({p.x(), p.y(), p.x(), p.y()}, d));
  }
  EXPECT_FALSE(boxMeetsPolygon({5.3f, 0, 5.3f, 0}, d));
  const Box2 b = boundsOf(d);
  EXPECT_NEAR(b.x0, -5.0f / std::cos(3.14159265f / 12.0f), 1e-4f);
}

}  // namespace
}  // namespace kinviz::render
