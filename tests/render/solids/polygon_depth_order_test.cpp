#include "render/solids/polygon_depth_order.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <random>

namespace kinviz::render {
namespace {

// A square of half size h in the plane through `centre` spanned by u and v.
WorldPolygon square(const Eigen::Vector3f& centre, const Eigen::Vector3f& u,
                    const Eigen::Vector3f& v, float h, std::size_t tag) {
  WorldPolygon p{{centre - h * u - h * v, centre + h * u - h * v, centre + h * u + h * v,
                  centre - h * u + h * v},
                 tag};
  p.group = tag;  // a group of its own
  return p;
}

// The distance from the eye along the view direction where the ray through the point
// (x, y) of the view plane meets the polygon's plane, if it falls inside the polygon
// (orthographic camera looking down -z from z = 10: x, y are world x, y).
std::optional<float> depthAt(const WorldPolygon& p, float x, float y) {
  const Eigen::Vector3f a = p.points[0], b = p.points[1], c = p.points[2];
  const Eigen::Vector3f n = (b - a).cross(c - a);
  if (std::abs(n.z()) < 1e-9f) return std::nullopt;
  const float z = a.z() - (n.x() * (x - a.x()) + n.y() * (y - a.y())) / n.z();
  const Eigen::Vector3f q(x, y, z);
  // Inside a convex polygon: on the same side of every edge (seen along z).
  int sign = 0;
  for (std::size_t i = 0; i < p.points.size(); ++i) {
    const Eigen::Vector3f& e0 = p.points[i];
    const Eigen::Vector3f& e1 = p.points[(i + 1) % p.points.size()];
    const float cross = (e1.x() - e0.x()) * (q.y() - e0.y()) - (e1.y() - e0.y()) * (q.x() - e0.x());
    if (std::abs(cross) < 1e-6f) continue;
    const int s = cross > 0 ? 1 : -1;
    if (sign != 0 && s != sign) return std::nullopt;
    sign = s;
  }
  return 10.0f - z;
}

// Painter's check: at every sample point, the polygon drawn last among those covering it is
// the nearest one.
void expectPaintersOrder(const std::vector<WorldPolygon>& ordered, std::mt19937& rng) {
  std::uniform_real_distribution<float> coord(-2.0f, 2.0f);
  int covered = 0;
  for (int s = 0; s < 4000; ++s) {
    const float x = coord(rng), y = coord(rng);
    std::optional<float> last, nearest;
    for (const WorldPolygon& p : ordered) {
      const auto d = depthAt(p, x, y);
      if (!d) continue;
      last = d;
      nearest = nearest ? std::min(*nearest, *d) : *d;
    }
    if (!last) continue;
    ++covered;
    EXPECT_NEAR(*last, *nearest, 1e-4f) << "at (" << x << ", " << y << ")";
  }
  EXPECT_GT(covered, 100);
}

Camera topCamera() {
  Camera cam;
  cam.projection = Projection::Orthographic;
  cam.eye = {0, 0, 10};
  cam.target = {0, 0, 0};
  return cam;
}

TEST(DepthOrder, CrossingSquaresAreCutAlongTheirIntersection) {
  // Two squares tilted opposite ways about the y axis: each is in front on one side of x = 0.
  const Eigen::Vector3f y = Eigen::Vector3f::UnitY();
  const WorldPolygon a = square({0, 0, 0}, Eigen::Vector3f(1, 0, 0.5f).normalized(), y, 1.0f, 0);
  const WorldPolygon b = square({0, 0, 0}, Eigen::Vector3f(1, 0, -0.5f).normalized(), y, 1.0f, 1);
  const std::vector<WorldPolygon> ordered = depthOrder({a, b}, topCamera());
  EXPECT_GT(ordered.size(), 2u) << "crossing polygons must be cut";
  std::mt19937 rng(1);
  expectPaintersOrder(ordered, rng);
  // A sort by the polygons' middle depth cannot draw these right: both middles are at z = 0.
}

TEST(DepthOrder, RandomStacksOfSquaresPaintCorrectly) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> pos(-1.0f, 1.0f), tilt(-0.6f, 0.6f);
  for (int trial = 0; trial < 5; ++trial) {
    std::vector<WorldPolygon> polys;
    for (std::size_t k = 0; k < 12; ++k) {
      const Eigen::Vector3f u = Eigen::Vector3f(1, 0, tilt(rng)).normalized();
      const Eigen::Vector3f v = Eigen::Vector3f(0, 1, tilt(rng)).normalized();
      polys.push_back(square({pos(rng), pos(rng), pos(rng)}, u, v, 0.7f, k));
    }
    const std::vector<WorldPolygon> ordered = depthOrder(polys, topCamera());
    for (const WorldPolygon& p : ordered) {
      ASSERT_GE(p.points.size(), 3u);
      ASSERT_LT(p.tag, 12u);
    }
    expectPaintersOrder(ordered, rng);
  }
}

TEST(DepthOrder, ParallelSquaresKeepTheirCountAndGoFarToNear) {
  const Eigen::Vector3f x = Eigen::Vector3f::UnitX(), y = Eigen::Vector3f::UnitY();
  std::vector<WorldPolygon> polys = {square({0, 0, 1}, x, y, 1, 0), square({0, 0, -1}, x, y, 1, 1),
                                     square({0.5f, 0, 0}, x, y, 1, 2)};
  const std::vector<WorldPolygon> ordered = depthOrder(polys, topCamera());
  ASSERT_EQ(ordered.size(), 3u);
  EXPECT_EQ(ordered[0].tag, 1u);
  EXPECT_EQ(ordered[1].tag, 2u);
  EXPECT_EQ(ordered[2].tag, 0u);
  // Seen from below, the order turns round.
  Camera below = topCamera();
  below.eye = {0, 0, -10};
  const std::vector<WorldPolygon> reversed = depthOrder(polys, below);
  ASSERT_EQ(reversed.size(), 3u);
  EXPECT_EQ(reversed[0].tag, 0u);
  EXPECT_EQ(reversed[2].tag, 1u);
}

TEST(DepthOrder, PerspectiveUsesTheEyePosition) {
  // A wall at x = 0 facing +x and a square beyond it: from an eye at x = 5 the wall is near.
  Camera cam;
  cam.projection = Projection::Perspective;
  cam.eye = {5, 0, 0};
  cam.target = {0, 0, 0};
  cam.up = {0, 0, 1};
  const Eigen::Vector3f y = Eigen::Vector3f::UnitY(), z = Eigen::Vector3f::UnitZ();
  const std::vector<WorldPolygon> ordered =
      depthOrder({square({0, 0, 0}, y, z, 1, 0), square({-2, 0, 0}, y, z, 1, 1)}, cam);
  ASSERT_EQ(ordered.size(), 2u);
  EXPECT_EQ(ordered[0].tag, 1u);
  EXPECT_EQ(ordered[1].tag, 0u);
}

TEST(DepthOrder, CutsKeepEdgeFlagsAndMarkTheCutInner) {
  const Eigen::Vector3f y = Eigen::Vector3f::UnitY();
  WorldPolygon a = square({0, 0, 0}, Eigen::Vector3f(1, 0, 0.5f).normalized(), y, 1.0f, 0);
  WorldPolygon b = square({0, 0, 0}, Eigen::Vector3f(1, 0, -0.5f).normalized(), y, 1.0f, 1);
  a.inner_edge.assign(4, 0);  // all four sides on the outline
  b.inner_edge.assign(4, 0);
  const std::vector<WorldPolygon> ordered = depthOrder({a, b}, topCamera());
  int inner = 0;
  for (const WorldPolygon& p : ordered) {
    ASSERT_EQ(p.inner_edge.size(), p.points.size());
    for (std::size_t i = 0; i < p.points.size(); ++i) {
      if (!p.inner_edge[i]) continue;
      ++inner;
      // An inner edge is the cut: both ends on the line x = 0, z = 0.
      const Eigen::Vector3f& e0 = p.points[i];
      const Eigen::Vector3f& e1 = p.points[(i + 1) % p.points.size()];
      EXPECT_NEAR(e0.x(), 0.0f, 1e-5f);
      EXPECT_NEAR(e1.x(), 0.0f, 1e-5f);
    }
  }
  EXPECT_EQ(inner, 2);  // one square is cut in two: each piece has the cut as an edge
}

TEST(DepthOrder, OneGroupGoesByLayerWithoutCuts) {
  // The crossing squares of the first test as one group: by layer, uncut.
  const Eigen::Vector3f y = Eigen::Vector3f::UnitY();
  WorldPolygon a = square({0, 0, 0}, Eigen::Vector3f(1, 0, 0.5f).normalized(), y, 1.0f, 0);
  WorldPolygon b = square({0, 0, 0}, Eigen::Vector3f(1, 0, -0.5f).normalized(), y, 1.0f, 1);
  a.group = b.group = 5;
  a.layer = 1;
  b.layer = 0;
  const std::vector<WorldPolygon> ordered = depthOrder({a, b}, topCamera());
  ASSERT_EQ(ordered.size(), 2u);
  EXPECT_EQ(ordered[0].tag, 1u);
  EXPECT_EQ(ordered[1].tag, 0u);
}

TEST(DepthOrder, PiecesOfACutPolygonKeepItsGroupAndLayer) {
  const Eigen::Vector3f y = Eigen::Vector3f::UnitY();
  WorldPolygon a = square({0, 0, 0}, Eigen::Vector3f(1, 0, 0.5f).normalized(), y, 1.0f, 0);
  WorldPolygon b = square({0, 0, 0}, Eigen::Vector3f(1, 0, -0.5f).normalized(), y, 1.0f, 1);
  a.group = 7, a.layer = 3;
  b.group = 9, b.layer = 4;
  for (const WorldPolygon& p : depthOrder({a, b}, topCamera())) {
    EXPECT_EQ(p.group, p.tag == 0 ? 7u : 9u);
    EXPECT_EQ(p.layer, p.tag == 0 ? 3 : 4);
  }
}

TEST(DepthOrder, DegeneratePolygonsAreDropped) {
  const Eigen::Vector3f p(0, 0, 0);
  std::vector<WorldPolygon> polys = {{{p, p, p}, 0}, {{p, Eigen::Vector3f(1, 0, 0)}, 1}};
  EXPECT_TRUE(depthOrder(polys, topCamera()).empty());
  EXPECT_TRUE(depthOrder({}, topCamera()).empty());
}

}  // namespace
}  // namespace kinviz::render
