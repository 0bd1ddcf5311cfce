// The framing solve (render/framing/framing.hpp) on items whose fit is known: world points with and
// without pixel boxes, orthographic and perspective, a free and a fixed target. The check is
// the camera's own projection: every item's box inside the image with the margin, and the
// content touching the margin (nothing needlessly empty).

#include "render/framing/framing.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace kinviz::render {
namespace {

// The pixel box of everything, projected by the camera.
Box2 projectedBox(const Camera& c, const std::vector<FramingItem>& items, int w, int h) {
  Box2 b{INFINITY, INFINITY, -INFINITY, -INFINITY};
  for (const FramingItem& it : items) {
    const Eigen::Vector3f p = c.project(it.world, w, h);
    b.x0 = std::min(b.x0, p.x() + it.px.x0);
    b.y0 = std::min(b.y0, p.y() + it.px.y0);
    b.x1 = std::max(b.x1, p.x() + it.px.x1);
    b.y1 = std::max(b.y1, p.y() + it.px.y1);
  }
  return b;
}

// Inside [m, size - m] on both axes, and touching the margin on both sides of one axis (the
// binding one) within tol; centred on the other.
void expectTightFit(const Box2& b, int w, int h, float m, float tol) {
  EXPECT_GE(b.x0, m - tol);
  EXPECT_GE(b.y0, m - tol);
  EXPECT_LE(b.x1, float(w) - m + tol);
  EXPECT_LE(b.y1, float(h) - m + tol);
  const bool fills_x = std::abs(b.x0 - m) < tol && std::abs(b.x1 - (float(w) - m)) < tol;
  const bool fills_y = std::abs(b.y0 - m) < tol && std::abs(b.y1 - (float(h) - m)) < tol;
  EXPECT_TRUE(fills_x || fills_y) << "box " << b.x0 << " " << b.y0 << " " << b.x1 << " " << b.y1;
  EXPECT_NEAR(0.5f * (b.x0 + b.x1), 0.5f * float(w), tol);
  EXPECT_NEAR(0.5f * (b.y0 + b.y1), 0.5f * float(h), tol);
}

FramingView frontView(int w, int h, float margin) {
  FramingView v;
  v.width = w;
  v.height = h;
  v.margin_px = margin;
  return v;
}

TEST(Framing, OrthographicPointsFillTheBindingAxisAndAreCentred) {
  // A 4 x 2 rectangle in a 400 x 200 image with 10 px margins: 380 / 4 = 95 px per unit
  // across, 180 / 2 = 90 up: the height binds, half height 200 / (2 * 90).
  const std::vector<FramingItem> items = {
      {{0, 0, 0}, {}}, {{4, 0, 0}, {}}, {{0, 2, 0}, {}}, {{4, 2, 0}, {}}};
  const Camera c = frameItems(items, frontView(400, 200, 10));
  EXPECT_EQ(c.projection, Projection::Orthographic);
  EXPECT_NEAR(c.half_height, 200.0f / 180.0f, 1e-4f);
  EXPECT_NEAR(c.target.x(), 2.0f, 1e-4f);
  EXPECT_NEAR(c.target.y(), 1.0f, 1e-4f);
  expectTightFit(projectedBox(c, items, 400, 200), 400, 200, 10, 0.01f);
}

TEST(Framing, PixelBoxesTakeTheirRoomAndMoveTheTarget) {
  // A label 60 px wide right of the point (4, 0): the world rectangle gets 60 px less across
  // and the content, label included, is centred.
  std::vector<FramingItem> items = {{{0, 0, 0}, {}}, {{4, 0, 0}, {}}, {{0, 2, 0}, {}}};
  items.push_back({{4, 0, 0}, {5, -10, 65, 10}});
  const Camera c = frameItems(items, frontView(400, 300, 10));
  // Across: 4 s + 65 <= 380 -> s = 78.75; up: 2 s + 10 <= 280 -> s = 135. Across binds.
  EXPECT_NEAR(c.half_height, 300.0f / (2 * 78.75f), 1e-3f);
  expectTightFit(projectedBox(c, items, 400, 300), 400, 300, 10, 0.02f);
}

TEST(Framing, AFixedTargetStaysAndTheFitIsSymmetricAboutIt) {
  const std::vector<FramingItem> items = {{{0, 0, 0}, {}}, {{4, 0, 0}, {}}, {{0, 2, 0}, {}}};
  FramingView v = frontView(400, 200, 10);
  v.target = Eigen::Vector3f(0, 0, 0);
  const Camera c = frameItems(items, v);
  EXPECT_NEAR(c.target.x(), 0.0f, 1e-6f);
  EXPECT_NEAR(c.target.y(), 0.0f, 1e-6f);
  // The farthest point (4, 0) at the right margin: 4 s = 190; (0, 2): 2 s <= 90 binds.
  EXPECT_NEAR(c.half_height, 200.0f / (2 * 45.0f), 1e-4f);
  const Box2 b = projectedBox(c, items, 400, 200);
  EXPECT_NEAR(b.y0, 10.0f, 0.01f);
  EXPECT_LE(b.x1, 390.01f);
}

TEST(Framing, OnePointGetsTheSmallestHalfHeightAndNoItemsTheOrigin) {
  FramingView v = frontView(200, 100, 5);
  v.min_half_height = 0.5f;
  const Camera one = frameItems({{{1, 2, 3}, {}}}, v);
  EXPECT_FLOAT_EQ(one.half_height, 0.5f);
  EXPECT_NEAR((one.target - Eigen::Vector3f(1, 2, 3)).norm(), 0.0f, 1e-5f);
  const Camera none = frameItems({}, v);
  EXPECT_FLOAT_EQ(none.half_height, 0.5f);
  EXPECT_TRUE(none.target.isZero());
  // Items that are not finite are left out.
  const Camera nan = frameItems({{{NAN, 0, 0}, {}}, {{1, 2, 3}, {}}}, v);
  EXPECT_NEAR((nan.target - Eigen::Vector3f(1, 2, 3)).norm(), 0.0f, 1e-5f);
}

TEST(Framing, PixelBoxesTooLargeForTheImageLeaveTheWorldHalfOfIt) {
  // Each label 300 px wide in a 200 px image: the world extent gets half the width.
  const std::vector<FramingItem> items = {{{0, 0, 0}, {-150, -5, 150, 5}},
                                          {{2, 0, 0}, {-150, -5, 150, 5}}};
  const Camera c = frameItems(items, frontView(200, 200, 0));
  const float s = 200.0f / (2 * c.half_height);
  EXPECT_NEAR(2 * s, 100.0f, 1e-3f);
}

TEST(Framing, PerspectiveFitsEveryItemInsideAndTouchesTheMargin) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<FramingItem> items;
    for (int k = 0; k < 30; ++k) {
      const Eigen::Vector3f p(2 * u(rng), u(rng), 0.5f * u(rng) + 0.5f);
      const float r = 8 * (u(rng) + 1);
      items.push_back({p, {-r, -r + 5, r + 20, r + 5}});  // label-like: off centre
    }
    FramingView v = frontView(640, 400, 16);
    v.projection = Projection::Perspective;
    const float az = 0.4f * float(trial), el = 0.5f;
    v.towards_eye =
        Eigen::Vector3f(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
    v.up = Eigen::Vector3f::UnitZ();
    const Camera c = frameItems(items, v);
    EXPECT_EQ(c.projection, Projection::Perspective);
    const Box2 b = projectedBox(c, items, 640, 400);
    // The centring steps leave the content within a pixel of the middle.
    EXPECT_GE(b.x0, 16 - 0.05f) << trial;
    EXPECT_GE(b.y0, 16 - 0.05f) << trial;
    EXPECT_LE(b.x1, 624 + 0.05f) << trial;
    EXPECT_LE(b.y1, 384 + 0.05f) << trial;
    const bool touches = std::abs(b.x0 - 16) < 1.5f || std::abs(b.x1 - 624) < 1.5f ||
                         std::abs(b.y0 - 16) < 1.5f || std::abs(b.y1 - 384) < 1.5f;
    EXPECT_TRUE(touches) << trial << ": " << b.x0 << " " << b.y0 << " " << b.x1 << " " << b.y1;
    // Every item between the planes.
    const Eigen::Vector3f f = (c.target - c.eye).normalized();
    for (const FramingItem& it : items) {
      const float z = (it.world - c.eye).dot(f);
      EXPECT_GT(z, c.near_plane);
      EXPECT_LT(z, c.far_plane);
    }
  }
}

TEST(Framing, OrthographicFromAnyDirectionFitsTightly) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<FramingItem> items;
    for (int k = 0; k < 40; ++k) {
      const float r = 10 * (u(rng) + 1);
      items.push_back({Eigen::Vector3f(3 * u(rng), u(rng), u(rng)), {-r, -2 * r, r, 0}});
    }
    FramingView v = frontView(500, 300, 12);
    v.towards_eye = Eigen::Vector3f(u(rng), u(rng), 1.0f).normalized();
    const Camera c = frameItems(items, v);
    expectTightFit(projectedBox(c, items, 500, 300), 500, 300, 12, 0.05f);
  }
}

}  // namespace
}  // namespace kinviz::render
