// GL tests (prefix Gl): real OSMesa and EGL (llvmpipe) contexts, small images.
// Set KINVIZ_TEST_PNG_DIR to a folder to get the rendered pictures as PNG files.
#include "render/backends/gl/gl_renderer.hpp"

#include <gtest/gtest.h>
#include <stb/stb_image_write.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <string>

namespace kinviz::render {
namespace {

void savePng(const Image& img, const std::string& name) {
  const char* dir = std::getenv("KINVIZ_TEST_PNG_DIR");
  if (!dir) return;
  const std::string path = std::string(dir) + "/" + name + ".png";
  stbi_write_png(path.c_str(), img.width, img.height, 4, img.rgba.data(), img.width * 4);
}

// One renderer per backend and sample count for the whole test program (context creation is
// the slow part). They are never destroyed: destroying GL contexts from static destructors runs
// after Mesa has begun its own exit-time teardown and crashed the test process after its tests
// had passed (seen intermittently with several contexts alive at exit). The pointers stay
// reachable, so LeakSanitizer does not report them.
GlRenderer& renderer(GlBackend backend = GlBackend::OSMesa, int samples = 4) {
  static GlRenderer* cache[2][2] = {};
  GlRenderer*& r = cache[backend == GlBackend::Egl][samples == 1];
  if (!r) r = new GlRenderer(RendererOptions{backend, samples});
  return *r;
}

DrawList emptyList() {
  DrawList list;
  list.width = 320;
  list.height = 240;
  list.camera.half_height = 2.0f;  // 2 world units per 120 px: 60 px per unit
  return list;
}

struct Rgba {
  int r, g, b, a;
};
Rgba at(const Image& img, int x, int y) {
  const std::uint8_t* p = img.pixel(x, y);
  return {p[0], p[1], p[2], p[3]};
}
bool isBackground(const Image& img, int x, int y) {
  const Rgba c = at(img, x, y);
  return c.r == 255 && c.g == 255 && c.b == 255 && c.a == 255;
}
// Pixels in column x (or row y) that differ from the white background.
int inkInColumn(const Image& img, int x, int y0, int y1) {
  int n = 0;
  for (int y = y0; y < y1; ++y) n += !isBackground(img, x, y);
  return n;
}
int inkInRow(const Image& img, int y, int x0, int x1) {
  int n = 0;
  for (int x = x0; x < x1; ++x) n += !isBackground(img, x, y);
  return n;
}
int inkInRect(const Image& img, int x0, int y0, int x1, int y1) {
  int n = 0;
  for (int y = y0; y < y1; ++y) n += inkInRow(img, y, x0, x1);
  return n;
}

Image render(const DrawList& list, GlBackend backend = GlBackend::OSMesa, int samples = 4) {
  Image img;
  renderer(backend, samples).render(list, img);
  return img;
}

TEST(GlRenderer, BackgroundColourFillsTheImage) {
  DrawList list = emptyList();
  list.background = {0.2f, 0.4f, 0.6f, 1.0f};
  const Image img = render(list);
  ASSERT_EQ(img.width, 320);
  ASSERT_EQ(img.height, 240);
  for (const auto& [x, y] : {std::pair{0, 0}, {319, 239}, {160, 120}}) {
    const Rgba c = at(img, x, y);
    EXPECT_NEAR(c.r, 51, 1);
    EXPECT_NEAR(c.g, 102, 1);
    EXPECT_NEAR(c.b, 153, 1);
    EXPECT_EQ(c.a, 255);
  }
}

TEST(GlRenderer, TransparentBackgroundHasZeroAlphaAndStraightColours) {
  DrawList list = emptyList();
  list.transparent = true;
  Mesh box;
  box.size = {1, 1, 0.2f};
  box.color = {0.9f, 0.1f, 0.1f, 0.5f};  // translucent: alpha 0.5 over nothing
  box.outline = false;
  list.light = {{0, 0, 1}, 1.0f};
  list.meshes.push_back(box);
  const Image img = render(list);
  savePng(img, "gl_transparent");
  EXPECT_EQ(at(img, 5, 5).a, 0);
  const Rgba c = at(img, 160, 120);
  EXPECT_NEAR(c.a, 128, 2);
  EXPECT_NEAR(c.r, 230, 3);  // straight alpha: the colour itself, not colour * alpha
  EXPECT_NEAR(c.g, 26, 3);
}

TEST(GlRenderer, BoxAtTheCentreHasItsColourAtTheCentrePixel) {
  DrawList list = emptyList();
  list.light = {{0, 0, 1}, 0.35f};  // light from the eye: front face fully lit
  Mesh box;
  box.size = {1, 1, 0.2f};
  box.color = {0.2f, 0.6f, 0.3f, 1.0f};
  list.meshes.push_back(box);
  const Image img = render(list);
  savePng(img, "gl_box");
  const Rgba c = at(img, 160, 120);
  EXPECT_NEAR(c.r, 51, 2);
  EXPECT_NEAR(c.g, 153, 2);
  EXPECT_NEAR(c.b, 77, 2);
  // 1 unit = 60 px: the box spans x in [130, 190]; outside it stays white, at its edge the
  // outline is dark.
  EXPECT_TRUE(isBackground(img, 120, 120));
  EXPECT_TRUE(isBackground(img, 200, 120));
  const Rgba edge = at(img, 190, 120);
  EXPECT_LT(edge.g, 120);
}

TEST(GlRenderer, ArrowCoversItsShaftAndItsHeadIsWiderThanTheShaft) {
  DrawList list = emptyList();
  Arrow arrow;
  arrow.tail = {-2, 0, 0};  // x = 40 px
  arrow.head = {2, 0, 0};   // x = 280 px
  arrow.color = {0.8f, 0.1f, 0.1f, 1};
  arrow.width_px = 4;
  arrow.head_px = 20;
  list.arrows.push_back(arrow);
  const Image img = render(list);
  savePng(img, "gl_arrow");
  for (int x = 50; x < 250; x += 10) EXPECT_GT(inkInColumn(img, x, 100, 140), 0) << x;
  const int shaft = inkInColumn(img, 150, 100, 140);
  const int head = inkInColumn(img, 270, 100, 140);
  EXPECT_GE(shaft, 4);
  EXPECT_GT(head, shaft + 4);
  EXPECT_TRUE(isBackground(img, 30, 120));
  EXPECT_TRUE(isBackground(img, 290, 120));
  const Rgba c = at(img, 150, 120);
  EXPECT_GT(c.r, 150);
  EXPECT_LT(c.g, 60);
}

TEST(GlRenderer, ZeroLengthArrowDrawsNothing) {
  DrawList list = emptyList();
  Arrow arrow;
  arrow.tail = arrow.head = {0.5f, 0.5f, 0};
  list.arrows.push_back(arrow);
  Arrow nan_arrow;
  nan_arrow.head = {std::nanf(""), 0, 0};
  list.arrows.push_back(nan_arrow);
  const Image img = render(list);
  EXPECT_EQ(inkInRect(img, 0, 0, 320, 240), 0);
}

TEST(GlRenderer, DoubleHeadedArrowHasTwoHeads) {
  DrawList list = emptyList();
  Arrow arrow;
  arrow.tail = {-2, 0, 0};
  arrow.head = {2, 0, 0};
  arrow.head_px = 20;
  arrow.double_head = true;
  list.arrows.push_back(arrow);
  const Image img = render(list);
  savePng(img, "gl_double_arrow");
  // Heads at the tip (x 260..280) and 0.62 head lengths behind it (x 248..268): the column
  // just behind the first head's base is wide again.
  EXPECT_GT(inkInColumn(img, 262, 100, 140), inkInColumn(img, 150, 100, 140) + 4);
  EXPECT_GT(inkInColumn(img, 250, 100, 140), inkInColumn(img, 150, 100, 140) + 4);
}

TEST(GlRenderer, PolylineCoversItsPath) {
  DrawList list = emptyList();
  Polyline line;
  line.points = {{-2, -1, 0}, {0, 1, 0}, {2, -1, 0}};  // a roof: (40,180) (160,60) (280,180)
  line.color = {0.1f, 0.2f, 0.8f, 1};
  line.width_px = 3;
  list.polylines.push_back(line);
  const Image img = render(list);
  savePng(img, "gl_polyline");
  for (float t = 0.05f; t < 1.0f; t += 0.1f) {
    const int x = int(40 + 120 * t), y = int(180 - 120 * t);
    EXPECT_FALSE(isBackground(img, x, y)) << x << "," << y;
    EXPECT_FALSE(isBackground(img, 320 - x, y)) << 320 - x << "," << y;
  }
  EXPECT_TRUE(isBackground(img, 160, 150));
}

TEST(GlRenderer, DashedPolylineHasGaps) {
  DrawList list = emptyList();
  Polyline line;
  line.points = {{-2, 0, 0}, {2, 0, 0}};
  line.width_px = 3;
  line.dashed = true;
  line.dash_px = 10;
  list.polylines.push_back(line);
  const Image img = render(list);
  const int ink = inkInRow(img, 120, 40, 280);
  EXPECT_GT(ink, 90);
  EXPECT_LT(ink, 150);
}

TEST(GlRenderer, FadedPolylineStartsTransparent) {
  DrawList list = emptyList();
  Polyline line;
  line.points = {{-2, 0, 0}, {2, 0, 0}};
  line.width_px = 4;
  line.fade = true;
  line.color = {0, 0, 0, 1};
  list.polylines.push_back(line);
  const Image img = render(list);
  EXPECT_GT(at(img, 45, 120).r, 240);
  EXPECT_LT(at(img, 275, 120).r, 20);
  EXPECT_GT(at(img, 160, 120).r, at(img, 240, 120).r);
}

TEST(GlRenderer, ScaleDoublesLineWidth) {
  DrawList list = emptyList();
  list.texts.clear();
  Polyline line;
  line.points = {{-2, 0, 0}, {2, 0, 0}};
  line.width_px = 4;
  list.polylines.push_back(line);
  const int w1 = inkInColumn(render(list), 160, 100, 140);
  list.scale = 2;
  const int w2 = inkInColumn(render(list), 160, 100, 140);
  EXPECT_GE(w1, 4);
  EXPECT_NEAR(w2, 2 * w1, 2);
}

TEST(GlRenderer, MarkersAreDrawnWithTheirShapes) {
  DrawList list = emptyList();
  Marker dot{{-1.5f, 0, 0}, {0, 0, 0, 1}, MarkerShape::Dot, 16};
  Marker ring{{-0.5f, 0, 0}, {0, 0, 0, 1}, MarkerShape::Circle, 16};
  Marker cross{{0.5f, 0, 0}, {0, 0, 0, 1}, MarkerShape::Cross, 16};
  Marker icr{{1.5f, 0, 0}, {0, 0, 0, 1}, MarkerShape::Icr, 16};
  list.markers = {dot, ring, cross, icr};
  const Image img = render(list);
  savePng(img, "gl_markers");
  EXPECT_LT(at(img, 70, 120).r, 50);         // dot: filled centre
  EXPECT_TRUE(isBackground(img, 130, 120));  // ring: hollow centre
  EXPECT_LT(at(img, 130, 113).r, 128);       // ... but inked on its radius (8 px)
  EXPECT_LT(at(img, 190, 120).r, 50);        // cross: centre
  EXPECT_TRUE(isBackground(img, 190, 114));  // ... diagonal, not on the vertical
  EXPECT_LT(at(img, 250, 120).r, 50);        // icr: cross centre
  EXPECT_LT(at(img, 250, 113).r, 128);       // ... and ring
  EXPECT_TRUE(isBackground(img, 100, 120));
}

TEST(GlRenderer, TextHasInkAndHalo) {
  DrawList list = emptyList();
  list.background = {0.5f, 0.5f, 0.5f, 1};
  Text text;
  text.spans = {{"Hello"}};
  text.anchor = {100, 130, 0};
  text.screen_space = true;
  text.size_px = 30;
  text.color = {0, 0, 0, 1};
  text.halo_color = {1, 1, 1, 1};
  list.texts.push_back(text);
  const Image img = render(list);
  savePng(img, "gl_text");
  int ink = 0, halo = 0, outside = 0;
  for (int y = 0; y < 240; ++y) {
    for (int x = 0; x < 320; ++x) {
      const Rgba c = at(img, x, y);
      const bool in_box = x >= 95 && x < 200 && y >= 100 && y < 140;
      if (c.r < 20) (in_box ? ink : outside)++;
      if (c.r > 240) (in_box ? halo : outside)++;
    }
  }
  EXPECT_GT(ink, 150);
  EXPECT_GT(halo, 150);
  EXPECT_EQ(outside, 0);
}

// Two labels at one world point (v_E and omega_IE at a tool tip): the second is moved so both
// stay readable; each shows as much ink as when drawn alone. Screen-space texts never move.
TEST(GlRenderer, LabelsAtOnePointAreMovedApart) {
  DrawList list = emptyList();
  Text red;
  red.spans = {{"Hello"}};
  red.anchor = {0.2f, 0.1f, 0};
  red.size_px = 24;
  red.color = {1, 0, 0, 1};
  red.halo = false;
  Text blue = red;
  blue.color = {0, 0, 1, 1};
  // Ink of each colour: the coverage summed over pixels (green drops from 255 under both
  // colours; red or blue says whose ink it is), so sub-pixel positions do not change it.
  const auto count = [](const Image& img) {
    int r = 0, b = 0;
    for (std::size_t i = 0; i < img.rgba.size(); i += 4) {
      const int ink = 255 - img.rgba[i + 1];
      (img.rgba[i] > img.rgba[i + 2] ? r : b) += ink;
    }
    return std::pair{r, b};
  };
  list.texts = {red};
  const int alone = count(render(list)).first;
  ASSERT_GT(alone, 100 * 255);
  list.texts = {red, blue};
  const Image both = render(list);
  savePng(both, "gl_labels_apart");
  const auto [r, b] = count(both);
  EXPECT_NEAR(r, alone, 0.05 * alone);
  EXPECT_NEAR(b, alone, 0.05 * alone);

  for (Text& t : list.texts) {
    t.screen_space = true;
    t.anchor = {100, 100, 0};
  }
  const auto [r_fixed, b_fixed] = count(render(list));
  EXPECT_LT(r_fixed, alone / 2);  // blue drawn over red where they were put
  EXPECT_GT(b_fixed, 0.9 * alone);
}

TEST(GlRenderer, SubscriptIsSmallerAndLower) {
  DrawList list = emptyList();
  Text normal;
  normal.spans = {{"x"}};
  normal.anchor = {60, 120, 0};
  normal.screen_space = true;
  normal.size_px = 40;
  normal.halo = false;
  Text sub = normal;
  sub.spans = {{"x", Script::Subscript}};
  sub.anchor = {200, 120, 0};
  list.texts = {normal, sub};
  const Image img = render(list);
  savePng(img, "gl_subscript");
  const auto rows = [&](int x0, int x1, int& top, int& bottom) {
    top = 240, bottom = -1;
    for (int y = 0; y < 240; ++y) {
      if (inkInRow(img, y, x0, x1) > 0) top = std::min(top, y), bottom = std::max(bottom, y);
    }
  };
  int t0, b0, t1, b1;
  rows(40, 140, t0, b0);
  rows(180, 280, t1, b1);
  ASSERT_GT(b0, t0);
  ASSERT_GT(b1, t1);
  EXPECT_LT(b1 - t1, b0 - t0);  // smaller
  EXPECT_GT(b1, b0);            // shifted down
}

TEST(GlRenderer, LabelsAreKeptInsideTheImage) {
  DrawList list = emptyList();
  Text text;
  text.spans = {{"right edge"}};
  text.anchor = {2.2f, 2.2f, 0};  // beyond the top-right corner
  text.size_px = 20;
  list.texts.push_back(text);
  const Image img = render(list);
  savePng(img, "gl_clamped_label");
  EXPECT_GT(inkInRect(img, 200, 0, 320, 40), 50);
  EXPECT_EQ(inkInRow(img, 0, 0, 320), 0);
  EXPECT_EQ(inkInColumn(img, 319, 0, 240), 0);
}

TEST(GlRenderer, MsaaGivesIntermediateEdgeValuesAndOneSampleDoesNot) {
  DrawList list = emptyList();
  list.light = {{0, 0, 1}, 1.0f};
  Mesh box;
  box.size = {2, 2, 0.2f};
  box.pose = Eigen::Isometry3f(Eigen::AngleAxisf(0.3f, Eigen::Vector3f::UnitZ()));
  box.color = {0, 0, 0, 1};
  box.outline = false;
  list.meshes.push_back(box);
  const auto intermediate = [](const Image& img) {
    int n = 0;
    for (std::size_t i = 0; i < img.rgba.size(); i += 4) n += img.rgba[i] > 10 && img.rgba[i] < 245;
    return n;
  };
  const Image msaa = render(list, GlBackend::OSMesa, 4);
  const Image single = render(list, GlBackend::OSMesa, 1);
  savePng(msaa, "gl_msaa4");
  savePng(single, "gl_msaa1");
  EXPECT_GT(intermediate(msaa), 100);
  EXPECT_EQ(intermediate(single), 0);
  EXPECT_EQ(renderer(GlBackend::OSMesa, 1).samples(), 1);
  EXPECT_EQ(renderer(GlBackend::OSMesa, 4).samples(), 4);
}

TEST(GlRenderer, RowsAreTopDown) {
  DrawList list = emptyList();
  Marker m{{0, 1.8f, 0}, {0, 0, 0, 1}, MarkerShape::Dot, 10};  // y = 120 - 108 = 12 px
  list.markers.push_back(m);
  const Image img = render(list);
  EXPECT_GT(inkInRect(img, 150, 0, 170, 30), 20);
  EXPECT_EQ(inkInRect(img, 0, 30, 320, 240), 0);
}

DrawList showcase() {
  DrawList list = emptyList();
  list.width = 480;
  list.height = 320;
  list.camera.half_height = 1.6f;
  Polyline grid;
  grid.color = {0.85f, 0.85f, 0.85f, 1};
  grid.width_px = 1;
  for (int i = -4; i <= 4; ++i) {
    grid.points = {{0.5f * i, -2, 0}, {0.5f * i, 2, 0}};
    list.polylines.push_back(grid);
    grid.points = {{-3, 0.5f * i, 0}, {3, 0.5f * i, 0}};
    list.polylines.push_back(grid);
  }
  Mesh link;
  link.size = {1.2f, 0.16f, 0.1f};
  link.pose = Eigen::Translation3f(0.4f, 0.35f, 0) *
              Eigen::AngleAxisf(0.6f, Eigen::Vector3f::UnitZ()) * Eigen::Translation3f(0.0f, 0, 0);
  link.color = {0.35f, 0.55f, 0.85f, 1};
  list.meshes.push_back(link);
  Mesh joint;
  joint.shape = Shape::Cylinder;
  joint.size = {0.1f, 0.1f, 0.2f};
  joint.pose = Eigen::Translation3f(-0.1f, 0.0f, 0.05f) * Eigen::Isometry3f::Identity();
  joint.color = {0.9f, 0.9f, 0.9f, 1};
  list.meshes.push_back(joint);
  Mesh ghost = link;
  ghost.pose =
      Eigen::Translation3f(-0.6f, -0.5f, 0) * Eigen::AngleAxisf(-0.3f, Eigen::Vector3f::UnitZ());
  ghost.color.a = 0.35f;
  list.meshes.push_back(ghost);
  Polyline traj;
  for (int i = 0; i <= 100; ++i) {
    const float t = float(i) / 100.0f * 4.0f;
    traj.points.push_back({-1.8f + 0.9f * t, 0.9f * std::sin(1.6f * t) - 0.3f, 0});
  }
  traj.color = {0.85f, 0.4f, 0.1f, 1};
  traj.width_px = 3;
  traj.fade = true;
  traj.on_top = true;
  list.polylines.push_back(traj);
  Polyline dashed;
  dashed.points = {{-2, -1.2f, 0}, {2, -1.2f, 0}, {2.2f, 0.5f, 0}};
  dashed.dashed = true;
  dashed.color = {0.3f, 0.3f, 0.3f, 1};
  list.polylines.push_back(dashed);
  Arrow v;
  v.tail = {0.9f, 0.7f, 0};
  v.head = {1.5f, 1.3f, 0};
  v.color = {0.85f, 0.15f, 0.15f, 1};
  list.arrows.push_back(v);
  Arrow w = v;
  w.tail = {-0.1f, 0, 0};
  w.head = {-0.1f, 0.9f, 0};
  w.color = {0.1f, 0.55f, 0.2f, 1};
  w.double_head = true;
  list.arrows.push_back(w);
  Arrow ex;
  ex.tail = {-2, -1, 0};
  ex.head = {-1.5f, -1, 0};
  ex.color = {0.8f, 0, 0, 1};
  ex.width_px = 2;
  ex.head_px = 10;
  list.arrows.push_back(ex);
  Arrow ey = ex;
  ey.head = {-2, -0.5f, 0};
  ey.color = {0, 0.6f, 0, 1};
  list.arrows.push_back(ey);
  list.markers.push_back({{1.2f, -0.8f, 0}, {0.1f, 0.1f, 0.1f, 1}, MarkerShape::Icr, 18});
  list.markers.push_back({{0.9f, 0.7f, 0}, {0.1f, 0.1f, 0.1f, 1}, MarkerShape::Dot, 7});
  Text label;
  label.anchor = {1.5f, 1.3f, 0};
  label.offset_px = {6, -4};
  label.spans = {{"v", Script::Normal, true}, {"P"}, {"", Script::Subscript}};
  label.spans = {{"v", Script::Normal, true}, {"P", Script::Subscript}};
  label.size_px = 20;
  list.texts.push_back(label);
  Text phi;
  phi.anchor = {-0.1f, 0.9f, 0};
  phi.offset_px = {6, 0};
  phi.spans = {{"\xcf\x86\xcc\x87"},
               {" = \xcf\x89", Script::Normal},
               {"IB", Script::Subscript},
               {"2", Script::Superscript}};
  phi.size_px = 20;
  list.texts.push_back(phi);
  Text legend;
  legend.screen_space = true;
  legend.anchor = {10, 24, 0};
  legend.spans = {{"Two-link arm "}, {"R", Script::Normal, false, true}, {"IB", Script::Subscript}};
  legend.size_px = 16;
  list.texts.push_back(legend);
  Text right;
  right.anchor = {2.4f, -1.2f, 0};
  right.spans = {{"x", Script::Normal, true, true}, {"I", Script::Subscript}};
  right.align = Align::Right;
  list.texts.push_back(right);
  return list;
}

TEST(GlRenderer, ShowcaseRendersDeterministically) {
  const DrawList list = showcase();
  const Image a = render(list);
  const Image b = render(list);
  savePng(a, "gl_showcase");
  EXPECT_EQ(a.rgba, b.rgba);
  GlRenderer fresh(RendererOptions{GlBackend::OSMesa, 4});
  Image c;
  fresh.render(list, c);
  savePng(c, "gl_showcase_fresh");
  EXPECT_EQ(a.rgba, c.rgba);
}

// The showcase with more solids: a diagonal capsule, a sphere, a cone and a tilted box.
DrawList manySolids(Projection projection) {
  DrawList list = showcase();
  if (projection == Projection::Perspective) {
    list.camera.projection = Projection::Perspective;
    list.camera.eye = {0.8f, -2.5f, 5.0f};
    list.camera.fovy_deg = 40.0f;
  }
  Mesh capsule;
  capsule.shape = Shape::Capsule;
  capsule.size = {0.08f, 0.08f, 2.0f};
  capsule.pose = Eigen::Translation3f(-0.8f, 0.3f, 0) *
                 Eigen::AngleAxisf(1.2f, Eigen::Vector3f(1, 1, 0).normalized());
  capsule.color = {0.8f, 0.3f, 0.3f, 1};
  list.meshes.push_back(capsule);
  Mesh ball;
  ball.shape = Shape::Sphere;
  ball.size = {0.25f, 0.25f, 0.25f};
  ball.pose = Eigen::Isometry3f(Eigen::Translation3f(1.6f, -0.6f, 0.1f));
  ball.color = {0.3f, 0.7f, 0.4f, 1};
  list.meshes.push_back(ball);
  Mesh cone;
  cone.shape = Shape::Cone;
  cone.size = {0.15f, 0.15f, 0.5f};
  cone.pose =
      Eigen::Translation3f(-1.8f, 0.9f, 0) * Eigen::AngleAxisf(1.0f, Eigen::Vector3f::UnitY());
  cone.color = {0.9f, 0.7f, 0.2f, 1};
  list.meshes.push_back(cone);
  Mesh box;
  box.size = {0.5f, 0.3f, 0.3f};
  box.pose = Eigen::Translation3f(0.6f, -1.0f, 0) *
             Eigen::AngleAxisf(0.5f, Eigen::Vector3f(1, 2, 3).normalized());
  box.color = {0.6f, 0.4f, 0.8f, 1};
  list.meshes.push_back(box);
  return list;
}

// The renderer multisamples only the solids' regions (msaa_regions.hpp); the reference path
// multisamples the whole frame. The solids come out byte for byte the same; where lines cross
// the rest of the frame, they are drawn single-sampled instead (anti-aliased by their shader),
// which changes a few of their pixels by a little.
TEST(GlRenderer, MultisampledRegionsGiveTheWholeFramePicture) {
  static GlRenderer* whole = new GlRenderer(RendererOptions{GlBackend::OSMesa, 4, true});
  for (const Projection projection : {Projection::Orthographic, Projection::Perspective}) {
    SCOPED_TRACE(projection == Projection::Perspective ? "perspective" : "orthographic");
    DrawList list = manySolids(projection);
    DrawList solids_only = list;
    solids_only.polylines.clear();
    solids_only.arrows.clear();
    solids_only.markers.clear();
    solids_only.texts.clear();
    Image reference;
    whole->render(solids_only, reference);
    const Image regions = render(solids_only);
    EXPECT_EQ(regions.rgba, reference.rgba);

    whole->render(list, reference);
    const Image full = render(list);
    savePng(full, projection == Projection::Perspective ? "gl_regions_persp" : "gl_regions");
    savePng(reference, projection == Projection::Perspective ? "gl_whole_persp" : "gl_whole");
    int differing = 0, max_diff = 0;
    for (std::size_t i = 0; i < full.rgba.size(); i += 4) {
      int d = 0;
      for (int k = 0; k < 4; ++k) {
        d = std::max(d, std::abs(full.rgba[i + k] - reference.rgba[i + k]));
      }
      differing += d > 0;
      max_diff = std::max(max_diff, d);
    }
    // Seen: 570 pixels differ by up to 15 levels (orthographic), 95 by up to 30 (perspective);
    // a solid edge resolved wrongly would change thousands of pixels by far more.
    EXPECT_LT(differing, 1000);
    EXPECT_LE(max_diff, 48);
  }
}

TEST(GlRenderer, EglGivesNearlyTheSamePictureAsOsmesa) {
  const DrawList list = showcase();
  const Image osmesa = render(list, GlBackend::OSMesa);
  const Image egl = render(list, GlBackend::Egl);
  savePng(egl, "gl_showcase_egl");
  ASSERT_EQ(osmesa.rgba.size(), egl.rgba.size());
  int differ = 0;
  for (std::size_t i = 0; i < egl.rgba.size(); ++i)
    differ += std::abs(egl.rgba[i] - osmesa.rgba[i]) > 8;
  EXPECT_LT(differ, int(egl.rgba.size() / 1000));
  EXPECT_NE(renderer(GlBackend::Egl).description().find("egl"), std::string::npos);
}

TEST(GlRenderer, ResizingBetweenFramesWorks) {
  DrawList list = showcase();
  Image img;
  GlRenderer& r = renderer();
  r.render(list, img);
  list.width = 200;
  list.height = 100;
  r.render(list, img);
  EXPECT_EQ(img.width, 200);
  EXPECT_EQ(img.height, 100);
  EXPECT_EQ(img.rgba.size(), 200u * 100u * 4u);
  EXPECT_GT(r.lastTimings().draw_ms, 0.0);
  EXPECT_GE(r.lastTimings().readback_ms, 0.0);
}

TEST(GlRenderer, BadSizesThrowClearErrors) {
  DrawList list = emptyList();
  Image img;
  list.width = 0;
  try {
    renderer().render(list, img);
    FAIL() << "no exception for width 0";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("0 x 240"), std::string::npos) << e.what();
  }
  list.width = 9000;
  try {
    renderer().render(list, img);
    FAIL() << "no exception for width 9000";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("9000 x 240"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("8192"), std::string::npos) << e.what();
  }
  list.width = 320;
  list.scale = 0;
  EXPECT_THROW(renderer().render(list, img), std::invalid_argument);
}

TEST(GlRenderer, TooManySamplesAreClampedAndReported) {
  GlRenderer r(RendererOptions{GlBackend::OSMesa, 1000});
  EXPECT_LT(r.samples(), 1000);
  EXPECT_GE(r.samples(), 1);
  ASSERT_EQ(r.warnings().size(), 1u);
  EXPECT_NE(r.warnings()[0].find("GL_MAX_SAMPLES"), std::string::npos);
  EXPECT_THROW(GlRenderer(RendererOptions{GlBackend::OSMesa, 0}), std::invalid_argument);
}

TEST(GlBackend, ParsesNames) {
  EXPECT_EQ(parseGlBackend("osmesa"), GlBackend::OSMesa);
  EXPECT_EQ(parseGlBackend("egl"), GlBackend::Egl);
  EXPECT_THROW(parseGlBackend("vulkan"), std::invalid_argument);
}

}  // namespace
}  // namespace kinviz::render
