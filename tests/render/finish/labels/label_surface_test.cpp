// Labels that suit what is under them: the contrast ratio and the colour that stands out keep
// their definitions, the surface under a box is found among the shaded faces (none where part
// of the box is on the background), and in the finished dark figure of wheel_on_circle the
// label on the light fixed disc gets a halo of the disc's colour and text that stands out from
// it, a label mostly on the background keeps the theme's halo, one mostly on the light discs but
// across an edge the thin outline (a full dark halo would be a patch there); text over two faces
// of a box stands out from each, not from their average.
#include "render/finish/labels/label_surface.hpp"

#include <gtest/gtest.h>

#include "kinematics/multibody/evaluate.hpp"
#include "kinematics/scene/scene.hpp"
#include "render/finish/labels/label_halo.hpp"
#include "render/finish/picture.hpp"
#include "render/view/palette.hpp"
#include "render/view/view_options.hpp"
#include "tests/render/finished_still.hpp"

namespace kinviz::render {
namespace {

ShadedPolygon square(float x0, float y0, float x1, float y1, const Color& c) {
  ShadedPolygon p;
  p.points = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  p.color = c;
  p.inner_edge.assign(4, 0);
  return p;
}

TEST(LabelSurface, ContrastRatioAndStandingOut) {
  EXPECT_NEAR(contrastRatio({0, 0, 0, 1}, {1, 1, 1, 1}), 21.0f, 1e-3f);
  EXPECT_NEAR(contrastRatio({0.3f, 0.3f, 0.3f, 1}, {0.3f, 0.3f, 0.3f, 1}), 1.0f, 1e-6f);
  const Color disc{0.78f, 0.80f, 0.85f, 1}, text{0.925f, 0.937f, 0.957f, 0.9f};
  const Color out = standOut(text, disc, kSurfaceTextContrast);
  EXPECT_GE(contrastRatio(out, disc), kSurfaceTextContrast - 1e-3f);
  EXPECT_LT(contrastRatio(out, disc), kSurfaceTextContrast + 0.1f);  // no farther than needed
  EXPECT_EQ(out.a, text.a);
  const Color orange{1.0f, 0.655f, 0.149f, 1};
  const Color dark_orange = standOut(orange, disc, kSurfaceTextContrast);
  EXPECT_NEAR(dark_orange.g / dark_orange.r, orange.g / orange.r, 1e-4f);  // its hue
  // A colour that stands out already is kept.
  const Color ink{0.11f, 0.12f, 0.13f, 1};
  EXPECT_EQ(standOut(ink, disc, kSurfaceTextContrast).r, ink.r);
}

TEST(LabelSurface, SurfaceUnderABox) {
  const Color disc{0.8f, 0.8f, 0.8f, 1}, bar{0.3f, 0.3f, 0.3f, 1};
  std::vector<ShadedPolygon> faces{square(0, 0, 100, 100, disc)};
  const auto on = surfaceUnder({10, 10, 40, 30}, faces);
  ASSERT_TRUE(on);
  EXPECT_NEAR(on->r, 0.8f, 1e-6f);
  EXPECT_EQ(pointsOnSolids({10, 10, 40, 30}, faces), 9);
  // Across the edge: no surface; the left column and the middle one are on the solid.
  EXPECT_FALSE(surfaceUnder({90, 10, 120, 30}, faces));
  EXPECT_EQ(pointsOnSolids({90, 10, 120, 30}, faces), 3);
  Color mean;
  EXPECT_EQ(pointsOnSolids({70, 10, 120, 30}, faces, &mean), 6);
  EXPECT_NEAR(mean.g, 0.8f, 1e-6f);
  EXPECT_EQ(pointsOnSolids({200, 10, 220, 30}, faces), 0);
  // A dark bar drawn over the middle of the box: the disc is still most of it.
  faces.push_back(square(20, 0, 30, 100, bar));
  faces.back().mesh = 1;
  const auto crossed = surfaceUnder({10, 10, 40, 30}, faces);
  ASSERT_TRUE(crossed);
  EXPECT_NEAR(crossed->r, 0.8f, 1e-6f);
  // Two faces of one solid (a box's top and side) are one surface, averaged.
  std::vector<ShadedPolygon> box{square(0, 0, 100, 50, disc), square(0, 50, 100, 100, bar)};
  const auto top_and_side = surfaceUnder({10, 30, 40, 60}, box);
  ASSERT_TRUE(top_and_side);
  EXPECT_NEAR(top_and_side->r, (6 * 0.8f + 3 * 0.3f) / 9, 1e-5f);
  // A translucent face on top is not a surface to match.
  faces.push_back(square(0, 0, 100, 100, {0.2f, 0.2f, 0.9f, 0.3f}));
  faces.back().opaque = false;
  faces.back().mesh = 2;
  EXPECT_FALSE(surfaceUnder({10, 10, 40, 30}, faces));
}

TEST(LabelSurface, TextOverTwoFacesStandsOutFromEach) {
  // A box's light top and dark side under one label: the faces, once each, and their mean.
  const Color top{0.85f, 0.6f, 0.35f, 1}, side{0.3f, 0.2f, 0.1f, 1};
  std::vector<ShadedPolygon> box{square(0, 0, 100, 50, top), square(0, 50, 100, 100, side)};
  const auto under = surfaceFacesUnder({10, 30, 40, 60}, box);
  ASSERT_TRUE(under);
  ASSERT_EQ(under->faces.size(), 2u);
  EXPECT_NEAR(under->faces[0].r, top.r, 1e-6f);
  EXPECT_NEAR(under->faces[1].r, side.r, 1e-6f);
  EXPECT_NEAR(under->mean.r, (6 * top.r + 3 * side.r) / 9, 1e-5f);
  // Another solid under one of the nine points (a thin bar) is cut by the halo: not a face to
  // read against; one under a third of the box is.
  box.push_back(square(23, 40, 27, 50, {0.1f, 0.1f, 0.1f, 1}));
  box.back().mesh = 1;
  EXPECT_EQ(surfaceFacesUnder({10, 30, 40, 60}, box)->faces.size(), 2u);
  box.push_back(square(35, 0, 100, 100, {0.2f, 0.5f, 0.2f, 1}));
  box.back().mesh = 2;
  const auto beside = surfaceFacesUnder({10, 30, 40, 60}, box);
  ASSERT_TRUE(beside);
  ASSERT_EQ(beside->faces.size(), 3u);
  EXPECT_NEAR(beside->faces[2].g, 0.5f, 1e-6f);
  EXPECT_NEAR(beside->mean.r, (3 * top.r + 2 * side.r) / 5, 1e-5f);  // the box's faces only
  box.resize(2);

  // Against the mean alone the text would pass and be pale on the top: against both no colour
  // does, so nothing (the theme's halo carries the label).
  const Color white_text{0.95f, 0.95f, 0.95f, 1};
  // (a label mostly on the side: its mean is dark and near-white text stands out from it)
  const Color mean{(3 * top.r + 6 * side.r) / 9, (3 * top.g + 6 * side.g) / 9,
                   (3 * top.b + 6 * side.b) / 9, 1};
  EXPECT_GE(contrastRatio(standOut(white_text, mean, kSurfaceTextContrast), mean),
            kSurfaceTextContrast);
  EXPECT_LT(contrastRatio(standOut(white_text, mean, kSurfaceTextContrast), top), 2.5f);
  EXPECT_FALSE(standOutOfAll(white_text, {top, side, mean}, kSurfaceTextContrast));
  // Two light faces: dark text that stands out from the worse of them, no darker than needed.
  const Color light{0.9f, 0.9f, 0.85f, 1}, lighter{0.97f, 0.97f, 0.95f, 1};
  const Color teal{0.1f, 0.6f, 0.55f, 0.9f};
  const auto t = standOutOfAll(teal, {light, lighter}, kSurfaceTextContrast);
  ASSERT_TRUE(t);
  EXPECT_GE(std::min(contrastRatio(*t, light), contrastRatio(*t, lighter)),
            kSurfaceTextContrast - 1e-3f);
  EXPECT_LT(contrastRatio(*t, light), kSurfaceTextContrast + 0.1f);
  EXPECT_EQ(t->a, teal.a);
  EXPECT_NEAR(t->g / t->b, teal.g / teal.b, 1e-4f);  // its hue
  // One face: as standOut.
  const auto one = standOutOfAll(teal, {light}, kSurfaceTextContrast);
  ASSERT_TRUE(one);
  EXPECT_NEAR(one->g, standOut(teal, light, kSurfaceTextContrast).g, 1e-5f);
  // A colour that stands out from all already is kept.
  EXPECT_EQ(standOutOfAll({0.1f, 0.1f, 0.1f, 1}, {light, lighter}, kSurfaceTextContrast)->r, 0.1f);
}

const FinishedLabel* labelOf(const DrawList& list, const std::string& text) {
  for (const FinishedLabel& l : list.finished.labels)
    if (!list.texts[std::size_t(l.text)].spans.empty() &&
        list.texts[std::size_t(l.text)].spans.front().text == text)
      return &l;
  return nullptr;
}

TEST(LabelSurface, WheelOnCircleDarkFigure) {
  const Scene scene =
      loadSceneFile(std::string(KINVIZ_SOURCE_DIR) + "/assets/scenes/wheel_on_circle.yaml");
  ViewOptions options;
  options.width = 960;
  options.height = 600;
  options.theme = Theme::Dark;
  DrawList list = finishedStill(scene, options);
  const Palette& pal = palette(Theme::Dark);
  const std::vector<ShadedPolygon> faces = shadedSolids(list);

  // O, the fixed circle's centre, is labelled on the light disc.
  const FinishedLabel* o = labelOf(list, "O");
  ASSERT_NE(o, nullptr);
  const auto disc = surfaceUnder(o->ink, faces);
  ASSERT_TRUE(disc);
  EXPECT_GT(contrastRatio(*disc, pal.background), 7.0f);  // a light surface on a dark slide
  EXPECT_NEAR(o->halo_color.r, disc->r, 0.02f);
  EXPECT_NEAR(o->halo_color.g, disc->g, 0.02f);
  EXPECT_NEAR(o->halo_color.b, disc->b, 0.02f);
  EXPECT_GE(contrastRatio(o->color, *disc), kSurfaceTextContrast - 1e-3f);
  EXPECT_GT(o->halo_px, 0.0f);

  // Every label keeps a halo; those on the background keep the theme's.
  int on_background = 0, across = 0;
  for (const FinishedLabel& l : list.finished.labels) {
    EXPECT_GT(l.halo_px, 0.0f);
    const Box2 reach{l.ink.x0 - l.halo_px, l.ink.y0 - l.halo_px, l.ink.x1 + l.halo_px,
                     l.ink.y1 + l.halo_px};
    if (surfaceUnder(reach, faces)) continue;
    EXPECT_EQ(l.halo_color.r, pal.halo.r);
    EXPECT_EQ(l.halo_color.b, pal.halo.b);
    const float size = l.glyphs.empty() ? 0.0f : l.glyphs.front().size_px;
    Color solids;
    const Color halo{pal.halo.r, pal.halo.g, pal.halo.b, 1};
    if (pointsOnSolids(reach, faces, &solids) >= 5 &&
        contrastRatio(halo, solids) > kHaloPatchContrast) {
      ++across;
      EXPECT_NEAR(l.halo_px, kThinHaloPerSize * size, 1e-3f);
    } else {
      ++on_background;
      EXPECT_NEAR(l.halo_px, kHaloPerSize * size, 1e-3f);
    }
  }
  // Placement keeps every label off the solids' outlines (label_ink.hpp): none lies across a
  // disc's edge, mostly on solids but not wholly.
  EXPECT_GT(on_background, 0);
  EXPECT_EQ(across, 0);

  // A label put across the disc's edge, mostly on it, gets the thin outline.
  const FinishedLabel* o_label = labelOf(list, "O");
  ASSERT_NE(o_label, nullptr);
  FinishedLabel& moved = list.finished.labels[std::size_t(o_label - list.finished.labels.data())];
  const float size = moved.glyphs.front().size_px;
  bool found = false;
  for (float dx = 0; dx < float(list.width) && !found; dx += 2.0f) {
    FinishedLabel l = moved;
    for (FinishedGlyph& g : l.glyphs) g.x += dx;
    l.ink = {moved.ink.x0 + dx, moved.ink.y0, moved.ink.x1 + dx, moved.ink.y1};
    const Box2 reach{l.ink.x0 - l.halo_px, l.ink.y0 - l.halo_px, l.ink.x1 + l.halo_px,
                     l.ink.y1 + l.halo_px};
    Color solids;
    const Color halo{pal.halo.r, pal.halo.g, pal.halo.b, 1};
    const int on = pointsOnSolids(reach, faces, &solids);
    if (on < 6 || on > 8 || contrastRatio(halo, solids) <= kHaloPatchContrast) continue;
    found = true;
    const LabelHalo theme = labelHalo(list.texts[std::size_t(l.text)], list, size);
    l.halo_px = theme.px, l.halo_color = theme.color;
    l.color = list.texts[std::size_t(l.text)].color;
    moved = l;
    suitLabelsToSurfaces(list);
    EXPECT_NEAR(moved.halo_px, kThinHaloPerSize * size, 1e-3f);
    EXPECT_EQ(moved.halo_color.r, pal.halo.r);
  }
  EXPECT_TRUE(found);
}

}  // namespace
}  // namespace kinviz::render
