// The viewer's plot panel and the panel's Plot tab, driven headless (OSMesa): the plot on
// screen is the render's plot picture, sampled once per scene load, shown, moved and hidden
// from the tab.

#include "app/viewer/side_panel_plot.hpp"

#include <gtest/gtest.h>
#include <imgui.h>

#include <cstdlib>
#include <filesystem>

#include "app/io/png.hpp"
#include "app/viewer/viewer.hpp"
#include "render/plot/plot_picture.hpp"

namespace kinviz {
namespace {

constexpr int kW = 1100, kH = 680;

ViewerOptions viewer(std::vector<std::string> plot = {}) {
  ViewerOptions o;
  o.scene = "two_link";
  o.width = kW;
  o.height = kH;
  o.plot = std::move(plot);
  o.out_dir = std::string(KINVIZ_BINARY_DIR) + "/test_out/panel_plot_test";
  return o;
}

void click(ViewerCore& core, const std::string& widget) {
  core.frame(1.0 / 60);
  ASSERT_TRUE(core.state().widgets.count(widget)) << "no widget " << widget;
  const WidgetRect r = core.state().widgets.at(widget);
  core.mouseMove(r.cx(), r.cy());
  core.frame(1.0 / 60);
  core.mouseButton(0, true);
  core.frame(1.0 / 60);
  core.mouseButton(0, false);
  core.frame(1.0 / 60);
  core.frame(1.0 / 60);
}

// The pixels of rectangle r of an image, row by row.
std::vector<std::uint8_t> part(const render::Image& img, const render::PanelRect& r) {
  std::vector<std::uint8_t> out;
  for (int y = r.y; y < r.y + r.h; ++y)
    out.insert(out.end(), img.pixel(r.x, y), img.pixel(r.x, y) + 4 * r.w);
  return out;
}

int countColour(const render::Image& img, const render::PanelRect& r, const render::Color& c) {
  int n = 0;
  for (int y = r.y; y < r.y + r.h; ++y)
    for (int x = r.x; x < r.x + r.w; ++x) {
      const std::uint8_t* p = img.pixel(x, y);
      n += std::abs(p[0] - int(c.r * 255)) <= 30 && std::abs(p[1] - int(c.g * 255)) <= 30 &&
           std::abs(p[2] - int(c.b * 255)) <= 30;
    }
  return n;
}

TEST(PanelPlotGl, TheViewersPlotIsTheRendersPlotPictureWithTheCursorAtItsTime) {
  ViewerCore core(viewer({"coordinates.theta1.q", "coordinates.theta2.q"}));
  core.state().time = 1.5;
  core.frame(1.0 / 60);
  ASSERT_NE(core.plot(), nullptr);
  const render::PanelRect rect = core.plot()->plotRect();
  EXPECT_EQ(rect, (render::PanelRect{431, 0, 339, kH})) << "left of the control panel";
  // The same plot panel made as `render --plot` makes it, drawn by its own renderer.
  PlotPanelRequest r;
  r.y = {"coordinates.theta1.q", "coordinates.theta2.q"};
  r.reserved_right = int(kPanelWidth);
  const PlotPanel reference(core.scene(), r, kW, kH, 1.0f, render::Theme::Light, false);
  const render::PanelRect& mech = reference.mechanismRect();
  render::GlRenderer renderer;
  render::Image image;
  renderer.render(reference.compose(render::overlayList(mech.w, mech.h, 1.0f), 1.5), image);
  EXPECT_EQ(part(core.image(), rect), part(image, rect));
  // Both series are drawn in the frame.
  EXPECT_GT(countColour(core.image(), rect, render::seriesColor(render::Theme::Light, 0)), 200);
  EXPECT_GT(countColour(core.image(), rect, render::seriesColor(render::Theme::Light, 1)), 200);
  // At another time the cursor moved: the plot part changes.
  core.state().time = 0.5;
  core.frame(1.0 / 60);
  EXPECT_NE(part(core.image(), rect), part(image, rect));
}

TEST(PanelPlotGl, TheSeriesAreSampledOncePerSceneLoadNotPerFrame) {
  ViewerCore core(viewer({"coordinates.theta1.q"}));
  core.state().playing = true;
  for (int k = 0; k < 5; ++k) core.frame(1.0 / 30);
  EXPECT_EQ(core.plotSamplings(), 1);
  core.resize(1200, 700);
  core.frame(1.0 / 60);
  EXPECT_EQ(core.plotSamplings(), 1) << "a new size is a new layout of the same series";
  EXPECT_EQ(core.plot()->plotRect().h, 700);
  // Holding a coordinate loads the scene anew: its series change, so they are sampled again.
  click(core, "tab.motion");
  click(core, "hold.theta1");
  ASSERT_TRUE(core.state().overrides[0].enabled);
  EXPECT_EQ(core.plotSamplings(), 2);
  const std::vector<double>& q = core.plot()->model().y[0].values;
  EXPECT_EQ(q.front(), q.back()) << "the held coordinate is constant over the plot";
}

TEST(PanelPlotGl, ThePlotTabShowsMovesAndHidesThePlot) {
  ViewerCore core(viewer());
  core.frame(1.0 / 60);
  EXPECT_EQ(core.plot(), nullptr);
  click(core, "tab.plot");
  core.state().plot.quantities = "coordinates.theta2.qd";
  syncPlotField(core.state().plot);
  click(core, "plot.shown");
  ASSERT_NE(core.plot(), nullptr);
  EXPECT_EQ(core.plot()->plotRect().x, 431);
  EXPECT_GT(countColour(core.image(), core.plot()->plotRect(),
                        render::seriesColor(render::Theme::Light, 0)),
            200);
  click(core, "plot.under");
  ASSERT_NE(core.plot(), nullptr);
  EXPECT_EQ(core.plot()->plotRect(), (render::PanelRect{0, 422, 770, 258}));
  EXPECT_EQ(core.plotSamplings(), 1) << "moving the plot does not sample it again";
  // The saved figure's command has the plot too.
  const std::vector<std::string> w = core.figureCommand("f.png");
  const auto plot = std::find(w.begin(), w.end(), "--plot");
  ASSERT_NE(plot, w.end());
  EXPECT_EQ(*(plot + 1), "coordinates.theta2.qd");
  EXPECT_NE(std::find(w.begin(), w.end(), "--plot-under"), w.end());
  click(core, "plot.shown");
  EXPECT_EQ(core.plot(), nullptr);
}

// Render sequence with the plot shown writes frames with the plot panel, as the `render --plot`
// command it prints.
TEST(PanelPlotGl, RenderSequenceHasThePlotPanelToo) {
  ViewerOptions o = viewer({"coordinates.theta1.q"});
  o.sequence_duration = 0.1;
  o.out_dir = std::string(KINVIZ_BINARY_DIR) + "/test_out/panel_plot_test_sequence";
  std::filesystem::remove_all(o.out_dir);
  ViewerCore core(o);
  core.frame(1.0 / 60);
  core.state().render_sequence = true;
  int guard = 0;
  while ((guard == 0 || core.sequenceRunning()) && guard++ < 100) core.frame(1.0 / 60);
  ASSERT_FALSE(core.sequenceRunning());
  bool command = false;
  for (const std::string& m : core.state().messages)
    command |= m.find("kinviz render two_link -o ") == 0 &&
               m.find("--plot coordinates.theta1.q") != std::string::npos;
  EXPECT_TRUE(command);
  const render::Image frame = readPng(std::filesystem::path(o.out_dir) / "frame_0000.png");
  ASSERT_EQ(frame.width, kW);
  // Laid out over the whole width (no control panel in a file): the plot's right part.
  const render::PlotPanelLayout layout =
      render::plotPanelLayout(kW, kH, render::PlotPlacement::Beside);
  EXPECT_GT(countColour(frame, layout.plot, render::seriesColor(render::Theme::Light, 0)), 200);
}

// The quantity field takes typed text and Enter (the window forwards its keys and text).
TEST(PanelPlotGl, TypingQuantitiesAndEnterShowsTheirPlot) {
  ViewerCore core(viewer());
  core.frame(1.0 / 60);
  click(core, "tab.plot");
  EXPECT_FALSE(core.wantsTextInput());
  click(core, "plot.quantities");
  EXPECT_TRUE(core.wantsTextInput()) << "the window's shortcuts must type now";
  core.textInput("coordinates.theta1.q,coordinates.theta2.qd");
  core.frame(1.0 / 60);
  EXPECT_EQ(core.plot(), nullptr) << "applied on Enter only";
  core.key(ImGuiKey_Enter, true);
  core.key(ImGuiKey_Enter, false);
  core.frame(1.0 / 60);
  core.frame(1.0 / 60);
  ASSERT_NE(core.plot(), nullptr);
  EXPECT_EQ(core.state().plot.quantities, "coordinates.theta1.q,coordinates.theta2.qd");
  ASSERT_EQ(core.plot()->model().y.size(), 2u);
  EXPECT_EQ(core.plot()->model().y[1].path, "coordinates.theta2.qd");
  // Enter left the field; in it again, End and Backspace edit the text, Enter applies it.
  click(core, "plot.quantities");
  for (const int k : {int(ImGuiKey_End), int(ImGuiKey_Backspace), int(ImGuiKey_Enter)}) {
    core.key(k, true);
    core.key(k, false);
    core.frame(1.0 / 60);
    core.frame(1.0 / 60);
  }
  ASSERT_NE(core.plot(), nullptr);
  EXPECT_EQ(core.state().plot.quantities, "coordinates.theta1.q,coordinates.theta2.q");
  EXPECT_EQ(core.plot()->model().y[1].path, "coordinates.theta2.q");
}

TEST(PanelPlotGl, ABadNameFromThePanelIsAMessageAndNoPlot) {
  ViewerCore core(viewer());
  core.frame(1.0 / 60);
  click(core, "tab.plot");
  core.state().plot.quantities = "points.Q.velocty.x";
  click(core, "plot.shown");
  EXPECT_EQ(core.plot(), nullptr);
  EXPECT_FALSE(core.state().plot.shown);
  ASSERT_FALSE(core.state().messages.empty());
  EXPECT_NE(core.state().messages.back().find("points.Q.velocity.x"), std::string::npos)
      << core.state().messages.back();
  // On the command line the same name is a usage error.
  EXPECT_THROW(ViewerCore(viewer({"points.Q.velocty.x"})), UsageError);
}

}  // namespace
}  // namespace kinviz
