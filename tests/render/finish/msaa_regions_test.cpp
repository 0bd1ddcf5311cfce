#include "render/finish/msaa_regions.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace kinviz::render {
namespace {

constexpr float kMargin = 4.0f;

DrawList frame(Projection projection) {
  DrawList list;
  list.width = 640;
  list.height = 400;
  list.camera.projection = projection;
  list.camera.half_height = 2.0f;
  if (projection == Projection::Perspective) {
    list.camera.eye = {1.5f, -3.0f, 6.0f};
    list.camera.fovy_deg = 40.0f;
  }
  return list;
}

Mesh capsule(const Eigen::Vector3f& from, const Eigen::Vector3f& to, float radius) {
  Mesh m;
  m.shape = Shape::Capsule;
  m.size = {radius, radius, (to - from).norm()};
  m.pose = Eigen::Translation3f(0.5f * (from + to)) *
           Eigen::Quaternionf::FromTwoVectors(Eigen::Vector3f::UnitZ(), to - from);
  m.color = {0.3f, 0.5f, 0.8f, 1};
  return m;
}

// Points on the surface of the unit shape scaled by size (see draw_list.hpp), in shape
// coordinates: a dense sample of the solid's outside.
std::vector<Eigen::Vector3f> surfaceSamples(const Mesh& m) {
  std::vector<Eigen::Vector3f> out;
  const float r = m.size.x(), len = m.size.z();
  constexpr int n = 48;
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j <= n; ++j) {
      const float u = float(i) / n, v = float(j) / n;
      const float a = 2.0f * std::numbers::pi_v<float> * u;
      const float theta = std::numbers::pi_v<float> * v;  // from +z
      const Eigen::Vector3f ball{r * std::sin(theta) * std::cos(a),
                                 r * std::sin(theta) * std::sin(a), r * std::cos(theta)};
      switch (m.shape) {
        case Shape::Box:
          for (int face = 0; face < 6; ++face) {
            Eigen::Vector3f p{u - 0.5f, v - 0.5f, face % 2 ? 0.5f : -0.5f};
            p = Eigen::Vector3f(p[(face / 2) % 3], p[(face / 2 + 1) % 3], p[(face / 2 + 2) % 3]);
            out.push_back(p.cwiseProduct(m.size));
          }
          break;
        case Shape::Sphere:
          out.push_back(ball);
          break;
        case Shape::Cylinder:
          out.emplace_back(r * std::cos(a), r * std::sin(a), len * (v - 0.5f));
          out.emplace_back(v * r * std::cos(a), v * r * std::sin(a), 0.5f * len);
          out.emplace_back(v * r * std::cos(a), v * r * std::sin(a), -0.5f * len);
          break;
        case Shape::Capsule:
          out.emplace_back(r * std::cos(a), r * std::sin(a), len * (v - 0.5f));
          out.push_back(ball + Eigen::Vector3f(0, 0, (ball.z() > 0 ? 0.5f : -0.5f) * len));
          break;
        case Shape::Cone:
          out.emplace_back((1 - v) * r * std::cos(a), (1 - v) * r * std::sin(a), v * len);
          out.emplace_back(v * r * std::cos(a), v * r * std::sin(a), 0.0f);
          break;
        case Shape::Triangles:  // not among the shapes sampled here
          break;
      }
    }
  }
  return out;
}

bool inside(const PixelRect& r, float x, float y) {
  return x >= float(r.x) && x <= float(r.x + r.w) && y >= float(r.y) && y <= float(r.y + r.h);
}

// Every sampled surface point of every solid, and the corners of the square of kMargin pixels
// around it, lies inside the regions where it is in the frame; the regions are disjoint and in the
// frame.
void expectCovers(const DrawList& list, const std::vector<PixelRect>& regions) {
  for (std::size_t i = 0; i < regions.size(); ++i) {
    const PixelRect& a = regions[i];
    EXPECT_GT(a.w, 0);
    EXPECT_GT(a.h, 0);
    EXPECT_GE(a.x, 0);
    EXPECT_GE(a.y, 0);
    EXPECT_LE(a.x + a.w, list.width);
    EXPECT_LE(a.y + a.h, list.height);
    for (std::size_t j = i + 1; j < regions.size(); ++j) {
      const PixelRect& b = regions[j];
      const bool apart =
          a.x + a.w <= b.x || b.x + b.w <= a.x || a.y + a.h <= b.y || b.y + b.h <= a.y;
      EXPECT_TRUE(apart) << "regions " << i << " and " << j << " overlap";
    }
  }
  const float m = kMargin - 0.5f;
  for (const Mesh& mesh : list.meshes) {
    int missed = 0;
    for (const Eigen::Vector3f& local : surfaceSamples(mesh)) {
      const Eigen::Vector3f p = list.camera.project(mesh.pose * local, list.width, list.height);
      for (const auto& [dx, dy] : {std::pair{-m, -m}, {m, -m}, {-m, m}, {m, m}, {0.0f, 0.0f}}) {
        const float x = p.x() + dx, y = p.y() + dy;
        if (x < 0.0f || y < 0.0f || x > float(list.width) || y > float(list.height)) continue;
        bool found = false;
        for (const PixelRect& r : regions) found = found || inside(r, x, y);
        missed += !found;
      }
    }
    EXPECT_EQ(missed, 0);
  }
}

long totalArea(const std::vector<PixelRect>& regions) {
  long a = 0;
  for (const PixelRect& r : regions) a += r.area();
  return a;
}

TEST(SolidRegions, NothingToMultisampleWithoutVisibleSolids) {
  DrawList list = frame(Projection::Orthographic);
  EXPECT_TRUE(solidRegions(list, list.width, list.height, kMargin).empty());
  Mesh hidden = capsule({0, 0, 0}, {1, 0, 0}, 0.1f);
  hidden.color.a = 0.0f;
  list.meshes.push_back(hidden);
  Mesh degenerate = capsule({0, 0, 0}, {1, 0, 0}, 0.1f);
  degenerate.size.x() = 0.0f;
  list.meshes.push_back(degenerate);
  EXPECT_FALSE(isDrawable(hidden));
  EXPECT_FALSE(isDrawable(degenerate));
  EXPECT_TRUE(solidRegions(list, list.width, list.height, kMargin).empty());
  Mesh offscreen = capsule({40, 0, 0}, {41, 0, 0}, 0.1f);
  list.meshes.push_back(offscreen);
  EXPECT_TRUE(solidRegions(list, list.width, list.height, kMargin).empty());
}

TEST(SolidRegions, DiagonalLinkBarGetsAStaircaseNotItsBoundingSquare) {
  DrawList list = frame(Projection::Orthographic);
  list.meshes.push_back(capsule({-1.5f, -1.5f, 0}, {1.5f, 1.5f, 0}, 0.08f));
  const std::vector<PixelRect> regions = solidRegions(list, list.width, list.height, kMargin);
  expectCovers(list, regions);
  // The bar spans about 330 x 330 pixels; its 2 x 0.08 thickness is about 16 pixels.
  EXPECT_GT(regions.size(), 5u);
  EXPECT_LT(totalArea(regions), 330L * 330L / 3);
}

TEST(SolidRegions, SolidsApartInOneBandGetTwoRectanglesCloseOnesOne) {
  DrawList list = frame(Projection::Orthographic);
  list.meshes.push_back(capsule({-2.5f, 0, 0}, {-2.5f, 0.2f, 0}, 0.1f));
  list.meshes.push_back(capsule({2.5f, 0, 0}, {2.5f, 0.2f, 0}, 0.1f));
  std::vector<PixelRect> regions = solidRegions(list, list.width, list.height, kMargin);
  expectCovers(list, regions);
  int left = 0, right = 0;
  for (const PixelRect& r : regions) (r.x < list.width / 2 ? left : right)++;
  EXPECT_GT(left, 0);
  EXPECT_GT(right, 0);
  EXPECT_LT(totalArea(regions), 2L * 40 * 60);

  list.meshes[1] = capsule({-2.2f, 0, 0}, {-2.2f, 0.2f, 0}, 0.1f);  // 10 pixels apart
  regions = solidRegions(list, list.width, list.height, kMargin);
  expectCovers(list, regions);
  for (const PixelRect& r : regions) EXPECT_LT(r.x + r.w, list.width / 2);
  int per_band = 0;
  for (const PixelRect& r : regions) per_band += r.y == regions.front().y;
  EXPECT_EQ(per_band, 1);
}

TEST(SolidRegions, BandsWithTheSameColumnsAreMerged) {
  DrawList list = frame(Projection::Orthographic);
  Mesh box;
  box.size = {1.0f, 3.0f, 0.2f};
  box.color = {1, 0, 0, 1};
  list.meshes.push_back(box);  // an upright box: every band has the same columns
  const std::vector<PixelRect> regions = solidRegions(list, list.width, list.height, kMargin);
  expectCovers(list, regions);
  ASSERT_EQ(regions.size(), 1u);
  EXPECT_NEAR(regions[0].w, 100 + 2 * kMargin, 2);
  EXPECT_GE(regions[0].h, 300 + 2 * kMargin);
  EXPECT_LE(regions[0].h, 300 + 2 * kMargin + 2 * 32);  // whole bands
}

TEST(SolidRegions, RandomSolidsAreCoveredInBothProjections) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> pos(-2.5f, 2.5f), size(0.05f, 0.6f), angle(-3.1f, 3.1f);
  for (const Projection projection : {Projection::Orthographic, Projection::Perspective}) {
    for (int trial = 0; trial < 20; ++trial) {
      DrawList list = frame(projection);
      for (int k = 0; k < 4; ++k) {
        Mesh m;
        m.shape = static_cast<Shape>(rng() % 5);
        m.size = {size(rng), size(rng), 3.0f * size(rng)};
        m.pose = Eigen::Translation3f(pos(rng), pos(rng), 0.5f * pos(rng)) *
                 Eigen::AngleAxisf(angle(rng), Eigen::Vector3f(pos(rng), pos(rng), 1).normalized());
        m.color = {0.5f, 0.5f, 0.5f, 1};
        list.meshes.push_back(m);
      }
      const std::vector<PixelRect> regions = solidRegions(list, list.width, list.height, kMargin);
      SCOPED_TRACE(testing::Message() << "trial " << trial);
      expectCovers(list, regions);
      EXPECT_LT(totalArea(regions), long(list.width) * list.height);
    }
  }
}

TEST(SolidRegions, SolidReachingBehindThePerspectiveEyeTakesTheWholeFrame) {
  DrawList list = frame(Projection::Perspective);
  list.meshes.push_back(capsule(list.camera.eye - Eigen::Vector3f(0, 0, 1),
                                list.camera.eye + Eigen::Vector3f(0, 0, 1), 0.1f));
  const std::vector<PixelRect> regions = solidRegions(list, list.width, list.height, kMargin);
  ASSERT_EQ(regions.size(), 1u);
  EXPECT_EQ(regions[0].area(), long(list.width) * list.height);
}

}  // namespace
}  // namespace kinviz::render
