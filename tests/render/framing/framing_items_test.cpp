// The framing items of a draw list (render/framing/framing_items.hpp) cover what the finished
// picture draws: projected with the list's own camera, their boxes are the ink of the finished
// items (crop.hpp's contentBox) to within a pixel, labels with their laid-out text and halo.

#include "render/framing/framing_items.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "render/finish/picture.hpp"
#include "render/framing/crop.hpp"

namespace kinviz::render {
namespace {

Box2 projectedBox(const DrawList& list, const std::vector<FramingItem>& items) {
  Box2 b{INFINITY, INFINITY, -INFINITY, -INFINITY};
  for (const FramingItem& it : items) {
    const Eigen::Vector3f p = list.camera.project(it.world, list.width, list.height);
    b.x0 = std::min(b.x0, p.x() + it.px.x0);
    b.y0 = std::min(b.y0, p.y() + it.px.y0);
    b.x1 = std::max(b.x1, p.x() + it.px.x1);
    b.y1 = std::max(b.y1, p.y() + it.px.y1);
  }
  return b;
}

DrawList emptyList() {
  DrawList list;
  list.width = 400;
  list.height = 300;
  list.scale = 1.5f;
  list.camera.half_height = 5.0f;  // 30 px per unit, origin at the centre
  return list;
}

// The items' box and the finished ink agree within tol pixels on every side.
void expectSameBox(const DrawList& unfinished, float tol, const char* what) {
  FramingCollector collector(&defaultFonts());
  collector.add(unfinished);
  const Box2 items = projectedBox(unfinished, collector.items());
  DrawList list = unfinished;
  finishPicture(list);
  const std::optional<Box2> ink = contentBox(list);
  ASSERT_TRUE(ink) << what;
  EXPECT_NEAR(items.x0, ink->x0, tol) << what;
  EXPECT_NEAR(items.y0, ink->y0, tol) << what;
  EXPECT_NEAR(items.x1, ink->x1, tol) << what;
  EXPECT_NEAR(items.y1, ink->y1, tol) << what;
}

TEST(FramingItems, ArrowsCoverTheirShaftHeadAndOutline) {
  for (const bool double_head : {false, true}) {
    DrawList list = emptyList();
    Arrow a;
    a.tail = {-2, -1, 0};
    a.head = {1, 2, 0};
    a.width_px = 3;
    a.head_px = 14;
    a.double_head = double_head;
    list.arrows.push_back(a);
    expectSameBox(list, 0.01f, double_head ? "double arrow" : "arrow");
  }
}

TEST(FramingItems, MarkersAndLinesCoverTheirStrokes) {
  for (const MarkerShape shape :
       {MarkerShape::Dot, MarkerShape::Circle, MarkerShape::Cross, MarkerShape::Icr}) {
    DrawList list = emptyList();
    Marker m;
    m.position = {1, 1, 0};
    m.shape = shape;
    m.size_px = 16;
    list.markers.push_back(m);
    expectSameBox(list, 0.01f, "marker");
  }
  DrawList list = emptyList();
  Polyline l;
  l.points = {{-3, 0, 0}, {0, 2, 0}, {2, -1, 0}};
  l.width_px = 4;
  list.polylines.push_back(l);
  // The items grow the stroke by half a pixel (anti-aliasing).
  expectSameBox(list, 0.76f, "polyline");
  // A backdrop line is no content.
  list.polylines[0].backdrop = true;
  FramingCollector collector(nullptr);
  collector.add(list);
  EXPECT_TRUE(collector.items().empty());
}

TEST(FramingItems, LabelsCoverTheirLaidOutTextAndHaloAtTheirOffset) {
  DrawList list = emptyList();
  Text t;
  t.spans = {{"v", Script::Normal, true, false}, {"Q'", Script::Subscript, false, false}};
  t.anchor = {2, -1, 0};
  t.offset_px = {14, 24};
  t.size_px = 21;
  t.align = Align::Left;
  list.texts.push_back(t);
  // The item is the ink box grown by the halo and one pixel, as the finishing pass keeps it.
  expectSameBox(list, 1.01f, "label");
  // The same text twice is laid out once and gives the same box at its own anchor.
  list.texts.push_back(t);
  list.texts.back().anchor = {-2, 1, 0};
  FramingCollector collector(&defaultFonts());
  collector.add(list);
  ASSERT_EQ(collector.items().size(), 2u);
  const Box2 a = collector.items()[0].px, b = collector.items()[1].px;
  EXPECT_EQ(std::tie(a.x0, a.y0, a.x1, a.y1), std::tie(b.x0, b.y0, b.x1, b.y1));
  // Screen-space texts (the legend) are left out.
  list.texts[1].screen_space = true;
  FramingCollector legend(&defaultFonts());
  legend.add(list);
  EXPECT_EQ(legend.items().size(), 1u);
}

TEST(FramingItems, RoundSolidsCoverTheirSilhouette) {
  // A sphere of radius 2 at (1, 0, 0): the disc of 60 px radius around (230, 150), with the
  // outline (1.5 px at scale 1.5).
  DrawList list = emptyList();
  Mesh ball;
  ball.shape = Shape::Sphere;
  ball.size = {2, 2, 2};
  ball.pose.translation() = Eigen::Vector3f(1, 0, 0);
  list.meshes.push_back(ball);
  FramingCollector collector(nullptr);
  collector.add(list);
  const Box2 b = projectedBox(list, collector.items());
  const float r = 60 + 2.25f;
  EXPECT_NEAR(b.x0, 230 - r, 1e-3f);
  EXPECT_NEAR(b.x1, 230 + r, 1e-3f);
  EXPECT_NEAR(b.y0, 150 - r, 1e-3f);
  EXPECT_NEAR(b.y1, 150 + r, 1e-3f);
  // A cylinder seen along its axis: its rim, within the sampling of the circle.
  list.meshes[0].shape = Shape::Cylinder;
  list.meshes[0].size = {2, 2, 1};
  FramingCollector rim(nullptr);
  rim.add(list);
  const Box2 c = projectedBox(list, rim.items());
  EXPECT_NEAR(c.x1 - c.x0, 2 * r, 0.01f * r);
  EXPECT_NEAR(c.y1 - c.y0, 2 * r, 0.01f * r);
}

}  // namespace
}  // namespace kinviz::render
