#include "render/finish/backdrop_gaps.hpp"

#include <gtest/gtest.h>

#include "render/finish/picture.hpp"
#include "render/finish/screen_geometry.hpp"

namespace kinviz::render {
namespace {

TEST(BackdropGaps, SegmentThroughABoxKeepsBothEnds) {
  const Box2 box{10, -5, 20, 5};
  const auto out = outsideBox({0, 0}, {40, 0}, box);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_FLOAT_EQ(out[0].first, 0.0f);
  EXPECT_FLOAT_EQ(out[0].second, 0.25f);
  EXPECT_FLOAT_EQ(out[1].first, 0.5f);
  EXPECT_FLOAT_EQ(out[1].second, 1.0f);
  // Missing the box: all of it; inside: nothing; ending inside: the part before.
  EXPECT_EQ(outsideBox({0, 10}, {40, 10}, box).size(), 1u);
  EXPECT_TRUE(outsideBox({12, 0}, {18, 0}, box).empty());
  const auto before = outsideBox({0, 0}, {15, 0}, box);
  ASSERT_EQ(before.size(), 1u);
  EXPECT_NEAR(before[0].second, 10.0f / 15.0f, 1e-6f);
}

// A screen-space label over a horizontal grid line: the line is cut around the label's ink (plus
// the gap), depth and distance along the line kept.
TEST(BackdropGaps, GridGivesWayUnderALabel) {
  DrawList list;
  list.width = 400;
  list.height = 200;
  list.camera.half_height = 100;  // one world unit per pixel, origin at the centre
  for (const bool backdrop : {true, false}) {
    Polyline l;
    l.points = {{-200, 0, 0}, {200, 0, 0}};
    l.backdrop = backdrop;
    list.polylines.push_back(l);
  }
  Text t;
  t.spans = {{"instantaneous centre of rotation"}};
  t.screen_space = true;
  t.anchor = {40, 104, 0};  // baseline just under the line at y = 100 px
  list.texts.push_back(t);
  finishPicture(list);
  ASSERT_EQ(list.finished.labels.size(), 1u);
  const Box2 ink = list.finished.labels[0].ink;
  ASSERT_LT(ink.y0, 100.0f);
  ASSERT_GT(ink.y1, 100.0f);
  const ScreenPolyline& grid = list.finished.polylines[0];
  ASSERT_EQ(grid.runs.size(), 2u);
  EXPECT_NEAR(grid.runs[0].px.back().x(), ink.x0 - 3.0f - grid.half_width, 0.01f);
  EXPECT_NEAR(grid.runs[1].px.front().x(), ink.x1 + 3.0f + grid.half_width, 0.01f);
  EXPECT_NEAR(grid.runs[1].along.front(), grid.runs[1].px.front().x(), 0.01f);
  // Any other line (a trace, an ICR construction line) gives way under the legend too.
  EXPECT_EQ(list.finished.polylines[1].runs.size(), 2u);
}

// Under a label on the picture (a point's name), only the grid is cut: a trace or a
// construction line through it stays whole. (Placement keeps a label off such a line; here the
// label is put back across both lines and the cut done again.)
TEST(BackdropGaps, OnlyTheGridGivesWayUnderAWorldLabel) {
  DrawList list;
  list.width = 400;
  list.height = 200;
  list.camera.half_height = 100;
  for (const bool backdrop : {true, false}) {
    Polyline l;
    l.points = {{-200, 0, 0}, {200, 0, 0}};
    l.backdrop = backdrop;
    list.polylines.push_back(l);
  }
  Text t;
  t.spans = {{"P"}};
  t.anchor = {0, 0, 0};
  t.offset_px = {0, 6};
  list.texts.push_back(t);
  finishPicture(list);
  ASSERT_EQ(list.finished.labels.size(), 1u);
  FinishedLabel& label = list.finished.labels[0];
  const float h = label.ink.y1 - label.ink.y0;
  label.ink.y0 = 100.0f - 0.5f * h, label.ink.y1 = 100.0f + 0.5f * h;
  const Projector p(list);
  for (std::size_t k = 0; k < 2; ++k)
    list.finished.polylines[k] = screenPolyline(list.polylines[k], p);
  cutBackdropUnderLabels(list, 3.0f);
  const Box2 ink = label.ink;
  ASSERT_LT(ink.y0, 100.0f);
  ASSERT_GT(ink.y1, 100.0f);
  EXPECT_EQ(list.finished.polylines[0].runs.size(), 2u);
  EXPECT_EQ(list.finished.polylines[1].runs.size(), 1u);
}

}  // namespace
}  // namespace kinviz::render
