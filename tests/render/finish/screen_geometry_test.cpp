// The screen geometry every backend draws from (no GL): arrows as one outline polygon, dashes,
// markers, solids' footprints and shaded triangles, and the distance from a label to its item.

#include "render/finish/screen_geometry.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/render/orthographic_picture.hpp"

namespace kinviz::render {
namespace {

TEST(ScreenGeometry, ProjectsTheOriginToTheCentreAndYUpToPixelsUp) {
  const Projector p(orthographicPicture(400, 300));
  const ScreenPoint o = p.project({0, 0, 0}), up = p.project({0, 1, 0});
  ASSERT_TRUE(o.valid);
  EXPECT_NEAR(o.px.x(), 200.0f, 1e-3f);
  EXPECT_NEAR(o.px.y(), 150.0f, 1e-3f);
  EXPECT_NEAR(up.px.y(), 50.0f, 1e-3f);
}

TEST(ScreenGeometry, AnArrowIsOnePolygonFromTailToTip) {
  const Projector p(orthographicPicture(400, 300));
  Arrow a;
  a.tail = {0, 0, 0};
  a.head = {1, 0, 0};
  a.width_px = 4;
  a.head_px = 14;
  const ScreenArrow s = screenArrow(a, p);
  ASSERT_TRUE(s.visible);
  EXPECT_NEAR(s.length, 100.0f, 1e-3f);
  EXPECT_NEAR(s.head_length, 14.0f, 1e-4f);
  EXPECT_NEAR(s.shaft_half_width, 2.0f, 1e-4f);
  ASSERT_EQ(s.outline.size(), 7u);
  // The tip is the polygon's middle vertex; every vertex lies within the arrow's extent.
  EXPECT_NEAR((s.outline[3] - s.tip).norm(), 0.0f, 1e-3f);
  for (const Eigen::Vector2f& q : s.outline) {
    EXPECT_GE(q.x(), 200.0f - 1e-3f);
    EXPECT_LE(q.x(), 300.0f + 1e-3f);
    EXPECT_LE(std::abs(q.y() - 150.0f), s.head_half_width + 1e-3f);
  }
  a.double_head = true;
  EXPECT_EQ(screenArrow(a, p).outline.size(), 11u);
  a.head = a.tail;
  EXPECT_FALSE(screenArrow(a, p).visible) << "a zero arrow draws nothing";
}

TEST(ScreenGeometry, DashesAlternateOnAndOffAlongTheLine) {
  const Projector p(orthographicPicture(400, 300));
  Polyline l;
  l.points = {{-1, 0, 0}, {0, 0, 0}, {1, 0, 0}};  // 200 px
  l.dashed = true;
  l.dash_px = 10;
  const ScreenPolyline s = screenPolyline(l, p);
  ASSERT_EQ(s.runs.size(), 1u);
  EXPECT_NEAR(s.length, 200.0f, 1e-3f);
  const auto pieces = dashes(s);
  ASSERT_EQ(pieces.size(), 10u);
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    EXPECT_NEAR(pieces[i].along.front(), 20.0f * float(i), 1e-3f);
    EXPECT_NEAR(pieces[i].along.back() - pieces[i].along.front(), 10.0f, 1e-3f);
  }
  l.dashed = false;
  EXPECT_EQ(dashes(screenPolyline(l, p)).size(), 1u) << "a solid line is its run";
}

TEST(ScreenGeometry, AMarkerHasItsPixelSizeAtAnyScale) {
  DrawList list = orthographicPicture(400, 300);
  list.scale = 2.0f;
  Marker m;
  m.size_px = 8;
  const ScreenMarker s = screenMarker(m, Projector(list));
  ASSERT_TRUE(s.visible);
  EXPECT_NEAR(s.radius, 8.0f, 1e-4f);
  EXPECT_NEAR(s.outline_px, 2.0f, 1e-4f);
}

TEST(ScreenGeometry, ABoxFacingTheEyeShowsItsFrontFaceOnly) {
  const DrawList list = orthographicPicture(400, 300);
  const Projector p(list);
  Mesh box;
  box.shape = Shape::Box;
  box.size = {1, 1, 1};
  box.color = {0.5f, 0.5f, 1.0f, 1.0f};
  const ScreenSolid footprint = screenSolid(box, p);
  EXPECT_EQ(footprint.hull.size(), 4u);
  float area = 0;
  for (std::size_t i = 0; i < footprint.hull.size(); ++i) {
    const Eigen::Vector2f& a = footprint.hull[i];
    const Eigen::Vector2f& b = footprint.hull[(i + 1) % footprint.hull.size()];
    area += 0.5f * (a.x() * b.y() - b.x() * a.y());
  }
  EXPECT_NEAR(std::abs(area), 100.0f * 100.0f, 1.0f) << "the front face, 100 x 100 px";
}

TEST(ScreenGeometry, DistanceFromALabelBoxToItsItem) {
  FinishedPicture f;
  ScreenMarker m;
  m.visible = true;
  m.centre = {100, 100};
  m.radius = 5;
  f.markers.push_back(m);
  EXPECT_NEAR(distanceToItem({110, 90, 130, 110}, f, {ItemKind::Marker, 0}), 5.0f, 1e-4f);
  EXPECT_EQ(distanceToItem({90, 90, 110, 110}, f, {ItemKind::Marker, 0}), 0.0f);
  EXPECT_TRUE(std::isinf(distanceToItem({0, 0, 1, 1}, f, {ItemKind::None, -1})));
  EXPECT_TRUE(std::isinf(distanceToItem({0, 0, 1, 1}, f, {ItemKind::Arrow, 3})));
}

}  // namespace
}  // namespace kinviz::render
