#include "app/commands/panels_figure.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "app/io/scene_source.hpp"
#include "render/text/label_markup.hpp"

namespace kinviz {
namespace {

render::ViewOptions optionsFor(const Scene& scene, float scale = 1.0f) {
  render::ViewOptions v;
  v.scale = scale;
  std::tie(v.width, v.height) = scenePanelsSize(scene, scale);
  return v;
}

std::string plain(const render::DrawList& list, const render::FinishedLabel& label) {
  return render::plainText(list.texts[std::size_t(label.text)].spans);
}

TEST(PanelsFigure, EulerSequenceHasFourPanelsCaptionsArrowsAndATitle) {
  const Scene scene = loadScene("euler_zxz_panels");
  ASSERT_EQ(scene.panels.panels.size(), 4u);
  const render::ViewOptions v = optionsFor(scene);
  const render::Composition c = scenePanelsComposition(scene, v);
  EXPECT_EQ(c.width, v.width);
  EXPECT_EQ(c.height, v.height);
  ASSERT_EQ(c.panels.size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) {
    const render::CompositionPanel& p = c.panels[k];
    EXPECT_TRUE(p.list.finished.done);
    // Each panel has the default size and its list that size.
    EXPECT_EQ(p.rect.w, kPanelWidthPx);
    EXPECT_EQ(p.rect.h, kPanelHeightPx);
    EXPECT_EQ(p.list.width, p.rect.w);
    EXPECT_EQ(p.rect.y, c.panels[0].rect.y);
    if (k > 0) {
      EXPECT_GT(p.rect.x, c.panels[k - 1].rect.x + c.panels[k - 1].rect.w);
    }
  }
  // One arrow between each pair of neighbours, across the gap at mid height.
  const render::FinishedPicture& o = c.overlay.finished;
  ASSERT_EQ(o.arrows.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    const render::PanelRect& a = c.panels[k].rect;
    const render::PanelRect& b = c.panels[k + 1].rect;
    EXPECT_GT(o.arrows[k].tail.x(), float(a.x + a.w));
    EXPECT_LT(o.arrows[k].tip.x(), float(b.x));
    EXPECT_NEAR(o.arrows[k].tail.y(), float(b.y) + 0.5f * float(b.h), 1.0f);
  }
  // The labels: the arrows' (above them, between the panels), the captions (under their
  // panels, centred) and the title (above all panels).
  int captions = 0, arrow_labels = 0, titles = 0;
  for (const render::FinishedLabel& l : o.labels) {
    const std::string text = plain(c.overlay, l);
    const float cx = 0.5f * (l.ink.x0 + l.ink.x1);
    if (text.rfind("R_", 0) == 0) {
      ++arrow_labels;
      EXPECT_LT(l.ink.y1, float(c.panels[0].rect.y) + 0.5f * float(c.panels[0].rect.h));
      continue;
    }
    if (l.ink.y1 < float(c.panels[0].rect.y)) {
      ++titles;
      EXPECT_NEAR(cx, 0.5f * float(c.width), 2.0f);
      continue;
    }
    ++captions;
    const render::PanelRect& under = c.panels[std::size_t(captions - 1)].rect;
    EXPECT_GT(l.ink.y0, float(under.y + under.h)) << text;
    EXPECT_NEAR(cx, float(under.x) + 0.5f * float(under.w), 0.5f * float(under.w)) << text;
  }
  EXPECT_EQ(captions, 4);
  EXPECT_EQ(arrow_labels, 3);
  EXPECT_EQ(titles, 1);
}

TEST(PanelsFigure, GhostTriadsAreFadedUnderThePanelsOwn) {
  const Scene scene = loadScene("euler_zxz_panels");
  const render::Composition c = scenePanelsComposition(scene, optionsFor(scene));
  // Panel 1 shows I alone, panel 2 B' with I faded: three faded axes more.
  const render::DrawList& first = c.panels[0].list;
  const render::DrawList& second = c.panels[1].list;
  int faded = 0;
  for (const render::Arrow& a : second.arrows)
    if (a.quantity == render::Quantity::FrameAxis && a.color.a < 0.5f) ++faded;
  EXPECT_EQ(faded, 3);
  for (const render::Arrow& a : first.arrows) EXPECT_EQ(a.color.a, 1.0f);
  // The faded axes come first (drawn under), and every label still names an arrow of its own
  // colour.
  EXPECT_LT(second.arrows.front().color.a, 0.5f);
  for (const render::Text& t : second.texts) {
    if (t.names.kind != render::ItemKind::Arrow) continue;
    const render::Arrow& a = second.arrows.at(std::size_t(t.names.index));
    EXPECT_EQ(a.color.a < 0.5f, t.color.a < 0.5f) << render::plainText(t.spans);
  }
  // All panels share one framing.
  EXPECT_EQ(first.camera.eye, second.camera.eye);
  EXPECT_EQ(first.camera.target, second.camera.target);
}

TEST(PanelsFigure, EachPanelDrawsTheAngleJustAppliedAndNoOther) {
  const Scene scene = loadScene("euler_zxz_panels");
  const render::Composition c = scenePanelsComposition(scene, optionsFor(scene));
  // Panel k (k > 0) has one angle arc, labelled with the Euler angle of rotation k, with an
  // arrowhead; the first panel (I) has none.
  const char* const angles[] = {"", "ψ", "θ", "φ"};
  for (std::size_t k = 0; k < 4; ++k) {
    const render::DrawList& list = c.panels[k].list;
    std::vector<std::string> labels;
    for (const render::Text& t : list.texts)
      if (t.names.kind == render::ItemKind::Polyline) labels.push_back(render::plainText(t.spans));
    if (k == 0) {
      EXPECT_TRUE(labels.empty()) << labels.front();
      continue;
    }
    ASSERT_EQ(labels.size(), 1u) << "panel " << k;
    EXPECT_EQ(labels[0], angles[k]);
    // The arc: a polyline of many points, its label names it.
    for (const render::Text& t : list.texts) {
      if (t.names.kind != render::ItemKind::Polyline) continue;
      EXPECT_GT(list.polylines.at(std::size_t(t.names.index)).points.size(), 8u);
    }
    int heads = 0;
    for (const render::Arrow& a : list.arrows)
      if (a.quantity == render::Quantity::Other) ++heads;
    EXPECT_EQ(heads, 1) << "panel " << k;
  }
}

TEST(PanelsFigure, GhostNamesAreLeftOutAndAKeptAxisIsOneLabel) {
  const Scene scene = loadScene("euler_zxz_panels");
  const render::Composition c = scenePanelsComposition(scene, optionsFor(scene));
  const auto faded = [&](std::size_t k) {
    std::vector<std::string> out;
    for (const render::Text& t : c.panels[k].list.texts)
      if (t.color.a < 0.5f) out.push_back(render::plainText(t.spans));
    std::sort(out.begin(), out.end());
    return out;
  };
  // Panel 2 (B' after psi about z): I's name goes (its origin is B''s), its axis letters stay;
  // likewise in panels 3 and 4.
  EXPECT_EQ(faded(1), (std::vector<std::string>{"x_I", "y_I", "z_I"}));
  EXPECT_EQ(faded(2), (std::vector<std::string>{"x_B′", "y_B′", "z_B′"}));
  EXPECT_EQ(faded(3), (std::vector<std::string>{"x_B″", "y_B″", "z_B″"}));
  // The axis each rotation kept is one label naming the ghost's axis and the panel's, in the
  // panel's colour: z_I = z_B' (about z), x_B' = x_B'' (about x'), z_B'' = z_B (about z'').
  const char* kept[] = {"z_I", "x_B′", "z_B″"};
  const char* own[] = {"z_B′", "x_B″", "z_B"};
  for (std::size_t k = 1; k < 4; ++k) {
    const render::DrawList& list = c.panels[k].list;
    int joined = 0;
    for (const render::FinishedLabel& l : list.finished.labels) {
      if (l.also_names.empty()) continue;
      ++joined;
      EXPECT_EQ(plain(list, l), kept[k - 1]) << "panel " << k;
      ASSERT_EQ(l.also_names.size(), 1u);
      const render::Arrow& a = list.arrows[std::size_t(l.also_names[0].index)];
      EXPECT_EQ(a.color.a, 1.0f) << "panel " << k;  // the panel's own axis
      EXPECT_EQ(l.color.a, 1.0f) << "panel " << k;
      for (const render::Text& t : list.texts) {
        if (t.names == l.also_names[0] && t.anchor == a.head) {
          EXPECT_EQ(render::plainText(t.spans), own[k - 1]) << "panel " << k;
        }
      }
    }
    EXPECT_EQ(joined, 1) << "panel " << k;
  }
  // The panel's own labels all stay: three axes and the frame's name in each.
  for (std::size_t k = 0; k < 4; ++k) {
    int own_labels = 0;
    for (const render::Text& t : c.panels[k].list.texts)
      if (t.color.a == 1.0f && t.names.kind == render::ItemKind::Arrow) ++own_labels;
    EXPECT_EQ(own_labels, 4) << "panel " << k;
  }
}

TEST(PanelsFigure, AnUnknownLayerIsASceneErrorAtItsPlace) {
  const Scene scene = parseScene(
      "frames:\n  - name: A\npanels:\n  list:\n    - {time: 0, hide: [gird]}\n", "p.yaml");
  try {
    scenePanelsComposition(scene, optionsFor(scene));
    FAIL() << "no error";
  } catch (const SceneError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("p.yaml:5:24: panel hide: unknown layer 'gird' (did "
                                          "you mean 'grid'?), expected one of: bodies",
                                          0),
              0u)
        << e.what();
  }
}

TEST(PanelsFigure, TooSmallASizeIsAnError) {
  const Scene scene = loadScene("euler_zxz_panels");
  render::ViewOptions v;
  v.width = 300;
  v.height = 200;
  EXPECT_THROW(scenePanelsComposition(scene, v), std::invalid_argument);
}

}  // namespace
}  // namespace kinviz
