#include "app/plot_panel.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <sstream>

#include "app/args.hpp"
#include "app/eval_table.hpp"
#include "app/scene_source.hpp"
#include "render/picture.hpp"

namespace kinviz {
namespace {

// Column `name` of `kinviz eval --times ... --csv` at `times`.
std::vector<double> evalColumn(const Scene& scene, const std::vector<double>& times,
                               const std::string& name) {
  std::FILE* f = std::tmpfile();
  writeEvalTable(scene, 0, false, times, TableFormat::Csv, f);
  std::rewind(f);
  std::string text;
  char buf[65536];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, f)) > 0;) text.append(buf, n);
  std::fclose(f);
  std::stringstream ss(text);
  std::string line, cell;
  std::getline(ss, line);
  std::stringstream hs(line);
  int column = -1;
  for (int k = 0; std::getline(hs, cell, ','); ++k)
    if (cell == name) column = k;
  EXPECT_GE(column, 0) << name;
  std::vector<double> out;
  while (std::getline(ss, line)) {
    std::stringstream rs(line + ",");
    for (int k = 0; k <= column; ++k) std::getline(rs, cell, ',');
    out.push_back(cell.empty() ? NAN : std::strtod(cell.c_str(), nullptr));
  }
  return out;
}

PlotPanelRequest request(std::vector<std::string> y) {
  PlotPanelRequest r;
  r.y = std::move(y);
  r.samples = 50;
  return r;
}

TEST(PlotPanel, PlottedDataAreTheEvalOutputAtTheSameTimes) {
  const Scene scene = loadScene("two_link");
  const PlotPanel panel(scene, request({"coordinates.theta1.qd", "points.Q.velocity.x"}), 1280, 720,
                        1.0f, render::Theme::Light, false);
  const PlotModel& m = panel.model();
  ASSERT_EQ(m.times.size(), 50u);
  EXPECT_EQ(m.times.front(), scene.model.start_time);
  EXPECT_EQ(m.times.back(), scene.model.end_time);
  const std::vector<std::string> names = {"coordinates.theta1.qd", "points.Q.velocity.x"};
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::vector<double> eval = evalColumn(scene, m.times, names[i]);
    ASSERT_EQ(eval.size(), m.times.size());
    for (std::size_t k = 0; k < eval.size(); ++k) {
      EXPECT_EQ(m.y[i].values[k], eval[k]) << names[i] << " at t = " << m.times[k];
      // The cursor's value at a sample time is the sample itself.
      EXPECT_EQ(panel.valueAt(i, m.times[k]), eval[k]);
    }
  }
  // Between two samples: on the segment between them.
  const double t = 0.5 * (m.times[10] + m.times[11]);
  EXPECT_DOUBLE_EQ(panel.valueAt(0, t), 0.5 * (m.y[0].values[10] + m.y[0].values[11]));
}

TEST(PlotPanel, BesideAndUnderSplitTheOutput) {
  const PlotPanelLayout beside = plotPanelLayout(1280, 720, PlotPlacement::Beside);
  EXPECT_EQ(beside.mechanism, (render::PanelRect{0, 0, 717, 720}));
  EXPECT_EQ(beside.plot, (render::PanelRect{717, 0, 563, 720}));
  const PlotPanelLayout under = plotPanelLayout(1280, 720, PlotPlacement::Under);
  EXPECT_EQ(under.mechanism, (render::PanelRect{0, 0, 1280, 446}));
  EXPECT_EQ(under.plot, (render::PanelRect{0, 446, 1280, 274}));
}

TEST(PlotPanel, ReservedColumnsAtTheRightAreLeftToNeither) {
  const PlotPanelLayout beside = plotPanelLayout(1100, 680, PlotPlacement::Beside, 330);
  EXPECT_EQ(beside.mechanism, (render::PanelRect{0, 0, 431, 680}));
  EXPECT_EQ(beside.plot, (render::PanelRect{431, 0, 339, 680}));
  const PlotPanelLayout under = plotPanelLayout(1100, 680, PlotPlacement::Under, 330);
  EXPECT_EQ(under.plot, (render::PanelRect{0, 422, 770, 258}));
}

TEST(PlotPanel, TimeAtIsTheInverseOfTheCursorsPlacement) {
  const Scene scene = loadScene("two_link");
  const PlotPanel panel(scene, request({"coordinates.theta1.q"}), 1280, 720, 1.0f,
                        render::Theme::Light, false);
  const PlotArea& a = panel.area();
  // px() is in float pixels: the round trip is exact to a thousandth of a pixel.
  const double pixel = (a.xhi - a.xlo) / double(a.x1 - a.x0);
  for (const double t : {panel.model().times[3], panel.model().times[31], 1.2345})
    EXPECT_NEAR(panel.timeAt(a.px(t)), t, 1e-3 * pixel);
  EXPECT_EQ(panel.timeAt(a.x0 - 40.0f), panel.model().times.front());
  EXPECT_EQ(panel.timeAt(a.x1 + 40.0f), panel.model().times.back());
}

TEST(PlotPanel, ALayoutFromSampledSeriesEqualsOneThatSamples) {
  const Scene scene = loadScene("two_link");
  const PlotPanelRequest r = request({"coordinates.theta1.q"});
  const PlotPanel sampled(scene, r, 1280, 720, 1.0f, render::Theme::Light, false);
  const PlotPanel laid_out(PlotPanel::sample(scene, r), r, 1280, 720, 1.0f, render::Theme::Light,
                           false);
  EXPECT_EQ(laid_out.model().y[0].values, sampled.model().y[0].values);
  EXPECT_EQ(laid_out.area().x0, sampled.area().x0);
  EXPECT_EQ(laid_out.area().y1, sampled.area().y1);
}

TEST(PlotPanel, TheCursorIsAtTheTimeWithADotOnEverySeries) {
  const Scene scene = loadScene("two_link");
  const PlotPanel panel(scene, request({"coordinates.theta1.q", "coordinates.theta2.q"}), 1280, 720,
                        1.0f, render::Theme::Light, false);
  const render::PanelRect& mech = panel.mechanismRect();
  render::DrawList list;
  list.width = mech.w;
  list.height = mech.h;
  render::finishPicture(list);
  const double t = panel.model().times[20];
  const render::Composition c = panel.compose(list, t);
  ASSERT_EQ(c.panels.size(), 2u);
  EXPECT_EQ(c.panels[0].rect, mech);
  EXPECT_EQ(c.panels[1].rect, panel.plotRect());
  EXPECT_EQ(c.panels[1].list.width, panel.plotRect().w);
  // The plot area lies inside the plot's rectangle.
  const PlotArea& a = panel.area();
  EXPECT_GT(a.x0, float(panel.plotRect().x));
  EXPECT_LT(a.x1, float(panel.plotRect().x + panel.plotRect().w));
  // One cursor line from the top to the bottom of the area at t, one dot per series at its value.
  ASSERT_EQ(c.overlay.finished.polylines.size(), 1u);
  const auto& run = c.overlay.finished.polylines[0].runs.at(0).px;
  ASSERT_EQ(run.size(), 2u);
  EXPECT_NEAR(run[0].x(), a.px(t), 1e-3);
  EXPECT_NEAR(run[0].y(), a.y0, 1e-3);
  EXPECT_NEAR(run[1].y(), a.y1, 1e-3);
  ASSERT_EQ(c.overlay.finished.markers.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_NEAR(c.overlay.finished.markers[i].centre.x(), a.px(t), 1e-3);
    EXPECT_NEAR(c.overlay.finished.markers[i].centre.y(), a.py(panel.model().y[i].values[20]),
                1e-2);
  }
  // Before the start the cursor stays at the first time.
  const render::Composition early = panel.compose(list, -5.0);
  EXPECT_NEAR(early.overlay.finished.polylines[0].runs[0].px[0].x(), a.x0, 1e-3);
}

TEST(PlotPanel, ABadQuantityIsAPlotOptionError) {
  const Scene scene = loadScene("two_link");
  try {
    PlotPanel(scene, request({"points.Q.velocty.x"}), 1280, 720, 1.0f, render::Theme::Light, false);
    FAIL() << "no error";
  } catch (const UsageError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("option --plot: 'points.Q.velocty.x'", 0), 0u) << what;
    EXPECT_NE(what.find("points.Q.velocity.x"), std::string::npos) << what;
  }
  // Too small a plot panel.
  EXPECT_THROW(PlotPanel(scene, request({"coordinates.theta1.q"}), 500, 300, 1.0f,
                         render::Theme::Light, false),
               UsageError);
}

}  // namespace
}  // namespace kinviz
