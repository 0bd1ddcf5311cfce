// The viewer's panel driven headless: synthetic ImGui mouse input in the offscreen context,
// checked on the state it edits and on the frames it produces (GL test, OSMesa).

#include "app/viewer/side_panel.hpp"

#include <gtest/gtest.h>
#include <imgui.h>

#include <cmath>
#include <cstdlib>

#include "app/io/scene_source.hpp"
#include "app/viewer/viewer.hpp"
#include "tests/eigen_near.hpp"

namespace kinviz {
namespace {

constexpr int kW = 800, kH = 500;

ViewerOptions smallViewer(const std::string& scene = "two_link") {
  ViewerOptions o;
  o.scene = scene;
  o.width = kW;
  o.height = kH;
  o.out_dir = std::string(KINVIZ_BINARY_DIR) + "/test_out/panel_test";
  return o;
}

// Pixels of the scene part (left of the panel) within `tol` of an RGB colour.
int countColour(const render::Image& img, int r, int g, int b, int tol, int x_end) {
  int n = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < x_end; ++x) {
      const std::uint8_t* p = img.pixel(x, y);
      n += std::abs(p[0] - r) <= tol && std::abs(p[1] - g) <= tol && std::abs(p[2] - b) <= tol;
    }
  return n;
}

int sceneWidth() {
  return kW - int(kPanelWidth);
}

// A click on a named widget: hover, press, release (one frame each).
void click(ViewerCore& core, const std::string& widget) {
  core.frame(1.0 / 60);  // a tab bar lays its tabs out from the previous frame's widths
  ASSERT_TRUE(core.state().widgets.count(widget)) << "no widget " << widget;
  const WidgetRect r = core.state().widgets.at(widget);
  core.mouseMove(r.cx(), r.cy());
  core.frame(1.0 / 60);
  core.mouseButton(0, true);
  core.frame(1.0 / 60);
  core.mouseButton(0, false);
  core.frame(1.0 / 60);
  core.frame(1.0 / 60);  // a newly selected tab shows its widgets from the next frame
}

// The scene part of a frame (left of the panel), row by row.
std::vector<std::uint8_t> scenePart(const render::Image& img) {
  std::vector<std::uint8_t> out;
  for (int y = 0; y < img.height; ++y)
    out.insert(out.end(), img.pixel(0, y), img.pixel(0, y) + 4 * sceneWidth());
  return out;
}

// A drag with button `button` from (x0, y0) to (x1, y1) in `steps` moves.
void drag(ViewerCore& core, int button, float x0, float y0, float x1, float y1, int steps = 6) {
  core.mouseMove(x0, y0);
  core.frame(1.0 / 60);
  core.mouseButton(button, true);
  core.frame(1.0 / 60);
  for (int k = 1; k <= steps; ++k) {
    core.mouseMove(x0 + (x1 - x0) * float(k) / float(steps),
                   y0 + (y1 - y0) * float(k) / float(steps));
    core.frame(1.0 / 60);
  }
  core.mouseButton(button, false);
  core.frame(1.0 / 60);
}

TEST(PanelGl, VelocityCheckboxTurnsTheLayerOffAndItsArrowsDisappear) {
  ViewerCore core(smallViewer());
  core.frame(1.0 / 60);
  const int before = countColour(core.image(), 0xe0, 0x7b, 0x00, 40, sceneWidth());
  EXPECT_GT(before, 150) << "the velocity arrows of two_link should be visible";
  ASSERT_TRUE(core.state().view.layers.velocity);
  click(core, "layer.velocity");
  EXPECT_FALSE(core.state().view.layers.velocity);
  EXPECT_TRUE(core.state().view.layers.acceleration) << "only the clicked layer changes";
  const int after = countColour(core.image(), 0xe0, 0x7b, 0x00, 40, sceneWidth());
  EXPECT_LT(after, 5) << "velocity-coloured pixels left: " << after << " (were " << before << ")";
  click(core, "layer.velocity");
  EXPECT_TRUE(core.state().view.layers.velocity);
  EXPECT_GT(countColour(core.image(), 0xe0, 0x7b, 0x00, 40, sceneWidth()), 150);
}

// Every layer of the one layer table has its checkbox, the points layer too.
TEST(PanelGl, EveryLayerHasACheckboxAndPointsTurnsThePointsOff) {
  ViewerCore core(smallViewer());
  core.frame(1.0 / 60);
  for (const render::LayerInfo& l : render::layerTable())
    EXPECT_TRUE(core.state().widgets.count(std::string("layer.") + l.name)) << l.name;
  ASSERT_TRUE(core.state().view.layers.points);
  click(core, "layer.points");
  EXPECT_FALSE(core.state().view.layers.points);
  EXPECT_TRUE(core.state().view.layers.frames) << "only the clicked layer changes";
}

TEST(PanelGl, PanelPixelsArePresentInTheFrame) {
  ViewerCore core(smallViewer());
  core.frame(1.0 / 60);
  const render::Image& img = core.image();
  ASSERT_EQ(img.width, kW);
  ASSERT_EQ(img.height, kH);
  // ImGui's light style window background, and dark text on it, inside the panel's rectangle.
  const ImVec4 bg = ImGui::GetStyleColorVec4(ImGuiCol_WindowBg);
  const int r = int(std::lround(bg.x * 255)), g = int(std::lround(bg.y * 255)),
            b = int(std::lround(bg.z * 255));
  int panel_bg = 0, dark = 0, total = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = sceneWidth(); x < kW; ++x) {
      const std::uint8_t* p = img.pixel(x, y);
      ++total;
      panel_bg += std::abs(p[0] - r) <= 3 && std::abs(p[1] - g) <= 3 && std::abs(p[2] - b) <= 3;
      dark += p[0] < 90 && p[1] < 90 && p[2] < 90;
    }
  EXPECT_GT(panel_bg, total / 3) << "panel background pixels";
  EXPECT_GT(dark, 300) << "panel text pixels";
  // The scene's white background is left of the panel, not inside it.
  EXPECT_GT(countColour(img, 255, 255, 255, 0, sceneWidth()), sceneWidth() * kH / 3);
}

TEST(PanelGl, DraggingTheTimeSliderChangesTime) {
  ViewerCore core(smallViewer());
  core.frame(1.0 / 60);
  const Model& m = core.scene().model;
  EXPECT_EQ(core.state().time, m.start_time);
  const WidgetRect r = core.state().widgets.at("time");
  drag(core, 0, r.x0 + 4, r.cy(), r.x0 + 0.4f * (r.x1 - r.x0), r.cy());
  const double t = core.state().time;
  EXPECT_GT(t, m.start_time + 0.2 * (m.end_time - m.start_time));
  EXPECT_LT(t, m.end_time);
  EXPECT_DOUBLE_EQ(core.data().time, t) << "the readout state follows the slider";
  EXPECT_FALSE(core.state().playing);
}

TEST(PanelGl, ClickingPlayAdvancesTimeAndClickingAgainPauses) {
  ViewerCore core(smallViewer());
  core.frame(1.0 / 60);
  const render::Image first = core.image();
  click(core, "play");
  ASSERT_TRUE(core.state().playing);
  const double t0 = core.state().time;
  core.frame(0.2);
  EXPECT_NEAR(core.state().time, t0 + 0.2, 1e-12);
  EXPECT_NE(core.image().rgba, first.rgba) << "the mechanism moved";
  click(core, "play");
  EXPECT_FALSE(core.state().playing);
  const double t1 = core.state().time;
  core.frame(0.2);
  EXPECT_EQ(core.state().time, t1);
}

TEST(PanelGl, LeftDragOrbitsWheelZoomsAndResetRestores) {
  ViewerCore core(smallViewer());
  core.frame(1.0 / 60);
  const render::Image front = core.image();
  drag(core, 0, 200, 250, 260, 250);
  EXPECT_NEAR(core.state().view.orbit_azimuth_deg, -0.4 * 60, 1e-9);
  EXPECT_FALSE(scenePart(core.image()) == scenePart(front));
  core.mouseMove(200, 250);
  core.mouseWheel(2);
  core.frame(1.0 / 60);
  EXPECT_NEAR(core.state().view.zoom, 1.15 * 1.15, 1e-12);
  // The wheel over the panel scrolls the panel, not the camera.
  core.mouseMove(kW - 50, 250);
  core.mouseWheel(1);
  core.frame(1.0 / 60);
  core.frame(1.0 / 60);
  EXPECT_NEAR(core.state().view.zoom, 1.15 * 1.15, 1e-12);
  drag(core, 1, 200, 250, 250, 200);
  EXPECT_NEAR(core.state().view.pan.x(), 2.0 * 50 / kH, 1e-12);
  EXPECT_NEAR(core.state().view.pan.y(), -2.0 * 50 / kH, 1e-12);
  click(core, "reset_view");
  EXPECT_EQ(core.state().view.orbit_azimuth_deg, 0.0);
  EXPECT_EQ(core.state().view.zoom, 1.0);
  EXPECT_EQ(core.state().view.pan, Eigen::Vector2d::Zero());
  core.frame(1.0 / 60);
  EXPECT_TRUE(scenePart(core.image()) == scenePart(front))
      << "reset view gives the first picture back";
}

TEST(PanelGl, HoldingACoordinateOverridesItsMotion) {
  ViewerCore core(smallViewer());
  core.frame(1.0 / 60);
  const int c = core.scene().model.coordinateIndex("theta2");
  ASSERT_GE(c, 0);
  click(core, "tab.motion");
  click(core, "hold.theta2");
  ASSERT_TRUE(core.state().overrides[std::size_t(c)].enabled);
  const double held = core.state().overrides[std::size_t(c)].value;
  EXPECT_EQ(core.scene().model.coordinates[std::size_t(c)].kind, MotionKind::Constant);
  EXPECT_EQ(core.data().q[std::size_t(c)].v, held);
  EXPECT_EQ(core.data().q[std::size_t(c)].d, 0.0);
  // Dragging its slider moves the held value; time still drives the other coordinate.
  const WidgetRect r = core.state().widgets.at("coordinate.theta2");
  drag(core, 0, r.x0 + 0.5f * (r.x1 - r.x0), r.cy(), r.x0 + 0.2f * (r.x1 - r.x0), r.cy());
  EXPECT_LT(core.state().overrides[std::size_t(c)].value, held);
  EXPECT_EQ(core.data().q[std::size_t(c)].v, core.state().overrides[std::size_t(c)].value);
  // The equivalent command line holds it too.
  const std::vector<std::string> words = core.figureCommand("f.png");
  bool found = false;
  for (std::size_t i = 0; i + 1 < words.size(); ++i)
    found |= words[i] == "--set" && words[i + 1].rfind("theta2=", 0) == 0;
  EXPECT_TRUE(found);
}

TEST(PanelGl, SaveFigureWritesTheFigureAndItsCommandReproducesIt) {
  ViewerCore core(smallViewer());
  core.frame(1.0 / 60);
  click(core, "layer.grid");
  click(core, "tab.export");
  click(core, "save_figure");
  ASSERT_FALSE(core.state().messages.empty());
  const std::string& command = core.state().messages.front();
  EXPECT_EQ(command.rfind("kinviz figure two_link -o ", 0), 0u) << command;
  EXPECT_NE(command.find("--hide grid"), std::string::npos) << command;
  EXPECT_NE(command.find("--size 800x500"), std::string::npos) << command;
  EXPECT_NE(core.state().messages.back().find("wrote "), std::string::npos)
      << core.state().messages.back();
}

TEST(PanelGl, RenderSequenceShowsProgressAndFinishes) {
  ViewerOptions o = smallViewer();
  o.sequence_duration = 0.2;
  ViewerCore core(o);
  core.frame(1.0 / 60);
  click(core, "tab.export");
  click(core, "render_sequence");
  EXPECT_TRUE(core.sequenceRunning() || core.state().sequence_progress < 0);
  int guard = 0;
  while (core.sequenceRunning() && guard++ < 400) core.frame(1.0 / 60);
  EXPECT_FALSE(core.sequenceRunning());
  bool wrote = false, command = false;
  for (const std::string& m : core.state().messages) {
    wrote |= m.find("wrote 6 frames") == 0;
    command |=
        m.find("kinviz render two_link -o ") == 0 && m.find("--duration 0.2") != std::string::npos;
  }
  EXPECT_TRUE(wrote);
  EXPECT_TRUE(command);
}

// ---------------------------------------------------------------------------------------------
// Without GL
// ---------------------------------------------------------------------------------------------

TEST(Panel, PlaybackLoopsOrStopsAtTheEnd) {
  const Scene scene = loadScene("two_link");
  SidePanelState s = initialSidePanelState(scene, {});
  s.playing = true;
  s.time = 4.0;
  s.speed = 2.0;
  EXPECT_TRUE(advancePlayback(scene, 0.5, s));  // 4 + 1 = 5 > 4.5: wraps to 0.5
  EXPECT_NEAR(s.time, 0.5, 1e-12);
  EXPECT_TRUE(s.playing);
  s.loop = false;
  s.time = 4.0;
  advancePlayback(scene, 0.5, s);
  EXPECT_EQ(s.time, 4.5);
  EXPECT_FALSE(s.playing);
  EXPECT_FALSE(advancePlayback(scene, 0.5, s));
}

TEST(Panel, ReadoutIsTheInertialStateInTheChosenFramesComponents) {
  const Scene scene = loadScene("two_link");
  const Model& m = scene.model;
  Data data(m);
  evaluate(m, data, 1.3);
  ReadoutChoice c;
  c.index = m.pointIndex("Q");
  c.expressed_in = m.frameIndex("F2");
  const Readout r = computeReadout(m, data, c);
  const PointState p = pointState(m, data, c.index);
  const Eigen::Matrix3d R_IF = frameState(m, data, c.expressed_in).R_IN;
  EXPECT_EIGEN_NEAR(R_IF * r.F_r_OP, p.I_r_OP, 1e-12);
  EXPECT_EIGEN_NEAR(R_IF * r.F_v_P, p.I_v_P, 1e-12);
  EXPECT_EIGEN_NEAR(R_IF * r.F_a_P, p.I_a_P, 1e-12);
  // Q is the tip of link 2 (length a2 = 0.75) on F2's x axis: its velocity relative to F2's
  // origin P is omega x r, so in F2 components the y part is (theta1' + theta2') * a2 plus P's.
  c.frame = true;
  c.index = m.frameIndex("F2");
  const Readout origin = computeReadout(m, data, c);
  const double omega = data.q[0].d + data.q[1].d;
  EXPECT_NEAR(r.F_v_P.y() - origin.F_v_P.y(), omega * 0.75, 1e-12);
  EXPECT_NEAR(r.F_v_P.x() - origin.F_v_P.x(), 0.0, 1e-12);
  c.index = 99;
  EXPECT_THROW(computeReadout(m, data, c), std::out_of_range);
}

TEST(Panel, InitialRangesCoverTheMotion) {
  const Scene scene = loadScene("two_link");
  const SidePanelState s = initialSidePanelState(scene, {});
  ASSERT_EQ(s.ranges.size(), 2u);
  // theta1 = pi/6 + 0.45 sin(0.9 t): within the range with room to spare.
  EXPECT_LT(s.ranges[0].first, 3.14159265358979 / 6 - 0.4);
  EXPECT_GT(s.ranges[0].second, 3.14159265358979 / 6 + 0.4);
  EXPECT_FALSE(s.overrides[0].enabled);
}

}  // namespace
}  // namespace kinviz
