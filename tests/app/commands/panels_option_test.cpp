#include "app/commands/panels_option.hpp"

#include <gtest/gtest.h>

#include <string>

#include "app/cli/args.hpp"
#include "app/commands/panels_figure.hpp"
#include "app/io/scene_source.hpp"
#include "render/text/label_markup.hpp"

namespace kinviz {
namespace {

void expectUsageError(const std::string& list, std::optional<int> columns,
                      const std::string& message) {
  const Scene scene = loadScene("slider_crank");
  try {
    panelsAtTimes(scene, list, columns);
    FAIL() << "no error for '" << list << "', expected " << message;
  } catch (const UsageError& e) {
    EXPECT_EQ(std::string(e.what()), message);
  }
}

TEST(PanelsOption, OnePanelPerInstantCaptionedWithItsTime) {
  const Scene scene = loadScene("slider_crank");
  const ScenePanels p = panelsAtTimes(scene, "0:1.5:0.5", std::nullopt);
  ASSERT_EQ(p.panels.size(), 4u);
  EXPECT_EQ(p.columns, 4);
  EXPECT_TRUE(p.title.empty());
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_DOUBLE_EQ(p.panels[k].time, 0.5 * double(k));
    EXPECT_EQ(p.panels[k].time_caption, std::optional<int>(1));  // 0.0, 0.5, 1.0, 1.5
    EXPECT_FALSE(p.panels[k].frames);                            // the scene's own triads
    EXPECT_FALSE(p.panels[k].arrow);
  }
}

TEST(PanelsOption, RowsOfAtMostFourAsEvenAsCanBe) {
  const Scene scene = loadScene("slider_crank");
  EXPECT_EQ(panelsAtTimes(scene, "0,1,2", std::nullopt).columns, 3);
  EXPECT_EQ(panelsAtTimes(scene, "0,0.5,1,1.5,2", std::nullopt).columns, 3);  // 3 + 2
  EXPECT_EQ(panelsAtTimes(scene, "0:2.5:0.5", std::nullopt).columns, 3);      // 3 + 3
  EXPECT_EQ(panelsAtTimes(scene, "0:3:0.375", std::nullopt).columns, 3);      // 3 + 3 + 3
  EXPECT_EQ(panelsAtTimes(scene, "0:2.8:0.4", std::nullopt).columns, 4);      // 4 + 4
  EXPECT_EQ(panelsAtTimes(scene, "0:3:1", 1).columns, 1);
}

TEST(PanelsOption, TheFewestDecimalsThatWriteEveryTime) {
  EXPECT_EQ(timeDecimals({0, 1, 2}), 0);
  EXPECT_EQ(timeDecimals({0, 0.5, 1}), 1);
  EXPECT_EQ(timeDecimals({0.25, 1}), 2);
  EXPECT_EQ(timeDecimals({0.125}), 3);
  EXPECT_EQ(timeDecimals({1.0 / 3.0}), 3);  // never more than 3
}

TEST(PanelsOption, BadValuesAreUsageErrorsNamingTheOption) {
  expectUsageError("0,x", std::nullopt,
                   "option --panels: time 'x' is not a number, expected A:B:STEP or T1,T2,...");
  expectUsageError("0,9", std::nullopt,
                   "option --panels: time 9 is outside the scene's time span, expected times "
                   "from 0 to 3.1416 s");
  expectUsageError("0:3:0.1", std::nullopt,
                   "option --panels: '0:3:0.1' is 31 instants, expected at most 24 panels "
                   "(docs/limits.md)");
  expectUsageError("0,1", 0, "option --columns: 0 panels per row, expected 1..24");
}

TEST(PanelsOption, TheFigureCaptionsEachPanelWithItsTimeInUprightUnits) {
  Scene scene = loadScene("slider_crank");
  scene.panels = panelsAtTimes(scene, "0,0.5,1", std::nullopt);
  render::ViewOptions v;
  std::tie(v.width, v.height) = fittedPanelsSize(scene, v);
  const render::Composition c = scenePanelsComposition(scene, v);
  ASSERT_EQ(c.panels.size(), 3u);
  // The flat mechanism gets panels lower than the default 480 x 420, as wide.
  EXPECT_EQ(c.panels[0].rect.w, kPanelWidthPx);
  EXPECT_LT(c.panels[0].rect.h, kPanelHeightPx * 3 / 4);
  // Every label of every panel lies inside its panel.
  for (const render::CompositionPanel& p : c.panels)
    for (const render::FinishedLabel& l : p.list.finished.labels) {
      EXPECT_GE(l.ink.y0, 0.0f);
      EXPECT_LE(l.ink.y1, float(p.rect.h));
    }
  std::vector<std::string> captions;
  for (const render::Text& t : c.overlay.texts) {
    captions.push_back(render::plainText(t.spans));
    // "t" italic, " = 0.5 s" upright (ISO 80000: only the variable is italic).
    ASSERT_EQ(t.spans.size(), 2u);
    EXPECT_TRUE(t.spans[0].italic);
    EXPECT_FALSE(t.spans[1].italic);
  }
  EXPECT_EQ(captions, (std::vector<std::string>{"t = 0.0 s", "t = 0.5 s", "t = 1.0 s"}));
  EXPECT_TRUE(c.overlay.arrows.empty());  // a sequence in time, no arrows between the panels
}

}  // namespace
}  // namespace kinviz
