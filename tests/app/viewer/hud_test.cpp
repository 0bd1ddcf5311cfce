// The --hud overlay: its text from evaluated data, and its pixels only in its corner of the
// frame (GL test, OSMesa).

#include "app/viewer/hud.hpp"

#include <gtest/gtest.h>

#include <cstdio>

#include "app/io/scene_source.hpp"
#include "render/view/scene_view.hpp"

namespace kinviz {
namespace {

TEST(Hud, LinesShowTimeAndEachCoordinatesValueRateAndAcceleration) {
  const Scene scene = loadScene("two_link");
  Data data(scene.model);
  evaluate(scene.model, data, 0.5);
  const std::vector<std::string> lines = hudLines(scene.model, data);
  ASSERT_EQ(lines.size(), 1 + scene.model.coordinates.size());
  EXPECT_EQ(lines[0], "t = 0.500 s");
  for (std::size_t i = 0; i < scene.model.coordinates.size(); ++i) {
    char name[64] = {0};
    double q = 0, qd = 0, qdd = 0;
    ASSERT_EQ(std::sscanf(lines[i + 1].c_str(), "%63s q %lf q' %lf q'' %lf", name, &q, &qd, &qdd),
              4)
        << lines[i + 1];
    EXPECT_EQ(name, scene.model.coordinates[i].name);
    EXPECT_NEAR(q, data.q[i].v, 5e-5);
    EXPECT_NEAR(qd, data.q[i].d, 5e-5);
    EXPECT_NEAR(qdd, data.q[i].dd, 5e-5);
  }
  // theta2 = pi/3 + 0.6 sin(1.4 t): q' = 0.84 cos(1.4 t) at t = 0.5.
  char expected[64];
  std::snprintf(expected, sizeof expected, "q' %+.4f", 0.84 * std::cos(0.7));
  EXPECT_NE(lines[2].find(expected), std::string::npos) << lines[2];
}

TEST(HudGl, DrawsIntoTheTopLeftCornerAndLeavesTheRestAlone) {
  const Scene scene = loadScene("two_link");
  render::ViewOptions vo;
  vo.width = 800;
  vo.height = 500;
  render::SceneView view(scene, vo);
  Data data(scene.model);
  evaluate(scene.model, data, 0.5);
  const render::DrawList list = view.build(data);
  render::GlRenderer renderer;
  render::Image plain, with_hud;
  renderer.render(list, plain);
  Hud hud;
  hud.render(renderer, list, scene.model, data, with_hud);
  ASSERT_EQ(with_hud.width, 800);
  int changed_in_corner = 0, changed_elsewhere = 0, dark_in_corner = 0;
  for (int y = 0; y < 500; ++y)
    for (int x = 0; x < 800; ++x) {
      const bool corner = x < 400 && y < 120;
      const std::uint8_t *a = plain.pixel(x, y), *b = with_hud.pixel(x, y);
      const bool differs = a[0] != b[0] || a[1] != b[1] || a[2] != b[2];
      (corner ? changed_in_corner : changed_elsewhere) += differs;
      dark_in_corner += corner && b[0] < 90 && b[1] < 90 && b[2] < 90;
    }
  EXPECT_GT(changed_in_corner, 5000) << "the HUD box";
  EXPECT_GT(dark_in_corner, 200) << "its text";
  EXPECT_EQ(changed_elsewhere, 0);
  // Without an overlay the renderer gives the same bytes again (the HUD leaves no GL state).
  render::Image again;
  renderer.render(list, again);
  EXPECT_EQ(again.rgba, plain.rgba);
}

}  // namespace
}  // namespace kinviz
