#include "render/plot/plot_picture.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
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
      return plainText(t.spans).find("/ (m/s)") != std::string::npos;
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
    // ISO 80000-1: the quantity over its unit, a unit of several symbols in parentheses.
    y = y || s == "θ\u0307_1 / (rad/s)";
    x = x || s == "t / s";
  }
  EXPECT_TRUE(y);
  EXPECT_TRUE(x);
}

// A crank angle through one turn from 0.6 rad and a rocker angle against it (in closed form,
// as four_bar's theta2 and roughly its theta4), in radians or in degrees (q * 180 / pi).
PlotModel crankRocker(bool degrees) {
  PlotModel m;
  m.title = "Four-bar linkage";
  const double to_unit = degrees ? 180.0 / std::numbers::pi : 1.0;
  m.x = {"coordinates.theta2.q", degrees ? "°" : "rad", "theta_{2}", {}};
  PlotQuantity rocker{"coordinates.theta4.q", m.x.unit, "theta_{4}", {}};
  for (int k = 0; k < 300; ++k) {
    const double t = 5.236 * k / 299;
    const double q2 = 0.6 + 1.2 * t;
    m.times.push_back(t);
    m.x.values.push_back(q2 * to_unit);
    rocker.values.push_back((1.37 + 0.45 * std::sin(q2 - 0.4)) * to_unit);
  }
  m.x_is_time = false;
  m.y.push_back(std::move(rocker));
  return m;
}

// The texts of a list whose anchors lie below the plot area (the x tick labels, the x label).
std::vector<std::string> textsBelow(const DrawList& list, const PlotArea& a) {
  std::vector<std::string> out;
  for (const Text& t : list.texts)
    if (t.anchor.y() > a.y1) out.push_back(plainText(t.spans));
  return out;
}

bool has(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

// The x axis ends at the data (not at the next tick beyond it); an axis of radians over a turn
// has its ticks at multiples of pi/2, labelled in pi.
TEST(PlotPicture, AnAngleAxisInRadiansEndsAtTheDataWithTicksAtMultiplesOfHalfPi) {
  const PlotModel m = crankRocker(false);
  PlotArea a;
  const DrawList list = plotDrawList(m, PlotStyle{}, &a);
  EXPECT_EQ(a.xlo, m.x.values.front());
  EXPECT_EQ(a.xhi, m.x.values.back());
  const std::vector<std::string> below = textsBelow(list, a);
  for (const std::string l : {"π/2", "π", "3π/2", "2π", "θ_2 / rad"})
    EXPECT_TRUE(has(below, l)) << l;
  // The tick lines stand at exactly k pi/2.
  int at_2pi = 0;
  for (const Polyline& p : list.polylines)
    at_2pi += p.points.size() == 2 && p.points[0].x() == a.px(2 * std::numbers::pi) &&
              p.points[1].x() == p.points[0].x();
  EXPECT_EQ(at_2pi, 1);
  // A time axis also spans exactly the plotted times.
  PlotArea ta;
  plotDrawList(model({"coordinates.theta1.q"}), PlotStyle{}, &ta);
  EXPECT_EQ(ta.xlo, 0.0);
  EXPECT_EQ(ta.xhi, 4.0);
}

// In degrees: the unit as ISO 80000 writes it on both axes, ticks at multiples of 90° on the
// crank's turn.
TEST(PlotPicture, AnAngleAxisInDegreesHasTicksAtMultiplesOf90) {
  const PlotModel m = crankRocker(true);
  PlotArea a;
  const DrawList list = plotDrawList(m, PlotStyle{}, &a);
  const std::vector<std::string> below = textsBelow(list, a);
  for (const std::string l : {"90", "180", "270", "360", "θ_2 / °"})
    EXPECT_TRUE(has(below, l)) << l;
  bool ylabel = false;
  for (const Text& t : list.texts) ylabel |= plainText(t.spans) == "θ_4 / °";
  EXPECT_TRUE(ylabel);
  EXPECT_EQ(a.xlo, m.x.values.front());
}

// The author's ranges: each axis spans exactly its range, the lines are cut at the frame.
TEST(PlotPicture, ChosenRangesAreTheAxesAndTheLinesStayInside) {
  PlotModel m = model({"coordinates.theta1.q", "coordinates.theta2.q"});
  m.x_axis.range = PlotRange{1.0, 3.0};
  m.y_axis.range = PlotRange{0.5, 1.0};
  PlotArea a;
  const DrawList list = plotDrawList(m, PlotStyle{}, &a);
  EXPECT_EQ(a.xlo, 1.0);
  EXPECT_EQ(a.xhi, 3.0);
  EXPECT_EQ(a.ylo, 0.5);
  EXPECT_EQ(a.yhi, 1.0);
  int series_points = 0, on_frame = 0;
  for (const Polyline& p : list.polylines) {
    if (p.width_px != 2.5f || p.points.size() < 3) continue;  // the series, not grid or frame
    for (const Eigen::Vector3f& q : p.points) {
      const float x = q.x(), y = float(list.height) - q.y();
      EXPECT_GE(x, a.x0 - 1e-3f);
      EXPECT_LE(x, a.x1 + 1e-3f);
      EXPECT_GE(y, a.y0 - 1e-3f);
      EXPECT_LE(y, a.y1 + 1e-3f);
      ++series_points;
      on_frame += std::abs(y - a.y0) < 1e-2f || std::abs(y - a.y1) < 1e-2f ||
                  std::abs(x - a.x0) < 1e-2f || std::abs(x - a.x1) < 1e-2f;
    }
  }
  EXPECT_GT(series_points, 50);
  EXPECT_GE(on_frame, 2);  // cut where they leave the axes
  // Ticks inside the chosen y range: 0.5 to 1.0.
  bool half = false, one = false;
  for (const Text& t : list.texts) {
    half |= plainText(t.spans) == "0.5";
    one |= plainText(t.spans) == "1.0";
  }
  EXPECT_TRUE(half && one);
}

// The author's axis labels replace the quantity names; "" leaves the axis without one and
// gives its room to the data.
TEST(PlotPicture, ChosenAxisLabelsReplaceTheDefaults) {
  PlotModel m = crankRocker(true);
  m.x_axis.label = "crank angle theta_2 / \"deg\"";
  m.y_axis.label = "";
  PlotArea a, a0;
  const DrawList list = plotDrawList(m, PlotStyle{}, &a);
  bool x = false;
  for (const Text& t : list.texts) {
    const std::string s = plainText(t.spans);
    x |= s == "crank angle θ_2 / °";
    EXPECT_EQ(s.find("θ_4"), std::string::npos) << s;
  }
  EXPECT_TRUE(x);
  m.x_axis.label = "";
  plotDrawList(m, PlotStyle{}, &a0);
  EXPECT_GT(a0.y1, a.y1 + 20.0f);
}

// Titles, legends and labels keep a margin from every edge of the image, however long: a long
// title at the smallest plot panel (320 x 200) and in narrow and short plots is broken or set
// smaller, a long legend entry and a long author's label are set smaller.
TEST(PlotPicture, LongTextsKeepAMarginFromEveryEdge) {
  PlotModel m = model({"coordinates.theta1.q", "coordinates.theta2.qd", "points.Q.velocity.x"});
  m.title =
      "Four-bar linkage: rocker angle against crank angle, with its instant centres and "
      "centrodes over one turn";
  m.y_axis.label = "joint angles and rates theta_1, thetadot_2 and the tip's velocity v_{Q,x}";
  m.x_axis.label = "time t since the start of the motion, in seconds \"s\" (one turn)";
  for (const auto& [scale, w, h] : std::vector<std::tuple<float, int, int>>{{1.0f, 320, 200},
                                                                            {1.0f, 339, 680},
                                                                            {1.0f, 563, 720},
                                                                            {2.0f, 400, 250},
                                                                            {1.0f, 1200, 750}}) {
    SCOPED_TRACE(testing::Message() << w << "x" << h << " at scale " << scale);
    PlotStyle style;
    style.scale = scale;
    style.width = int(float(w) * scale);
    style.height = int(float(h) * scale);
    PlotArea area;
    const DrawList list = plotDrawList(m, style, &area);
    const float margin = 8.0f * scale;
    // The title stays readable: broken into lines before it is set smaller than half its size.
    for (const Text& t : list.texts) {
      if (!t.spans.empty() && t.spans.front().bold) {
        EXPECT_GE(t.size_px, 0.5f * 18.0f * 0.85f) << plainText(t.spans);
      }
    }
    const std::vector<Box> b = textBoxes(list);
    for (std::size_t i = 0; i < b.size(); ++i) {
      const std::string s = plainText(list.texts[i].spans);
      EXPECT_GE(b[i].x0, margin) << s;
      EXPECT_GE(b[i].y0, margin * 0.5f) << s;
      EXPECT_LE(b[i].x1, float(list.width) - margin) << s;
      EXPECT_LE(b[i].y1, float(list.height) - margin * 0.5f) << s;
      for (std::size_t j = i + 1; j < b.size(); ++j)
        EXPECT_FALSE(b[i].x0 < b[j].x1 && b[j].x0 < b[i].x1 && b[i].y0 < b[j].y1 &&
                     b[j].y0 < b[i].y1)
            << s << " / " << plainText(list.texts[j].spans);
    }
    // Legend lines too.
    for (const Polyline& p : list.polylines)
      for (const Eigen::Vector3f& q : p.points) {
        EXPECT_GE(q.x(), margin);
        EXPECT_LE(q.x(), float(list.width) - margin);
      }
  }
}

TEST(PlotPicture, NoFiniteDataIsAnError) {
  PlotModel m = model({"coordinates.theta1.q"});
  for (double& v : m.y[0].values) v = NAN;
  EXPECT_THROW(plotDrawList(m, PlotStyle{}), std::invalid_argument);
}

}  // namespace
}  // namespace kinviz::render
