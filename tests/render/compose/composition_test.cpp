#include "render/compose/composition.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "render/backends/gl/gl_renderer.hpp"
#include "render/backends/vector/vector_backend.hpp"
#include "render/finish/picture.hpp"

namespace kinviz::render {
namespace {

bool overlaps(const PanelRect& a, const PanelRect& b) {
  return a.x < b.x + b.w && b.x < a.x + a.w && a.y < b.y + b.h && b.y < a.y + a.h;
}

TEST(PanelGrid, OneRowOfEqualPanelsInsideTheMarginsAndBands) {
  GridRequest r;
  r.count = 4;
  r.width = 1600;
  r.height = 520;
  r.title = true;
  r.captions = true;
  r.gap_px = 80;
  const GridLayout g = panelGrid(r);
  ASSERT_EQ(g.panels.size(), 4u);
  EXPECT_EQ(g.columns, 4);
  EXPECT_EQ(g.rows, 1);
  const float margin = kGridMarginPx, title_band = kTitlePx * 1.9f;
  for (std::size_t k = 0; k < 4; ++k) {
    const PanelRect& p = g.panels[k];
    EXPECT_EQ(p.w, g.panels[0].w);
    EXPECT_EQ(p.h, g.panels[0].h);
    EXPECT_EQ(p.y, g.panels[0].y);
    EXPECT_GE(p.x, margin);
    EXPECT_LE(p.x + p.w, 1600 - margin);
    EXPECT_GE(float(p.y), margin + title_band - 1);
    // The caption is centred under its panel, inside the output, below the panel.
    EXPECT_FLOAT_EQ(g.captions[k].x(), float(p.x) + 0.5f * float(p.w));
    EXPECT_GT(g.captions[k].y(), float(p.y + p.h) + 0.5f * kCaptionPx);
    EXPECT_LE(g.captions[k].y(), 520 - margin);
    if (k > 0) {
      // The arrow gap between neighbours (within the rounding of a pixel).
      EXPECT_NEAR(p.x - (g.panels[k - 1].x + g.panels[k - 1].w), 80, 1);
      EXPECT_FALSE(overlaps(p, g.panels[k - 1]));
    }
  }
  EXPECT_GT(g.title_baseline, margin);
  EXPECT_LT(g.title_baseline, float(g.panels[0].y));
  // The panels take the room there is: less than a pixel per panel is left to the rounding.
  EXPECT_GE(4 * g.panels[0].w + 3 * 80 + 2 * margin, 1600 - 4);
}

TEST(PanelGrid, ColumnsWrapIntoRowsWithALeadGap) {
  GridRequest r;
  r.count = 3;
  r.columns = 2;
  r.width = 1000;
  r.height = 800;
  r.captions = true;
  r.gap_px = 60;
  r.lead_gap = true;
  const GridLayout g = panelGrid(r);
  ASSERT_EQ(g.panels.size(), 3u);
  EXPECT_EQ(g.rows, 2);
  EXPECT_EQ(g.panels[2].x, g.panels[0].x);
  EXPECT_GT(g.panels[2].y, g.panels[0].y + g.panels[0].h + kCaptionPx);
  EXPECT_GE(g.panels[0].x, int(kGridMarginPx + 60) - 1);  // room for an arrow into the row
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j) EXPECT_FALSE(overlaps(g.panels[i], g.panels[j]));
}

TEST(PanelGrid, RejectsWhatDoesNotFit) {
  GridRequest r;
  r.count = 40;
  r.width = 400;
  r.height = 300;
  EXPECT_THROW(panelGrid(r), std::invalid_argument);
  r.count = 0;
  EXPECT_THROW(panelGrid(r), std::invalid_argument);
}

TEST(ArrowBetween, AcrossTheGapOfARowAndIntoTheLeadGapOfTheNextRow) {
  const PanelRect a{20, 50, 300, 200}, b{400, 50, 300, 200}, c{100, 300, 300, 200};
  Eigen::Vector2f tail, head, label;
  arrowBetween(a, b, 80, 1.0f, tail, head, label);
  EXPECT_GT(tail.x(), 320);
  EXPECT_LT(head.x(), 400);
  EXPECT_LT(tail.x(), head.x());
  EXPECT_FLOAT_EQ(tail.y(), 150);
  EXPECT_FLOAT_EQ(head.y(), 150);
  EXPECT_FLOAT_EQ(label.x(), 0.5f * (tail.x() + head.x()));
  EXPECT_LT(label.y(), 150);
  arrowBetween(b, c, 80, 1.0f, tail, head, label);
  EXPECT_FLOAT_EQ(head.y(), 400);
  EXPECT_LT(head.x(), 100);
  EXPECT_GE(tail.x(), 100 - 80);
  EXPECT_LT(tail.x(), head.x());
}

TEST(ArrowGap, HoldsTheWidestLabel) {
  const float narrow = arrowGapPx({"x"}, 1.0f);
  const float wide = arrowGapPx({"x", "a rather long arrow label"}, 1.0f);
  EXPECT_GE(narrow, 56.0f);
  EXPECT_GT(wide, 200.0f);
  EXPECT_NEAR(arrowGapPx({"a rather long arrow label"}, 2.0f), 2 * wide, 1.0f);
}

// Two plain panels (red and blue backgrounds) on grey, an overlay arrow and a caption.
Composition twoPanels() {
  Composition c;
  c.width = 300;
  c.height = 120;
  c.background = {0.5f, 0.5f, 0.5f, 1};
  const auto panel = [](PanelRect rect, Color bg) {
    CompositionPanel p;
    p.rect = rect;
    p.list.width = rect.w;
    p.list.height = rect.h;
    p.list.background = bg;
    return p;
  };
  c.panels.push_back(panel({10, 10, 100, 80}, {1, 0, 0, 1}));
  c.panels.push_back(panel({190, 10, 100, 80}, {0, 0, 1, 1}));
  c.overlay = overlayList(c.width, c.height, 1.0f);
  CompositionOverlay o(c.overlay);
  o.arrow({115, 50}, {185, 50}, {0, 0.6f, 0, 1}, 6.0f, 14.0f);
  o.text("caption", {150, 112}, 14, Align::Center, {0, 0, 0, 1});
  finishComposition(c);
  return c;
}

void expectPixel(const Image& img, int x, int y, int r, int g, int b) {
  const std::uint8_t* p = img.pixel(x, y);
  EXPECT_NEAR(p[0], r, 3) << x << "," << y;
  EXPECT_NEAR(p[1], g, 3) << x << "," << y;
  EXPECT_NEAR(p[2], b, 3) << x << "," << y;
}

void expectTwoPanels(const Image& img) {
  ASSERT_EQ(img.width, 300);
  ASSERT_EQ(img.height, 120);
  expectPixel(img, 5, 5, 128, 128, 128);     // the composition's background
  expectPixel(img, 60, 50, 255, 0, 0);       // panel 1
  expectPixel(img, 240, 50, 0, 0, 255);      // panel 2
  expectPixel(img, 150, 50, 0, 153, 0);      // the overlay's arrow between them
  expectPixel(img, 150, 30, 128, 128, 128);  // above the arrow
}

TEST(Composition, CpuRasterDrawsPanelsInTheirRectanglesAndTheOverlayOver) {
  expectTwoPanels(renderRaster(twoPanels()));
}

TEST(Composition, GlDrawsEachPanelIntoItsViewport) {
  static GlRenderer* const renderer = new GlRenderer();  // never destroyed (see gl_renderer_test)
  Image img;
  renderer->render(twoPanels(), img);
  expectTwoPanels(img);
}

TEST(Composition, VectorDocumentHasEveryPanel) {
  const std::vector<std::uint8_t> bytes = renderVector(twoPanels(), {VectorFormat::Svg, 96});
  const std::string doc(bytes.begin(), bytes.end());
  EXPECT_NE(doc.find("fill:rgb(100%,0%,0%)"), std::string::npos);
  EXPECT_NE(doc.find("fill:rgb(0%,0%,100%)"), std::string::npos);
  EXPECT_NE(doc.find("width=\"225pt\" height=\"90pt\""), std::string::npos);
}

TEST(Composition, BackendsRejectUnfinishedOrMisfitPanels) {
  Composition c = twoPanels();
  c.panels[0].list.finished.done = false;
  EXPECT_THROW(renderRaster(c), std::invalid_argument);
  c = twoPanels();
  c.panels[1].rect.w = 90;
  EXPECT_THROW(renderRaster(c), std::invalid_argument);
}

}  // namespace
}  // namespace kinviz::render
