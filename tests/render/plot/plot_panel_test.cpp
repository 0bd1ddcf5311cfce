#include "render/plot/plot_panel.hpp"

#include <gtest/gtest.h>

#include "render/finish/picture.hpp"
#include "tests/render/plot/two_link_plot.hpp"

namespace kinviz::render {
namespace {

// A plot panel beside the mechanism in a 1280 x 720 output: the series `y` of two_link over its
// time span (0 to 4.5 s) at 50 instants.
PlotPanel panel(const std::vector<std::string>& y) {
  return PlotPanel(twoLinkPlot(y, 0.0, 4.5, 50), plotPanelLayout(1280, 720, PlotPlacement::Beside),
                   1280, 720, 1.0f, Theme::Light, false);
}

TEST(PlotPanel, BesideAndUnderSplitTheOutput) {
  const PlotPanelLayout beside = plotPanelLayout(1280, 720, PlotPlacement::Beside);
  EXPECT_EQ(beside.mechanism, (PanelRect{0, 0, 717, 720}));
  EXPECT_EQ(beside.plot, (PanelRect{717, 0, 563, 720}));
  const PlotPanelLayout under = plotPanelLayout(1280, 720, PlotPlacement::Under);
  EXPECT_EQ(under.mechanism, (PanelRect{0, 0, 1280, 446}));
  EXPECT_EQ(under.plot, (PanelRect{0, 446, 1280, 274}));
}

TEST(PlotPanel, ReservedColumnsAtTheRightAreLeftToNeither) {
  const PlotPanelLayout beside = plotPanelLayout(1100, 680, PlotPlacement::Beside, 330);
  EXPECT_EQ(beside.mechanism, (PanelRect{0, 0, 431, 680}));
  EXPECT_EQ(beside.plot, (PanelRect{431, 0, 339, 680}));
  const PlotPanelLayout under = plotPanelLayout(1100, 680, PlotPlacement::Under, 330);
  EXPECT_EQ(under.plot, (PanelRect{0, 422, 770, 258}));
}

TEST(PlotPanel, ValueAtIsTheSampleAtASampleTimeAndLinearBetween) {
  const PlotPanel p = panel({"coordinates.theta1.qd", "points.Q.velocity.x"});
  const PlotModel& m = p.model();
  for (std::size_t i = 0; i < m.y.size(); ++i)
    for (std::size_t k = 0; k < m.times.size(); ++k)
      EXPECT_EQ(p.valueAt(i, m.times[k]), m.y[i].values[k]) << i << " at t = " << m.times[k];
  const double t = 0.5 * (m.times[10] + m.times[11]);
  EXPECT_DOUBLE_EQ(p.valueAt(0, t), 0.5 * (m.y[0].values[10] + m.y[0].values[11]));
}

TEST(PlotPanel, TimeAtIsTheInverseOfTheCursorsPlacement) {
  const PlotPanel p = panel({"coordinates.theta1.q"});
  const PlotArea& a = p.area();
  // px() is in float pixels: the round trip is exact to a thousandth of a pixel.
  const double pixel = (a.xhi - a.xlo) / double(a.x1 - a.x0);
  for (const double t : {p.model().times[3], p.model().times[31], 1.2345})
    EXPECT_NEAR(p.timeAt(a.px(t)), t, 1e-3 * pixel);
  EXPECT_EQ(p.timeAt(a.x0 - 40.0f), p.model().times.front());
  EXPECT_EQ(p.timeAt(a.x1 + 40.0f), p.model().times.back());
}

TEST(PlotPanel, TheCursorIsAtTheTimeWithADotOnEverySeries) {
  const PlotPanel p = panel({"coordinates.theta1.q", "coordinates.theta2.q"});
  const PanelRect& mech = p.mechanismRect();
  DrawList list;
  list.width = mech.w;
  list.height = mech.h;
  finishPicture(list);
  const double t = p.model().times[20];
  const Composition c = p.compose(list, t);
  ASSERT_EQ(c.panels.size(), 2u);
  EXPECT_EQ(c.panels[0].rect, mech);
  EXPECT_EQ(c.panels[1].rect, p.plotRect());
  EXPECT_EQ(c.panels[1].list.width, p.plotRect().w);
  // The plot area lies inside the plot's rectangle.
  const PlotArea& a = p.area();
  EXPECT_GT(a.x0, float(p.plotRect().x));
  EXPECT_LT(a.x1, float(p.plotRect().x + p.plotRect().w));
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
    EXPECT_NEAR(c.overlay.finished.markers[i].centre.y(), a.py(p.model().y[i].values[20]), 1e-2);
  }
  // Before the start the cursor stays at the first time.
  const Composition early = p.compose(list, -5.0);
  EXPECT_NEAR(early.overlay.finished.polylines[0].runs[0].px[0].x(), a.x0, 1e-3);
}

// A phase portrait beside the mechanism (theta1' against theta1): no line across the plot, a dot
// on each curve at the point of the instant, exactly the sample at a sample time and on the
// segment between two samples elsewhere.
TEST(PlotPanel, APhasePortraitHasADotAtThePointOfTheInstant) {
  PlotModel m = twoLinkPlot({"coordinates.theta1.qd", "coordinates.theta2.q"}, 0.0, 4.5, 50);
  const PlotModel angles = twoLinkPlot({"coordinates.theta1.q"}, 0.0, 4.5, 50);
  m.x = angles.y[0];
  m.x_is_time = false;
  const PlotPanel p(m, plotPanelLayout(1280, 720, PlotPlacement::Beside), 1280, 720, 1.0f,
                    Theme::Light, false);
  const PlotArea& a = p.area();
  const PanelRect& mech = p.mechanismRect();
  DrawList list;
  list.width = mech.w;
  list.height = mech.h;
  finishPicture(list);
  for (const std::size_t k : {std::size_t(0), std::size_t(17), std::size_t(49)}) {
    const double t = m.times[k];
    const Composition c = p.compose(list, t);
    EXPECT_TRUE(c.overlay.finished.polylines.empty());
    ASSERT_EQ(c.overlay.finished.markers.size(), 2u);
    for (std::size_t i = 0; i < 2; ++i) {
      const auto dot = p.dotAt(i, t);
      ASSERT_TRUE(dot);
      EXPECT_EQ(dot->x(), a.px(m.x.values[k]));
      EXPECT_EQ(dot->y(), a.py(m.y[i].values[k]));
      EXPECT_NEAR(c.overlay.finished.markers[i].centre.x(), dot->x(), 1e-3);
      EXPECT_NEAR(c.overlay.finished.markers[i].centre.y(), dot->y(), 1e-3);
    }
  }
  const double t = 0.25 * m.times[20] + 0.75 * m.times[21];
  EXPECT_DOUBLE_EQ(p.xAt(t), 0.25 * m.x.values[20] + 0.75 * m.x.values[21]);
  // A dot outside a chosen range is not drawn.
  m.x_axis.range = PlotRange{0.8, 1.2};
  const PlotPanel narrow(m, plotPanelLayout(1280, 720, PlotPlacement::Beside), 1280, 720, 1.0f,
                         Theme::Light, false);
  EXPECT_FALSE(narrow.dotAt(0, 0.0));  // theta1(0) = pi/6 < 0.8
}

TEST(PlotPanel, NoFiniteDataIsAnError) {
  PlotModel m = twoLinkPlot({"coordinates.theta1.q"}, 0.0, 4.5, 50);
  for (double& v : m.y[0].values) v = NAN;
  EXPECT_THROW(PlotPanel(m, plotPanelLayout(1280, 720, PlotPlacement::Beside), 1280, 720, 1.0f,
                         Theme::Light, false),
               std::invalid_argument);
}

}  // namespace
}  // namespace kinviz::render
