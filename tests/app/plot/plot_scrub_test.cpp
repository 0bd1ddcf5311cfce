// Scrubbing in the viewer's plot panel, driven headless: synthetic ImGui mouse input into a
// real ViewerCore (OSMesa), checked on the time it sets and on the camera it leaves alone.

#include "app/plot/plot_scrub.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "app/viewer/viewer.hpp"

namespace kinviz {
namespace {

ViewerOptions plotViewer() {
  ViewerOptions o;
  o.scene = "two_link";
  o.width = 1100;
  o.height = 680;
  o.plot = {"coordinates.theta1.q", "coordinates.theta2.q"};
  o.out_dir = std::string(KINVIZ_BINARY_DIR) + "/test_out/plot_scrub_test";
  return o;
}

// The time a plot column x stands for, from the plot area's ends (what a script reads from
// --state), and the time one pixel spans.
double expectedTime(const PlotPanel& p, float x) {
  const render::PlotArea& a = p.area();
  return a.xlo + double(x - a.x0) / double(a.x1 - a.x0) * (a.xhi - a.xlo);
}
double pixelTime(const PlotPanel& p) {
  const render::PlotArea& a = p.area();
  return (a.xhi - a.xlo) / double(a.x1 - a.x0);
}

TEST(PlotScrubGl, AClickInThePlotSetsTheTimeUnderThePointerAndPauses) {
  ViewerCore core(plotViewer());
  core.state().playing = true;
  core.frame(1.0 / 60);
  ASSERT_NE(core.plot(), nullptr);
  const PlotPanel& p = *core.plot();
  const render::PlotArea& a = p.area();
  const float x = std::round(a.x0 + 0.3f * (a.x1 - a.x0)), y = 0.5f * (a.y0 + a.y1);
  core.mouseMove(x, y);
  core.frame(1.0 / 60);
  core.mouseButton(0, true);
  core.frame(1.0 / 60);
  core.mouseButton(0, false);
  core.frame(1.0 / 60);
  EXPECT_FALSE(core.state().playing) << "scrubbing pauses playback";
  EXPECT_NEAR(core.state().time, expectedTime(p, x), pixelTime(p));
  EXPECT_EQ(core.state().time, p.timeAt(x));
  EXPECT_EQ(core.data().time, core.state().time) << "the mechanism is at the scrubbed time";
  // Paused: the time stays.
  const double t = core.state().time;
  core.frame(0.2);
  EXPECT_EQ(core.state().time, t);
}

TEST(PlotScrubGl, ADragFollowsThePointerPastTheEdgesAndDoesNotOrbit) {
  ViewerCore core(plotViewer());
  core.frame(1.0 / 60);
  const PlotPanel& p = *core.plot();
  const render::PlotArea& a = p.area();
  const float y = 0.5f * (a.y0 + a.y1);
  core.mouseMove(a.x0 + 10, y);
  core.frame(1.0 / 60);
  core.mouseButton(0, true);
  core.frame(1.0 / 60);
  const float x_mid = std::round(a.x0 + 0.7f * (a.x1 - a.x0));
  core.mouseMove(x_mid, y + 30);
  core.frame(1.0 / 60);
  EXPECT_NEAR(core.state().time, expectedTime(p, x_mid), pixelTime(p));
  // Past the plot's left edge, over the mechanism: the first plotted time, no orbit.
  core.mouseMove(20, y);
  core.frame(1.0 / 60);
  EXPECT_EQ(core.state().time, p.model().times.front());
  core.mouseButton(0, false);
  core.frame(1.0 / 60);
  EXPECT_EQ(core.state().view.orbit_azimuth_deg, 0.0);
  EXPECT_EQ(core.state().view.orbit_elevation_deg, 0.0);
  // After the release, a drag over the mechanism orbits again and leaves the time.
  const double t = core.state().time;
  core.mouseMove(100, 300);
  core.frame(1.0 / 60);
  core.mouseButton(0, true);
  core.frame(1.0 / 60);
  core.mouseMove(160, 300);
  core.frame(1.0 / 60);
  core.mouseButton(0, false);
  core.frame(1.0 / 60);
  EXPECT_NE(core.state().view.orbit_azimuth_deg, 0.0);
  EXPECT_EQ(core.state().time, t);
}

TEST(PlotScrubGl, TheWheelOverThePlotDoesNotZoomTheMechanism) {
  ViewerCore core(plotViewer());
  core.frame(1.0 / 60);
  const render::PlotArea& a = core.plot()->area();
  core.mouseMove(0.5f * (a.x0 + a.x1), 0.5f * (a.y0 + a.y1));
  core.frame(1.0 / 60);
  core.mouseWheel(2);
  core.frame(1.0 / 60);
  EXPECT_EQ(core.state().view.zoom, 1.0);
  core.mouseMove(100, 300);
  core.frame(1.0 / 60);
  core.mouseWheel(2);
  core.frame(1.0 / 60);
  EXPECT_GT(core.state().view.zoom, 1.0);
}

}  // namespace
}  // namespace kinviz
