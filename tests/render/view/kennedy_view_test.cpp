// Kennedy's construction in the scene view: the six-bar's 15 instant centres as labelled markers
// at the centres the construction finds, and two dashed lines per secondary centre.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "kinematics/graphical/kennedy_construction.hpp"
#include "render/view/scene_view.hpp"

namespace kinviz::render {
namespace {

TEST(KennedyView, SixBarShowsItsFifteenCentresAndTheirLines) {
  const Scene s = loadSceneFile(std::string(KINVIZ_SOURCE_DIR) + "/assets/scenes/six_bar.yaml");
  ViewOptions options;
  options.width = 1600;
  options.height = 1000;
  SceneView view(s, options);
  Data d(s.model);
  evaluate(s.model, d, 0.4);
  const DrawList list = view.buildFigure(d);
  const KennedyConstruction k = kennedyConstruction(s.model, d, s.graphical.instant_centres);
  std::set<std::string> labels;
  int at_centres = 0;
  for (const Text& t : list.texts) {
    if (t.spans.size() != 2 || t.spans[0].text != "I" || t.names.kind != ItemKind::Marker) continue;
    labels.insert(t.spans[1].text);
    const Eigen::Vector3f at = list.markers[std::size_t(t.names.index)].position;
    for (const KennedyCentre& c : k.centres)
      at_centres += (at.head<2>() - c.I_r_OC.head<2>().cast<float>()).norm() < 1e-5f;
  }
  EXPECT_EQ(labels.size(), 15u);
  EXPECT_TRUE(labels.count("12") && labels.count("35") && labels.count("56"));
  EXPECT_EQ(at_centres, 15);
  int dashed = 0;
  for (const Polyline& p : list.polylines) dashed += p.dashed && p.points.size() == 2;
  EXPECT_GE(dashed, 2 * 8);
  // Without the ICR layer, none of it.
  options.layers.icr = false;
  view.setOptions(options);
  const DrawList bare = view.buildFigure(d);
  for (const Text& t : bare.texts) EXPECT_FALSE(t.spans.size() == 2 && t.spans[0].text == "I");
}

TEST(KennedyView, StepsRevealTheCentresInTheOrderFound) {
  const Scene s = loadSceneFile(std::string(KINVIZ_SOURCE_DIR) + "/assets/scenes/six_bar.yaml");
  ViewOptions options;
  options.width = 1000;
  options.height = 1000;
  Data d(s.model);
  evaluate(s.model, d, 0.4);
  for (const int steps : {0, 1, 5, 8}) {
    options.kennedy_steps = steps;
    SceneView view(s, options);
    const DrawList list = view.buildFigure(d);
    int centres = 0, dashed = 0;
    for (const Text& t : list.texts)
      centres += t.names.kind == ItemKind::Marker && !t.spans.empty() && t.spans[0].text == "I";
    for (const Polyline& p : list.polylines) dashed += p.dashed && p.points.size() == 2;
    EXPECT_EQ(centres, 7 + steps) << steps;
    // The two Kennedy lines of the last step only.
    EXPECT_EQ(dashed, steps == 0 ? 0 : 2) << steps;
  }
}

TEST(KennedyView, ACentreAtInfinityIsDrawnAsItsDirection) {
  // The quick-return's block slides along the lever: their centre is at infinity, perpendicular
  // to the lever.
  const Scene s =
      loadSceneFile(std::string(KINVIZ_SOURCE_DIR) + "/assets/scenes/quick_return.yaml");
  ViewOptions options;
  SceneView view(s, options);
  Data d(s.model);
  evaluate(s.model, d, 0.5);
  const KennedyConstruction k = kennedyConstruction(s.model, d, s.graphical.instant_centres);
  const DrawList list = view.buildFigure(d);
  int at_infinity = 0;
  for (const KennedyCentre& c : k.centres) at_infinity += c.at_infinity;
  ASSERT_GE(at_infinity, 1);
  int arrows = 0;
  for (const Text& t : list.texts) {
    if (t.names.kind != ItemKind::Arrow || t.spans.empty() || t.spans.back().text != " \u221e")
      continue;
    const Arrow& a = list.arrows[std::size_t(t.names.index)];
    EXPECT_TRUE(a.double_head);
    const Eigen::Vector3f dir = (a.head - a.tail).normalized();
    bool along = false;
    for (const KennedyCentre& c : k.centres)
      along = along || (c.at_infinity &&
                        std::abs(std::abs(dir.dot(c.direction.cast<float>())) - 1.0f) < 1e-4f);
    EXPECT_TRUE(along);
    ++arrows;
  }
  EXPECT_EQ(arrows, at_infinity);
}

}  // namespace
}  // namespace kinviz::render
