// The radial gradient of a sphere part: the shade it is fitted to is the GL shader's
// (shadeFactor), its centre and size are the sphere's on screen, its stops carry the shading
// within the measured bound, shadedSolids gives every face of a sphere part the one gradient
// of the part, the facet merge joins them into one polygon, and an SVG draws it as one path
// with one radial gradient.
#include "render/solids/sphere_gradient.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "render/backends/vector/vector_backend.hpp"
#include "render/solids/solid_facet_merge.hpp"
#include "render/solids/solid_polygons.hpp"

#include "tests/render/orthographic_picture.hpp"

namespace kinviz::render {
namespace {

Mesh sphere(float radius, const Color& color, bool outline = true) {
  Mesh m;
  m.shape = Shape::Sphere;
  m.size = {radius, radius, radius};
  m.color = color;
  m.outline = outline;
  return m;
}

// The pixels of a disc on a grid one pixel apart.
std::vector<Eigen::Vector2f> discPixels(const Eigen::Vector2f& centre, float radius) {
  std::vector<Eigen::Vector2f> out;
  for (float y = -radius; y <= radius; y += 1.0f)
    for (float x = -radius; x <= radius; x += 1.0f)
      if (x * x + y * y <= radius * radius * 0.999f) out.push_back(centre + Eigen::Vector2f(x, y));
  return out;
}

TEST(SphereGradient, TheShadeIsTheGlShadersAtTheSpheresNormal) {
  DrawList list = orthographicPicture(400, 400);
  ScreenSphere s;
  s.centre = {200, 200};
  s.radius = 100;
  s.light = list.light.direction.normalized();  // the camera's axes are the world's
  s.ambient = list.light.ambient;
  for (const bool edge : {true, false}) {
    s.edge_darkening = edge;
    for (const Eigen::Vector2f& d : {Eigen::Vector2f(0, 0), Eigen::Vector2f(30, -40),
                                     Eigen::Vector2f(-70, 20), Eigen::Vector2f(-95, -10)}) {
      // Pixel y down is world y up; the normal of the unit sphere at that pixel.
      const Eigen::Vector2f q = d / 100.0f;
      const Eigen::Vector3f n(q.x(), -q.y(), std::sqrt(1.0f - q.squaredNorm()));
      EXPECT_NEAR(sphereShade(s, s.centre + d), shadeFactor(list, n, n, edge), 1e-5f);
    }
  }
}

TEST(SphereGradient, StopsFollowTheShadingAcrossTheDisc) {
  const DrawList list = orthographicPicture(400, 400);
  ScreenSphere s;
  s.centre = {180, 210};
  s.radius = 60;
  s.light = list.light.direction.normalized();
  s.color = {0.29f, 0.47f, 0.76f, 1};
  const std::vector<Eigen::Vector2f> pixels = discPixels(s.centre, s.radius);
  for (const bool edge : {true, false}) {
    s.edge_darkening = edge;
    float worst = 1;
    const RadialGradient g = sphereGradient(s, pixels, &worst);
    // Placed on the disc: its frame's origin is the centre, one unit across is the radius.
    EXPECT_NEAR((g.offset - s.centre).norm(), 0.0f, 1e-4f);
    EXPECT_NEAR(g.linear.col(1).norm(), s.radius, 1e-3f);
    EXPECT_LT((g.focus - g.centre).norm(), g.radius);  // the focus inside: SVG 1.1 draws it
    // The focus is towards the light (up and right on screen: light x > 0, y > 0).
    const Eigen::Vector2f focus_px = g.linear * g.focus + g.offset;
    EXPECT_GT(focus_px.x(), s.centre.x());
    EXPECT_LT(focus_px.y(), s.centre.y());
    ASSERT_GE(g.stops.size(), 2u);
    EXPECT_EQ(g.stops.front().offset, 0.0f);
    EXPECT_EQ(g.stops.back().offset, 1.0f);
    for (std::size_t i = 1; i < g.stops.size(); ++i)
      EXPECT_GT(g.stops[i].offset, g.stops[i - 1].offset);
    // No radial gradient has the shading's lines of equal light (they are not circles): the
    // largest difference over the disc, on the rim of its dark side, measured 21.2 and 12.8 of
    // 255 in this blue with and without the edge darkening, the mean 3.2 and 1.9 of 255.
    EXPECT_LT(worst, 24.0f / 255.0f) << "edge " << edge;
    double sum = 0;
    for (const Eigen::Vector2f& p : pixels) {
      const float want = s.color.b * sphereShade(s, p);
      sum += std::abs(g.colourAt(p).b - want);
      EXPECT_EQ(g.colourAt(p).a, 1.0f);
    }
    EXPECT_LT(sum / double(pixels.size()), (edge ? 3.5 : 2.2) / 255.0) << "edge " << edge;
  }
}

TEST(SphereGradient, EveryFaceOfASpherePartHasThePartsOneGradient) {
  DrawList list = orthographicPicture(400, 400);
  Mesh capsule;
  capsule.shape = Shape::Capsule;
  capsule.size = {0.3f, 0.3f, 1.2f};
  capsule.pose = Eigen::Isometry3f(Eigen::AngleAxisf(1.2f, Eigen::Vector3f::UnitY()));
  capsule.color = {0.85f, 0.33f, 0.31f, 1};
  list.meshes.push_back(sphere(0.5f, {0.36f, 0.72f, 0.36f, 1}));
  list.meshes[0].pose.translation() = Eigen::Vector3f(-1.2f, 0.8f, 0);
  list.meshes.push_back(capsule);
  // The polygons own the gradients the pointers below point to: kept for the whole test.
  const std::vector<ShadedPolygon> polygons = shadedSolids(list, SphereFill::Radial);
  std::vector<const RadialGradient*> gradients;
  for (const ShadedPolygon& p : polygons) {
    if (p.hull || !p.radial) continue;
    if (std::find(gradients.begin(), gradients.end(), p.radial.get()) == gradients.end())
      gradients.push_back(p.radial.get());
  }
  // The sphere and the capsule's two ends; its side keeps its linear shading.
  ASSERT_EQ(gradients.size(), 3u);
  // The sphere's: on its disc (centre (80, 120) px, radius 50 px).
  const RadialGradient* g = gradients.front();
  for (const RadialGradient* h : gradients)
    if ((h->offset - Eigen::Vector2f(80, 120)).norm() < 1e-2f) g = h;
  EXPECT_NEAR((g->offset - Eigen::Vector2f(80, 120)).norm(), 0.0f, 1e-2f);
  EXPECT_NEAR(g->linear.col(1).norm(), 50.0f, 1e-2f);
  // Its middle is the shader's colour for the normal towards the eye, within the fit.
  const Color mid = g->colourAt({80, 120});
  const Color want = shadeSurface(list, list.meshes[0].color, {0, 0, 1}, {-1.2f, 0.8f, 0.5f}, true);
  EXPECT_NEAR(mid.g, want.g, 8.0f / 255.0f);
  // Without asking for it, no face has one.
  for (const ShadedPolygon& p : shadedSolids(list)) EXPECT_FALSE(p.radial);
}

TEST(SphereGradient, ASphereIsOnePolygonWithOneGradientInTheSvg) {
  DrawList list = orthographicPicture(400, 400);
  list.meshes.push_back(sphere(1.0f, {0.36f, 0.72f, 0.36f, 1}));
  const std::vector<ShadedPolygon> merged =
      mergeSolidFacets(shadedSolids(list, SphereFill::Radial));
  std::size_t faces = 0;
  for (const ShadedPolygon& p : merged) {
    if (p.hull) continue;
    ++faces;
    EXPECT_TRUE(p.radial);
  }
  EXPECT_EQ(faces, 1u);
  const std::vector<std::uint8_t> bytes = renderVector(list, {VectorFormat::Svg, 96});
  const std::string svg(bytes.begin(), bytes.end());
  std::size_t radials = 0;
  for (std::size_t at = svg.find("<radialGradient"); at != std::string::npos;
       at = svg.find("<radialGradient", at + 1))
    ++radials;
  EXPECT_EQ(radials, 1u);
  EXPECT_EQ(svg.find("<linearGradient"), std::string::npos);
  EXPECT_LT(svg.size(), 8000u);  // the sphere and its outline, not a few dozen patches
}

}  // namespace
}  // namespace kinviz::render
