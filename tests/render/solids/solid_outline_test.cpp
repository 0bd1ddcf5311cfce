// The outline colour of solids: dark on a light page; on a dark slide a dark solid's outline is
// light, so that its edge shows (ackermann's black wheels on the dark theme).

#include "render/solids/solid_outline.hpp"

#include <gtest/gtest.h>

#include "render/solids/solid_polygons.hpp"
#include "render/view/scene_view.hpp"

namespace kinviz::render {
namespace {

const Color kWhite{1, 1, 1, 1};
const Color kDarkSlide{0.12f, 0.125f, 0.14f, 1};

TEST(SolidOutline, DarkOnALightPageAndOnADarkSlideUnlessTheSolidIsDarkItself) {
  const Color blue{0.29f, 0.47f, 0.76f, 1}, tyre{0.2f, 0.2f, 0.23f, 1};
  // A light page: always the darkened colour.
  for (const Color& c : {blue, tyre}) {
    const Color o = solidOutlineColor(c, kWhite);
    EXPECT_FLOAT_EQ(o.r, 0.3f * c.r);
    EXPECT_FLOAT_EQ(o.b, 0.3f * c.b);
  }
  // A dark slide: a light solid keeps its dark outline (it stands out by itself) ...
  EXPECT_FLOAT_EQ(solidOutlineColor(blue, kDarkSlide).g, 0.3f * blue.g);
  // ... a dark one gets a light outline that stands out from the slide.
  const Color o = solidOutlineColor(tyre, kDarkSlide);
  EXPECT_GT(luminance(o) - luminance(kDarkSlide), 0.3f);
  EXPECT_FLOAT_EQ(o.a, tyre.a);
}

// The vector backend's hull polygons carry that colour.
TEST(SolidOutline, TheHullOfADarkBoxOnADarkSlideIsLight) {
  DrawList list;
  list.width = 200;
  list.height = 200;
  list.background = kDarkSlide;
  Mesh box;
  box.color = {0.2f, 0.2f, 0.23f, 1};
  list.meshes.push_back(box);
  int hulls = 0;
  for (const ShadedPolygon& p : shadedSolids(list)) {
    if (!p.hull) continue;
    ++hulls;
    EXPECT_GT(luminance(p.color), luminance(box.color));
  }
  EXPECT_GT(hulls, 0);
}

}  // namespace
}  // namespace kinviz::render
