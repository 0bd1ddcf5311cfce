#include "render/solids/solid_facet_merge.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "kinematics/multibody/evaluate.hpp"
#include "kinematics/scene/scene.hpp"
#include "render/backends/vector/vector_backend.hpp"
#include "render/view/scene_view.hpp"

#include "tests/render/orthographic_picture.hpp"

namespace kinviz::render {
namespace {

DrawList frame() {
  return orthographicPicture(400, 400, {0.3f, -0.5f, 10});
}

// A capsule of radius 0.3 and length 2 along x (its local z), turned a little towards the eye.
Mesh capsule() {
  Mesh m;
  m.shape = Shape::Capsule;
  m.size = {0.3f, 0.3f, 2.0f};
  m.pose.linear() = (Eigen::AngleAxisf(0.4f, Eigen::Vector3f::UnitX()) *
                     Eigen::AngleAxisf(1.3f, Eigen::Vector3f::UnitY()))
                        .toRotationMatrix();
  m.color = {0.85f, 0.55f, 0.2f, 1};
  return m;
}

float area(const std::vector<Eigen::Vector2f>& p) {
  float a = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Eigen::Vector2f& u = p[i];
    const Eigen::Vector2f& v = p[(i + 1) % p.size()];
    a += u.x() * v.y() - v.x() * u.y();
  }
  return 0.5f * std::abs(a);
}

bool inside(const std::vector<Eigen::Vector2f>& p, const Eigen::Vector2f& x) {
  bool in = false;
  for (std::size_t i = 0, j = p.size() - 1; i < p.size(); j = i++) {
    if ((p[i].y() > x.y()) != (p[j].y() > x.y()) &&
        x.x() < (p[j].x() - p[i].x()) * (x.y() - p[i].y()) / (p[j].y() - p[i].y()) + p[i].x()) {
      in = !in;
    }
  }
  return in;
}

// The colour a backend fills `p` with at x (a linear gradient padded at its ends).
Color fillAt(const ShadedPolygon& p, const Eigen::Vector2f& x) {
  if (!p.gradient) return p.color;
  const Eigen::Vector2f d = p.to - p.from;
  const float s = std::clamp((x - p.from).dot(d) / d.squaredNorm(), 0.0f, 1.0f);
  const auto mix = [](const Color& a, const Color& b, float t) {
    return Color{a.r + (b.r - a.r) * t, a.g + (b.g - a.g) * t, a.b + (b.b - a.b) * t, a.a};
  };
  if (p.stops.empty()) return mix(p.from_color, p.to_color, s);
  if (s <= p.stops.front().offset) return p.stops.front().color;
  for (std::size_t i = 1; i < p.stops.size(); ++i) {
    const GradientStop& a = p.stops[i - 1];
    const GradientStop& b = p.stops[i];
    if (s <= b.offset) return mix(a.color, b.color, (s - a.offset) / (b.offset - a.offset));
  }
  return p.stops.back().color;
}

float maxDiff(const Color& a, const Color& b) {
  return std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
}

TEST(SolidFacetMerge, ACapsuleIsAFewPolygonsItsSideOneWithAMultiStopGradient) {
  DrawList list = frame();
  list.meshes.push_back(capsule());
  const std::vector<ShadedPolygon> facets = shadedSolids(list);
  const std::vector<ShadedPolygon> merged = mergeSolidFacets(facets);
  ASSERT_GT(facets.size(), 500u);
  EXPECT_LT(merged.size(), facets.size() / 6) << merged.size() << " of " << facets.size();
  // The outline hull is one polygon, drawn first.
  int hulls = 0;
  for (const ShadedPolygon& p : merged) hulls += p.hull;
  EXPECT_EQ(hulls, 1);
  EXPECT_TRUE(merged.front().hull);
  // The side: the largest polygon, a gradient with more than two stops spanning the width.
  const ShadedPolygon* side = nullptr;
  for (const ShadedPolygon& p : merged) {
    if (!p.hull && (!side || area(p.points) > area(side->points))) side = &p;
  }
  ASSERT_NE(side, nullptr);
  EXPECT_TRUE(side->gradient);
  EXPECT_GT(side->stops.size(), 4u);
  // 2 x 0.3 units wide and (projected) most of 2 long, at 100 px per unit.
  EXPECT_GT(area(side->points), 0.6f * 100 * 2.0f * 100 * 0.8f);
  // The same pixels: the areas add up, each facet's middle lies in one joined polygon of its
  // kind, and gets its own colour there.
  for (const bool hull : {false, true}) {
    float before = 0, after = 0;
    for (const ShadedPolygon& p : facets) before += p.hull == hull ? area(p.points) : 0;
    for (const ShadedPolygon& p : merged) after += p.hull == hull ? area(p.points) : 0;
    EXPECT_NEAR(after, before, 1e-3f * before);
  }
  float worst = 0;
  for (const ShadedPolygon& f : facets) {
    Eigen::Vector2f mid = Eigen::Vector2f::Zero();
    for (const Eigen::Vector2f& x : f.points) mid += x;
    mid /= float(f.points.size());
    if (area(f.points) < 0.5f) continue;  // a sliver at the silhouette: its middle is on an edge
    int found = 0;
    for (const ShadedPolygon& p : merged) {
      if (p.hull != f.hull || !inside(p.points, mid)) continue;
      ++found;
      worst = std::max(worst, maxDiff(fillAt(p, mid), fillAt(f, mid)));
    }
    EXPECT_EQ(found, 1) << "facet middle " << mid.transpose();
  }
  EXPECT_LE(worst, kFacetMergeTolerance + 1e-5f);
}

TEST(SolidFacetMerge, ABoxKeepsItsFacesAndItsHullBecomesItsSilhouette) {
  DrawList list = frame();
  Mesh box;
  box.size = {1, 1, 1};
  box.pose.linear() = (Eigen::AngleAxisf(0.5f, Eigen::Vector3f::UnitX()) *
                       Eigen::AngleAxisf(0.6f, Eigen::Vector3f::UnitY()))
                          .toRotationMatrix();
  box.color = {0.2f, 0.4f, 0.8f, 1};
  list.meshes.push_back(box);
  const std::vector<ShadedPolygon> facets = shadedSolids(list);
  ASSERT_EQ(facets.size(), 6u);  // three faces and three back faces of the hull
  const std::vector<ShadedPolygon> merged = mergeSolidFacets(facets);
  ASSERT_EQ(merged.size(), 4u);
  EXPECT_TRUE(merged[0].hull);
  EXPECT_EQ(merged[0].points.size(), 6u) << "a box's silhouette is a hexagon";
  for (std::size_t i = 1; i < 4; ++i) {
    EXPECT_FALSE(merged[i].hull);
    EXPECT_EQ(merged[i].points.size(), 4u);
  }
}

TEST(SolidFacetMerge, SolidsDrawnApartStayApart) {
  DrawList list = frame();
  Mesh far = capsule(), near = capsule();
  near.pose.translation() = Eigen::Vector3f(0.2f, 0.1f, 1);
  near.color = {0.2f, 0.3f, 0.9f, 1};
  list.meshes = {near, far};
  const std::vector<ShadedPolygon> merged = mergeSolidFacets(shadedSolids(list));
  // Back to front: everything of the far capsule, then everything of the near one.
  std::size_t k = 0;
  while (k < merged.size() && merged[k].mesh == 1) ++k;
  ASSERT_GT(k, 0u);
  for (; k < merged.size(); ++k) EXPECT_EQ(merged[k].mesh, 0u);
}

// The figure of the four-bar example (four capsule links, a trace and a few arrows) at 800x500:
// with every facet a path of its own it would be 3,865 paths, 1,684 gradients and 1.59 MB.
TEST(SolidFacetMerge, TheFourBarFigureHasFarFewerPathsThanFacets) {
  const std::filesystem::path file =
      std::filesystem::path(KINVIZ_SOURCE_DIR) / "assets" / "scenes" / "four_bar.yaml";
  const Scene scene = loadSceneFile(file.string());
  ViewOptions o;
  o.width = 800;
  o.height = 500;
  SceneView view(scene, o);
  Data data(scene.model);
  evaluate(scene.model, data, scene.model.start_time);
  view.frameFor(data);
  const DrawList list = view.buildFigure(data);
  const std::vector<std::uint8_t> bytes = renderVector(list, {VectorFormat::Svg, 96});
  const std::string svg(bytes.begin(), bytes.end());
  const auto count = [&](const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = svg.find(what); at != std::string::npos; at = svg.find(what, at + 1)) {
      ++n;
    }
    return n;
  };
  EXPECT_LT(count("<path"), 2000u);
  EXPECT_LT(count("<linearGradient"), 1300u);
  EXPECT_LT(svg.size(), 1'200'000u);
}

}  // namespace
}  // namespace kinviz::render
