// Ghosts read the same on both themes: the opacity of a ghost over the dark theme's background
// gives it the lightness contrast the same opacity gives it over white; over white it is
// unchanged. In the draw list of double_pendulum (the ghosted second pendulum at 0.3) and of
// its stroboscope, every translucent body's blend with the background differs from the
// background by the same L* on the light and the dark theme.
#include "render/view/ghost_contrast.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "kinematics/multibody/evaluate.hpp"
#include "kinematics/scene/scene.hpp"
#include "render/solids/solid_polygons.hpp"
#include "render/view/scene_view.hpp"

namespace kinviz::render {
namespace {

Color over(const Color& c, const Color& bg) {
  return {bg.r + c.a * (c.r - bg.r), bg.g + c.a * (c.g - bg.g), bg.b + c.a * (c.b - bg.b), 1};
}

float contrast(const Color& c, const Color& bg) {
  return std::abs(lightness(over(c, bg)) - lightness(bg));
}

TEST(GhostContrast, Lightness) {
  EXPECT_NEAR(lightness({0, 0, 0, 1}), 0.0f, 1e-3f);
  EXPECT_NEAR(lightness({1, 1, 1, 1}), 100.0f, 1e-3f);
  EXPECT_NEAR(lightness({0.5f, 0.5f, 0.5f, 1}), 53.39f, 0.05f);  // sRGB 0.5 grey
}

TEST(GhostContrast, SameContrastOverWhiteAndDark) {
  const Color white{1, 1, 1, 1}, dark = palette(Theme::Dark).background;
  for (const Color base : {Color{0.29f, 0.47f, 0.76f, 1}, Color{0.53f, 0.59f, 0.67f, 1},
                           Color{0.42f, 0.48f, 0.54f, 1}}) {
    for (const float alpha : {0.12f, 0.3f, 0.35f}) {
      EXPECT_EQ(ghostOpacity(base, alpha, white), alpha);
      Color on_white = base, on_dark = base;
      on_white.a = alpha;
      on_dark.a = ghostOpacity(base, alpha, dark);
      EXPECT_NEAR(contrast(on_dark, dark), contrast(on_white, white), 0.1f);
    }
  }
  // A shaded dark blue link nearly vanishes at its plain opacity there.
  EXPECT_GT(ghostOpacity({0.2f, 0.33f, 0.53f, 1}, 0.3f, dark), 0.4f);
  // Opaque colours are no ghosts; a colour too close to the background gets the most there is.
  EXPECT_EQ(ghostOpacity({0.5f, 0.5f, 0.5f, 1}, 1.0f, dark), 1.0f);
  EXPECT_EQ(ghostOpacity(dark, 0.3f, dark), kMaxGhostOpacity);
}

TEST(GhostContrast, DoublePendulumGhostsOnBothThemes) {
  const Scene scene =
      loadSceneFile(std::string(KINVIZ_SOURCE_DIR) + "/assets/scenes/double_pendulum.yaml");
  Data now(scene.model), before(scene.model);
  evaluate(scene.model, now, 6.0);
  evaluate(scene.model, before, 5.5);
  std::vector<float> light_contrast, light_alpha;
  for (const Theme theme : {Theme::Light, Theme::Dark}) {
    ViewOptions options;
    options.width = 960;
    options.height = 600;
    options.theme = theme;
    const SceneView view(scene, options);
    const DrawList list = view.buildFigure(now, {&before});
    // Each translucent body as it is lit toward the eye, blended over the background; and at
    // the opacity of the light theme (what the dark theme would draw without ghostOpacity).
    const Eigen::Vector3f eye = (list.camera.eye - list.camera.target).normalized();
    std::vector<float> seen, plain, alpha;
    for (const Mesh& m : list.meshes) {
      if (!(m.color.a < 1)) continue;
      Color lit = shadeSurface(list, m.color, eye, m.pose.translation(), false);
      seen.push_back(contrast(lit, list.background));
      alpha.push_back(m.color.a);
      if (theme == Theme::Dark) {
        lit.a = light_alpha[alpha.size() - 1];
        plain.push_back(contrast(lit, list.background));
      }
    }
    // The strobe ghost's four links and the ghosted pendulum's two.
    ASSERT_EQ(seen.size(), 6u);
    if (theme == Theme::Light) {
      light_contrast = seen;
      light_alpha = alpha;
      continue;
    }
    for (std::size_t i = 0; i < seen.size(); ++i) {
      std::printf(
          "ghost body %zu: light alpha %.3f dL* %.1f; dark alpha %.3f dL* %.1f (at the "
          "light alpha %.1f)\n",
          i, light_alpha[i], light_contrast[i], alpha[i], seen[i], plain[i]);
      EXPECT_NEAR(seen[i], light_contrast[i], 0.1f) << i;
    }
    // The ghosted blue first link (drawn at 0.3): at its plain opacity it has 70% of its contrast
    // on white.
    EXPECT_LT(plain[4], 0.75f * light_contrast[4]);
  }
}

}  // namespace
}  // namespace kinviz::render
