#include "render/solids/solid_polygons.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "kinematics/scene/mesh/triangle_mesh.hpp"
#include "render/solids/solid_facet_merge.hpp"
#include "tests/render/orthographic_picture.hpp"

namespace kinviz::render {
namespace {

Mesh box(const Eigen::Vector3f& size, const Color& color, bool outline = true) {
  Mesh m;
  m.shape = Shape::Box;
  m.size = size;
  m.color = color;
  m.outline = outline;
  return m;
}

TEST(SolidPolygons, ABoxSeenHeadOnIsItsFrontFaceOverItsOutlineHull) {
  DrawList list = orthographicPicture(400, 400);
  list.meshes.push_back(box({1, 1, 1}, {0.2f, 0.4f, 0.8f, 1}));
  const std::vector<ShadedPolygon> polys = shadedSolids(list);
  ASSERT_EQ(polys.size(), 2u);  // the front face, and the hull's back face behind it
  EXPECT_TRUE(polys[0].hull);
  EXPECT_FALSE(polys[1].hull);
  // The front face: 1 world unit = 100 px, centred in the image.
  float x0 = 1e9f, x1 = -1e9f;
  for (const Eigen::Vector2f& p : polys[1].points) {
    x0 = std::min(x0, p.x());
    x1 = std::max(x1, p.x());
  }
  EXPECT_NEAR(x0, 150.0f, 1e-3f);
  EXPECT_NEAR(x1, 250.0f, 1e-3f);
  // The hull is 1.25 px larger on every side and dark.
  float h0 = 1e9f;
  for (const Eigen::Vector2f& p : polys[0].points) h0 = std::min(h0, p.x());
  EXPECT_NEAR(h0, 150.0f - 1.25f, 1e-3f);
  EXPECT_NEAR(polys[0].color.b, 0.8f * 0.3f, 1e-6f);
  // The front face has the shader's colour for its normal +z.
  const Color expected = shadeSurface(list, list.meshes[0].color, {0, 0, 1}, {0, 0, 0.5f}, true);
  EXPECT_NEAR(polys[1].color.r, expected.r, 1e-6f);
  EXPECT_NEAR(polys[1].color.b, expected.b, 1e-6f);
  EXPECT_FALSE(polys[1].gradient);
  // Its neighbours are seen edge-on and left out: every edge is on the outline.
  ASSERT_EQ(polys[1].inner_edge.size(), polys[1].points.size());
  for (const char inner : polys[1].inner_edge) EXPECT_FALSE(inner);
}

// A unit cube as a loaded mesh (Shape::Triangles): 12 triangles.
Mesh cubeMesh(const Color& color) {
  std::vector<Eigen::Vector3f> p;
  for (int c = 0; c < 8; ++c)
    p.emplace_back(c & 1 ? 0.5f : -0.5f, c & 2 ? 0.5f : -0.5f, c & 4 ? 0.5f : -0.5f);
  const std::vector<std::array<std::uint32_t, 3>> t = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6},
                                                       {0, 1, 5}, {0, 5, 4}, {2, 6, 7}, {2, 7, 3},
                                                       {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
  Mesh m;
  m.shape = Shape::Triangles;
  m.triangles = std::make_shared<const TriangleMesh>(makeTriangleMesh("cube", p, t));
  m.color = color;
  return m;
}

TEST(SolidPolygons, AMeshIsDrawnAsTheSameSolidItsTrianglesMake) {
  // The cube mesh seen head-on: its front face's two triangles and the two of its hull's back
  // face, merged (coplanar neighbours of one colour) into what the built-in box gives.
  const Color c{0.2f, 0.4f, 0.8f, 1};
  DrawList a = orthographicPicture(400, 400), b = orthographicPicture(400, 400);
  a.meshes.push_back(cubeMesh(c));
  b.meshes.push_back(box({1, 1, 1}, c));
  const std::vector<ShadedPolygon> facets = shadedSolids(a);
  ASSERT_EQ(facets.size(), 4u);
  const std::vector<ShadedPolygon> merged = mergeSolidFacets(facets);
  const std::vector<ShadedPolygon> expected = shadedSolids(b);
  ASSERT_EQ(merged.size(), expected.size());
  const auto area = [](const ShadedPolygon& p) {
    float s = 0;
    for (std::size_t i = 0; i < p.points.size(); ++i) {
      const Eigen::Vector2f &u = p.points[i], &v = p.points[(i + 1) % p.points.size()];
      s += u.x() * v.y() - u.y() * v.x();
    }
    return std::abs(0.5f * s);
  };
  for (std::size_t k = 0; k < merged.size(); ++k) {
    EXPECT_EQ(merged[k].hull, expected[k].hull);
    EXPECT_NEAR(area(merged[k]), area(expected[k]), 0.5f);
    EXPECT_NEAR(merged[k].color.r, expected[k].color.r, 1e-6f);
    EXPECT_NEAR(merged[k].color.b, expected[k].color.b, 1e-6f);
  }
}

TEST(SolidPolygons, ShadingFollowsTheGlShader) {
  DrawList list = orthographicPicture(400, 400);
  list.light.direction = {0, 0, 1};
  list.light.ambient = 0.25f;
  const Color c{1, 0.5f, 0.25f, 1};
  // Facing the light: ambient + diffuse = 1, no edge darkening.
  EXPECT_NEAR(shadeSurface(list, c, {0, 0, 1}, {0, 0, 0}, true).g, 0.5f, 1e-6f);
  // Perpendicular to the light: ambient only, darkened to 0.75 at the silhouette.
  EXPECT_NEAR(shadeSurface(list, c, {1, 0, 0}, {0, 0, 0}, false).r, 0.25f, 1e-6f);
  EXPECT_NEAR(shadeSurface(list, c, {1, 0, 0}, {0, 0, 0}, true).r, 0.25f * 0.75f, 1e-6f);
  EXPECT_NEAR(shadeFactor(list, {0, -1, 0}, {0, 0, 0}, false), 0.25f, 1e-6f);
}

TEST(SolidPolygons, ASphereIsRoundSmoothAndFacesTheEye) {
  DrawList list = orthographicPicture(400, 400);
  Mesh sphere;
  sphere.shape = Shape::Sphere;
  sphere.size = {1, 1, 1};
  sphere.color = {0.8f, 0.3f, 0.3f, 1};
  list.meshes.push_back(sphere);
  const std::vector<ShadedPolygon> polys = shadedSolids(list);
  ASSERT_GT(polys.size(), 50u);
  int gradients = 0;
  const Eigen::Vector2f centre(200, 200);
  for (const ShadedPolygon& p : polys) {
    gradients += p.gradient;
    for (const Eigen::Vector2f& q : p.points) {
      // Inside the silhouette of radius 100 px (101.25 px with the outline hull).
      EXPECT_LE((q - centre).norm(), (p.hull ? 101.25f : 100.0f) + 1e-2f);
    }
  }
  EXPECT_GT(gradients, 10) << "round faces are lit by a gradient, not one flat colour";
  // Inside the sphere faces share edges; only the faces at the silhouette have outline edges.
  int inner = 0, outline = 0;
  for (const ShadedPolygon& p : polys) {
    for (const char e : p.inner_edge) (e ? inner : outline)++;
  }
  EXPECT_GT(inner, 10 * outline);
  EXPECT_GT(outline, 0);
  // The hull comes first: everything of the sphere is drawn over it.
  EXPECT_TRUE(polys.front().hull);
  EXPECT_FALSE(polys.back().hull);
}

TEST(SolidPolygons, TranslucentSolidsHaveNoOutlineAndKeepTheirAlpha) {
  DrawList list = orthographicPicture(400, 400);
  list.meshes.push_back(box({1, 1, 1}, {0.2f, 0.4f, 0.8f, 0.3f}));
  const std::vector<ShadedPolygon> polys = shadedSolids(list);
  ASSERT_EQ(polys.size(), 1u);
  EXPECT_FALSE(polys[0].opaque);
  EXPECT_NEAR(polys[0].color.a, 0.3f, 1e-6f);
}

TEST(SolidPolygons, ANearerSolidIsDrawnLater) {
  DrawList list = orthographicPicture(400, 400);
  Mesh far = box({2, 2, 0.2f}, {0.5f, 0.5f, 0.5f, 1}, false);
  Mesh near = box({1, 1, 0.2f}, {0.9f, 0.1f, 0.1f, 1}, false);
  near.pose.translation() = Eigen::Vector3f(0, 0, 1);
  list.meshes = {near, far};
  const std::vector<ShadedPolygon> polys = shadedSolids(list);
  ASSERT_EQ(polys.size(), 2u);
  EXPECT_EQ(polys[0].mesh, 1u);
  EXPECT_EQ(polys[1].mesh, 0u);
}

TEST(SolidPolygons, UndrawableSolidsAndEmptyImagesGiveNothing) {
  DrawList list = orthographicPicture(400, 400);
  list.meshes.push_back(box({0, 1, 1}, {1, 1, 1, 1}));
  list.meshes.push_back(box({1, 1, 1}, {1, 1, 1, 0}));
  EXPECT_TRUE(shadedSolids(list).empty());
  list.width = 0;
  list.meshes.push_back(box({1, 1, 1}, {1, 1, 1, 1}));
  EXPECT_TRUE(shadedSolids(list).empty());
}

}  // namespace
}  // namespace kinviz::render
