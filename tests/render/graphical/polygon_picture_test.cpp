// The polygon pictures of the quick-return mechanism: the drawn vertices are the polygon scaled
// and turned into pixels (y down) as one similar figure, labelled in lowercase (primes for
// accelerations, the lever's point under the block as a_4), the fixed points at the pole share
// its label; the scale bar's length is a round number.
#include "render/graphical/polygon_picture.hpp"

#include <gtest/gtest.h>

#include <string>

#include "kinematics/multibody/evaluate.hpp"

namespace kinviz::render {
namespace {

Scene quickReturn() {
  return loadSceneFile(std::string(KINVIZ_SOURCE_DIR) + "/assets/scenes/quick_return.yaml");
}

std::string text(const Text& t) {
  std::string s;
  for (const TextSpan& x : t.spans) s += (x.script == Script::Subscript ? "_" : "") + x.text;
  return s;
}

TEST(PolygonPicture, NiceScaleLengths) {
  EXPECT_DOUBLE_EQ(niceScaleLength(0.37), 0.2);
  EXPECT_DOUBLE_EQ(niceScaleLength(1.0), 1.0);
  EXPECT_DOUBLE_EQ(niceScaleLength(7.3), 5.0);
  EXPECT_DOUBLE_EQ(niceScaleLength(0.0009), 0.0005);
}

TEST(PolygonPicture, VelocityVerticesAreTheScaledPolygon) {
  const Scene s = quickReturn();
  Data d(s.model);
  evaluate(s.model, d, 0.5);
  const VelocityPolygon p = velocityPolygon(s.model, d, s.graphical.polygons);
  PolygonPictureStyle style;
  style.width = 700;
  style.height = 500;
  const DrawList list = velocityPolygonPicture(s, p, style);
  // Labels of the vertex markers: the pole with O and C (both fixed), a, b and a_4.
  std::vector<std::string> labels;
  for (const Text& t : list.texts)
    if (t.names.kind == ItemKind::Marker) labels.push_back(text(t));
  EXPECT_EQ(labels, (std::vector<std::string>{"o, c", "a", "b", "a_4"}));
  // Markers: the pole first, then the other vertices in order (O and C merged into it).
  ASSERT_EQ(list.markers.size(), 4u);
  const Eigen::Vector3f pole = list.markers[0].position;
  const int order[3] = {1, 3, 4};  // A, B, A_on_lever among the polygon's vertices O A C B A4
  double k = 0.0;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d tip = p.vertices[std::size_t(order[i])].tip;
    const Eigen::Vector3f m = list.markers[std::size_t(i + 1)].position - pole;
    // The overlay camera's world is (x, height - y): the polygon's axes, not mirrored.
    if (k == 0.0) k = double(m.norm()) / tip.norm();
    EXPECT_NEAR(m.x(), k * tip.x(), 1e-3);
    EXPECT_NEAR(m.y(), k * tip.y(), 1e-3);
  }
  EXPECT_GT(k, 100.0);  // fitted: a few hundred pixels per m/s
  // Inside the panel.
  for (const Marker& m : list.markers) {
    EXPECT_GT(m.position.x(), 0.0f);
    EXPECT_LT(m.position.x(), 700.0f);
    EXPECT_GT(m.position.y(), 0.0f);
    EXPECT_LT(m.position.y(), 500.0f);
  }
}

TEST(PolygonPicture, AccelerationPartsHeadToTail) {
  const Scene s = quickReturn();
  Data d(s.model);
  evaluate(s.model, d, 0.5);
  const AccelerationPolygon p = accelerationPolygon(s.model, d, s.graphical.polygons);
  const DrawList list = accelerationPolygonPicture(s, p, PolygonPictureStyle{});
  std::vector<std::string> labels;
  for (const Text& t : list.texts)
    if (t.names.kind == ItemKind::Marker) labels.push_back(text(t));
  EXPECT_EQ(labels,
            (std::vector<std::string>{"o\u2032, c\u2032", "a\u2032", "b\u2032", "a\u2032_4"}));
  // Head to tail: every arrow starts at the pole, at a vertex, or where another arrow ends
  // (the tangential part after the normal one, the sliding part after the Coriolis one).
  ASSERT_GE(list.arrows.size(), 6u);
  int chained = 0;
  for (const Arrow& a : list.arrows) {
    bool at_vertex = false, after_arrow = false;
    for (const Marker& m : list.markers)
      at_vertex = at_vertex || (a.tail - m.position).norm() < 1e-3f;
    for (const Arrow& b : list.arrows)
      after_arrow = after_arrow || (a.tail - b.head).norm() < 1e-3f;
    EXPECT_TRUE(at_vertex || after_arrow);
    chained += after_arrow && !at_vertex;
  }
  EXPECT_GE(chained, 3);  // the lever's two tangential parts and the sliding part
}

bool hasWord(const DrawList& list, const std::string& word) {
  for (const Text& t : list.texts)
    for (const TextSpan& x : t.spans)
      if (x.text == word) return true;
  return false;
}

TEST(PolygonPicture, TheKeyNamesCoriolisOnlyWhenAPointSlides) {
  const Scene qr = quickReturn();
  const Scene fb =
      loadSceneFile(std::string(KINVIZ_SOURCE_DIR) + "/assets/scenes/four_bar_polygons.yaml");
  for (const Scene* s : {&qr, &fb}) {
    Data d(s->model);
    evaluate(s->model, d, 0.5);
    const DrawList a =
        accelerationPolygonPicture(*s, accelerationPolygon(s->model, d, s->graphical.polygons), {});
    const DrawList v =
        velocityPolygonPicture(*s, velocityPolygon(s->model, d, s->graphical.polygons), {});
    const bool slides = s == &qr;
    EXPECT_EQ(hasWord(a, "Coriolis"), slides) << s->name;
    EXPECT_EQ(hasWord(v, "sliding"), slides) << s->name;
    EXPECT_TRUE(hasWord(a, "tangential")) << s->name;
  }
}

}  // namespace
}  // namespace kinviz::render
