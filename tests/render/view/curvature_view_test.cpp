// The curvature of the four-bar coupler's motion in the scene view: markers P, W, Q and K0 at
// the instant centre, the inflection pole, the acceleration pole and the centre of curvature of
// K's path, and the osculating circle through K about K0.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "kinematics/graphical/curvature.hpp"
#include "render/view/scene_view.hpp"

namespace kinviz::render {
namespace {

std::string text(const Text& t) {
  std::string s;
  for (const TextSpan& x : t.spans) s += x.text;
  return s;
}

TEST(CurvatureView, FourBarCouplerPolesAndOsculatingCircle) {
  const Scene s =
      loadSceneFile(std::string(KINVIZ_SOURCE_DIR) + "/assets/scenes/four_bar_curvature.yaml");
  ViewOptions options;
  SceneView view(s, options);
  Data d(s.model);
  evaluate(s.model, d, 2.6);  // the figure time: both circles beside the mechanism
  const DrawList list = view.buildFigure(d);
  const BodyCurvature c =
      bodyCurvature(s.model, d, s.graphical.curvature_body, s.graphical.curvature_points);
  ASSERT_TRUE(c.turning);
  ASSERT_EQ(c.points.size(), 1u);
  std::map<std::string, Eigen::Vector3f> at;
  for (const Text& t : list.texts)
    if (t.names.kind == ItemKind::Marker)
      at[text(t)] = list.markers[std::size_t(t.names.index)].position;
  const auto near = [](const Eigen::Vector3f& a, const Eigen::Vector3d& b) {
    return (a.head<2>() - b.head<2>().cast<float>()).norm() < 1e-5f;
  };
  ASSERT_TRUE(at.count("P") && at.count("W") && at.count("Q") && at.count("K0"));
  EXPECT_TRUE(near(at["P"], c.I_r_OP));
  EXPECT_TRUE(near(at["Q"], c.I_r_OQ));
  EXPECT_TRUE(near(at["W"], 2.0 * c.inflection_centre - c.I_r_OP));
  EXPECT_TRUE(near(at["K0"], c.points[0].I_r_OC));
  // A solid polyline whose points all lie at the radius of curvature from K0: the osculating
  // circle, and it passes through K.
  const Eigen::Vector3d K = pointState(s.model, d, s.model.pointIndex("K")).I_r_OP;
  EXPECT_NEAR((K - c.points[0].I_r_OC).head<2>().norm(), c.points[0].radius, 1e-9);
  int osculating = 0;
  for (const Polyline& p : list.polylines) {
    if (p.dashed || p.points.size() < 10) continue;
    bool on = true;
    for (const Eigen::Vector3f& q : p.points)
      on = on && std::abs((q.head<2>() - c.points[0].I_r_OC.head<2>().cast<float>()).norm() -
                          float(c.points[0].radius)) < 1e-4f;
    osculating += on;
  }
  EXPECT_GE(osculating, 1);
  // Without the ICR layer, none of it.
  options.layers.icr = false;
  view.setOptions(options);
  for (const Text& t : view.buildFigure(d).texts) EXPECT_NE(text(t), "Q");
}

}  // namespace
}  // namespace kinviz::render
