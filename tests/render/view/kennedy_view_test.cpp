// Kennedy's construction in the scene view: the six-bar's 15 instant centres as labelled markers
// at the centres the construction finds, and two dashed lines per secondary centre.
#include <gtest/gtest.h>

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

}  // namespace
}  // namespace kinviz::render
