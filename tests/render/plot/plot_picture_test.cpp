#include "render/plot/plot_picture.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <tuple>

#include "render/text/font.hpp"
#include "render/text/label_markup.hpp"
#include "render/text/text_layout.hpp"
#include "tests/render/plot/two_link_plot.hpp"

namespace kinviz::render {
namespace {

// The series `y` of two_link from t = 0 to 4 at 200 instants.
PlotModel model(const std::vector<std::string>& y) {
  return twoLinkPlot(y, 0.0, 4.0, 200);
}

struct Box {
  float x0, y0, x1, y1;
};

std::vector<Box> textBoxes(const DrawList& list) {
  static const FontSet fonts;
  std::vector<Box> boxes;
  for (const Text& t : list.texts) {
    const TextLayout l = layoutText(t.spans, t.size_px * list.scale, t.align, fonts);
    boxes.push_back({t.anchor.x() + l.ink_x0, t.anchor.y() + l.ink_y0, t.anchor.x() + l.ink_x1,
                     t.anchor.y() + l.ink_y1});
  }
  return boxes;
}

// The polylines of the series map back to exactly the model's values (float pixels).
TEST(PlotPicture, SeriesLinesAreTheModelData) {
  const PlotModel m = model({"coordinates.theta1.q", "coordinates.theta2.q"});
  PlotArea area;
  const DrawList list = plotDrawList(m, PlotStyle{}, &area);
  int found = 0;
  for (const Polyline& p : list.polylines) {
    if (p.points.size() != m.times.size()) continue;
    const PlotQuantity& q = m.y[std::size_t(found++)];
    for (std::size_t k = 0; k < p.points.size(); ++k) {
      const double x =
          area.xlo + (p.points[k].x() - area.x0) / (area.x1 - area.x0) * (area.xhi - area.xlo);
      const double y = area.ylo + (area.y1 - (float(list.height) - p.points[k].y())) /
                                      (area.y1 - area.y0) * (area.yhi - area.ylo);
      EXPECT_NEAR(x, m.times[k], 1e-4 * (area.xhi - area.xlo));
      EXPECT_NEAR(y, q.values[k], 1e-4 * (area.yhi - area.ylo));
      // Inside the axes: the ticks cover the data.
      EXPECT_GE(q.values[k], area.ylo);
      EXPECT_LE(q.values[k], area.yhi);
    }
  }
  EXPECT_EQ(found, 2);
}

// No text overlaps another, every text is inside the image, and the legend (the texts above
// the axes' top edge other than the title and the y label) is outside the plot area.
TEST(PlotPicture, TextsDoNotOverlapAndStayOffTheData) {
  for (const auto& ys : std::vector<std::vector<std::string>>{
           {"points.Q.velocity.x", "points.Q.velocity.y", "coordinates.theta1.qd",
            "coordinates.theta2.qd", "points.P.acceleration.x"},
           {"coordinates.theta1.q"}}) {
    // A full plot, and short ones (plot panels under a picture) whose titles share the
    // legend's row or not.
    for (const auto& [scale, w, h] : std::vector<std::tuple<float, int, int>>{{1.0f, 1200, 750},
                                                                              {2.0f, 1200, 750},
                                                                              {1.0f, 1280, 274},
                                                                              {1.0f, 770, 258},
                                                                              {2.0f, 400, 250}}) {
      PlotStyle style;
      style.scale = scale;
      style.width = int(float(w) * scale);
      style.height = int(float(h) * scale);
      PlotArea area;
      const DrawList list = plotDrawList(model(ys), style, &area);
      const std::vector<Box> b = textBoxes(list);
      for (std::size_t i = 0; i < b.size(); ++i) {
        EXPECT_GE(b[i].x0, 0);
        EXPECT_GE(b[i].y0, 0);
        EXPECT_LE(b[i].x1, list.width);
        EXPECT_LE(b[i].y1, list.height);
        const bool inside_area =
            b[i].x1 > area.x0 && b[i].x0 < area.x1 && b[i].y1 > area.y0 && b[i].y0 < area.y1;
        EXPECT_FALSE(inside_area) << plainText(list.texts[i].spans);
        for (std::size_t j = i + 1; j < b.size(); ++j) {
          const bool overlap =
              b[i].x0 < b[j].x1 && b[j].x0 < b[i].x1 && b[i].y0 < b[j].y1 && b[j].y0 < b[i].y1;
          EXPECT_FALSE(overlap) << plainText(list.texts[i].spans) << " / "
                                << plainText(list.texts[j].spans);
        }
      }
    }
  }
}

// A short plot (a plot panel under the picture) sets its texts smaller and its title on the
// legend's row: the data area keeps most of the height, the texts stay readable.
TEST(PlotPicture, AShortPlotKeepsMostOfItsHeightForTheData) {
  const PlotModel m = model({"coordinates.theta1.q", "points.Q.velocity.x"});
  for (const auto& [w, h] : std::vector<std::pair<int, int>>{{1280, 274}, {770, 258}}) {
    PlotStyle style;
    style.width = w;
    style.height = h;
    PlotArea area;
    const DrawList list = plotDrawList(m, style, &area);
    EXPECT_GT(area.y1 - area.y0, 0.6f * float(h)) << w << "x" << h;
    for (const Text& t : list.texts) EXPECT_GE(t.size_px, 0.85f * 16.0f);
    // The title is on the legend's row, the same baseline as the legend's entries.
    const Text& title = *std::find_if(list.texts.begin(), list.texts.end(),
                                      [&](const Text& t) { return plainText(t.spans) == m.title; });
    const Text& entry = *std::find_if(list.texts.begin(), list.texts.end(), [&](const Text& t) {
      return plainText(t.spans).find("[m/s]") != std::string::npos;
    });
    EXPECT_EQ(title.anchor.y(), entry.anchor.y());
  }
  // A tall plot keeps the full sizes: the title band, 24 px titles.
  PlotArea area;
  const DrawList tall = plotDrawList(m, PlotStyle{}, &area);
  EXPECT_EQ(tall.texts.back().size_px, 18.0f);
  bool title24 = false;
  for (const Text& t : tall.texts) title24 |= t.size_px == 24.0f;
  EXPECT_TRUE(title24);
}

// A long title over a narrow plot (a plot panel beside the picture in the viewer) is broken
// into two centred lines rather than set at half its size; a short plot sets it smaller.
TEST(PlotPicture, ALongTitleOverANarrowPlotTakesTwoLines) {
  PlotModel m = model({"coordinates.theta1.q", "coordinates.theta2.q"});
  m.title = "Four-bar linkage, instant centres and centrodes";
  PlotStyle style;
  style.width = 339;
  style.height = 680;
  const DrawList list = plotDrawList(m, style);
  std::vector<const Text*> title;
  for (const Text& t : list.texts)
    if (!t.spans.empty() && t.spans.front().bold) title.push_back(&t);
  ASSERT_EQ(title.size(), 2u);
  EXPECT_EQ(plainText(title[0]->spans) + " " + plainText(title[1]->spans), m.title);
  EXPECT_GT(title[1]->anchor.y(), title[0]->anchor.y());
  EXPECT_EQ(title[0]->anchor.x(), title[1]->anchor.x());
  EXPECT_GE(title[0]->size_px, 0.8f * 24.0f);
  // Within the image, clear of each other.
  const std::vector<Box> b = textBoxes(list);
  for (std::size_t i = 0; i < b.size(); ++i) {
    EXPECT_GE(b[i].x0, 0);
    EXPECT_LE(b[i].x1, list.width);
    for (std::size_t j = i + 1; j < b.size(); ++j)
      EXPECT_FALSE(b[i].x0 < b[j].x1 && b[j].x0 < b[i].x1 && b[i].y0 < b[j].y1 && b[j].y0 < b[i].y1)
          << plainText(list.texts[i].spans) << " / " << plainText(list.texts[j].spans);
  }
  style.height = 300;  // short: one line
  int bold = 0;
  for (const Text& t : plotDrawList(m, style).texts)
    bold += !t.spans.empty() && t.spans.front().bold;
  EXPECT_EQ(bold, 1);
}

TEST(PlotPicture, LabelsCarryUnitsAndNotation) {
  const DrawList list = plotDrawList(model({"coordinates.theta1.qd"}), PlotStyle{});
  bool y = false, x = false;
  for (const Text& t : list.texts) {
    const std::string s = plainText(t.spans);
    y = y || s == "θ\u0307_1 [rad/s]";
    x = x || s == "t [s]";
  }
  EXPECT_TRUE(y);
  EXPECT_TRUE(x);
}

TEST(PlotPicture, NoFiniteDataIsAnError) {
  PlotModel m = model({"coordinates.theta1.q"});
  for (double& v : m.y[0].values) v = NAN;
  EXPECT_THROW(plotDrawList(m, PlotStyle{}), std::invalid_argument);
}

}  // namespace
}  // namespace kinviz::render
