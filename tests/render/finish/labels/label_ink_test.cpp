#include "render/finish/labels/label_ink.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "render/finish/picture.hpp"
#include "tests/render/orthographic_picture.hpp"

namespace kinviz::render {
namespace {

// 400 x 300 px, 100 px per world unit, the world origin at (200, 150).
DrawList picture() {
  return orthographicPicture(400, 300);
}

std::vector<InkPiece> inkOf(DrawList& list) {
  finishPicture(list);
  return pictureInk(list, Projector(list));
}

bool inked(const std::vector<InkPiece>& ink, float x, float y, bool soft = false) {
  return std::any_of(ink.begin(), ink.end(), [&](const InkPiece& p) {
    return p.soft == soft && boxMeetsInk({x, y, x, y}, p);
  });
}

TEST(PictureInk, AnArrowIsItsShaftAndHeadWithTheOutline) {
  DrawList list = picture();
  Arrow a;
  a.tail = {-1, 0, 0};
  a.head = {1, 0, 0};  // (100, 150) to (300, 150), 3 px wide, a 14 px head
  list.arrows.push_back(a);
  const std::vector<InkPiece> ink = inkOf(list);
  ASSERT_FALSE(ink.empty());
  for (const InkPiece& p : ink) EXPECT_EQ(p.item, (ItemRef{ItemKind::Arrow, 0}));
  EXPECT_TRUE(inked(ink, 150, 151.5f));  // the shaft
  EXPECT_TRUE(inked(ink, 150, 152.9f));  // its outline
  EXPECT_FALSE(inked(ink, 150, 154.0f));
  EXPECT_TRUE(inked(ink, 293, 154.0f));  // the head, wider
  EXPECT_FALSE(inked(ink, 303, 150.0f));
}

TEST(PictureInk, LinesButTheGroundGridsThinLinesAndAFadingTracesStart) {
  DrawList list = picture();
  Polyline line;
  line.points = {{-1, 0.5f, 0}, {1, 0.5f, 0}};  // y = 100
  list.polylines.push_back(line);
  Polyline trace = line;
  trace.points = {{-1, -0.5f, 0}, {-0.9f, -0.5f, 0}, {1, -0.5f, 0}};  // y = 200
  trace.fade = true;
  list.polylines.push_back(trace);
  Polyline grid = line;
  grid.points = {{-1, 1, 0}, {1, 1, 0}};  // y = 50
  grid.backdrop = true;
  grid.width_px = 1.0f;
  list.polylines.push_back(grid);
  Polyline axis = grid;
  axis.points = {{-1, -1, 0}, {1, -1, 0}};  // y = 250
  axis.width_px = 1.6f;
  list.polylines.push_back(axis);
  const std::vector<InkPiece> ink = inkOf(list);
  EXPECT_TRUE(inked(ink, 200, 101));
  EXPECT_FALSE(inked(ink, 200, 102));
  EXPECT_TRUE(inked(ink, 250, 200));
  EXPECT_FALSE(inked(ink, 105, 200));  // the trace's first tenth: nearly transparent
  EXPECT_FALSE(inked(ink, 200, 50));   // a grid line
  EXPECT_TRUE(inked(ink, 200, 250));   // the grid's axis
}

TEST(PictureInk, AnIcrMarkerReachesToItsCrossAndASolidIsItsEdgeAndItsFace) {
  DrawList list = picture();
  Marker m;
  m.shape = MarkerShape::Icr;
  m.size_px = 16;  // radius 8, the cross to 10.4 px
  list.markers.push_back(m);
  Mesh box;
  box.shape = Shape::Box;
  box.size = {1.0f, 1.0f, 0.1f};
  box.pose.translation() = Eigen::Vector3f(1.2f, 0, 0);  // x 270 .. 370, y 100 .. 200
  list.meshes.push_back(box);
  const std::vector<InkPiece> ink = inkOf(list);
  EXPECT_TRUE(inked(ink, 210, 150));
  EXPECT_FALSE(inked(ink, 200 + 7, 150 + 7));  // between the cross's arms, outside the ring
  EXPECT_TRUE(inked(ink, 270, 150));           // the solid's edge
  EXPECT_FALSE(inked(ink, 320, 150));          // inside: its face
  EXPECT_TRUE(inked(ink, 320, 150, /*soft=*/true));
}

}  // namespace
}  // namespace kinviz::render
