#include "app/plot/plot_panel_request.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>

#include "app/cli/args.hpp"
#include "app/eval/eval_table.hpp"
#include "app/io/scene_source.hpp"
#include "kinematics/multibody/evaluate.hpp"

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

TEST(PlotPanelRequest, PlottedDataAreTheEvalOutputAtTheSameTimes) {
  const Scene scene = loadScene("two_link");
  const PlotPanel panel(scene, request({"coordinates.theta1.qd", "points.Q.velocity.x"}), 1280, 720,
                        1.0f, render::Theme::Light, false);
  const render::PlotModel& m = panel.model();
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

TEST(PlotPanelRequest, ALayoutFromSampledSeriesEqualsOneThatSamples) {
  const Scene scene = loadScene("two_link");
  const PlotPanelRequest r = request({"coordinates.theta1.q"});
  const PlotPanel sampled(scene, r, 1280, 720, 1.0f, render::Theme::Light, false);
  const PlotPanel laid_out(PlotPanel::sample(scene, r), r, 1280, 720, 1.0f, render::Theme::Light,
                           false);
  EXPECT_EQ(laid_out.model().y[0].values, sampled.model().y[0].values);
  EXPECT_EQ(laid_out.area().x0, sampled.area().x0);
  EXPECT_EQ(laid_out.area().y1, sampled.area().y1);
}

TEST(PlotPanelRequest, ABadQuantityIsAPlotOptionError) {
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

// The rocker's angle against the crank's beside four_bar, both in degrees (--plot
// coordinates.theta4.q --plot-x coordinates.theta2.q --plot-units deg): the dot at the
// picture's instant is the evaluated (theta2, theta4) in degrees, exactly at a sample time and
// within a hundredth of a pixel at a frame time between two samples.
TEST(PlotPanelRequest, APhasePortraitsDotIsTheEvaluatedPointAtTheInstant) {
  const Scene scene = loadScene("four_bar");
  PlotPanelRequest r = request({"coordinates.theta4.q"});
  r.x = "coordinates.theta2.q";
  r.axes.angles = AngleUnit::Degree;
  r.samples = 600;
  const PlotPanel panel(scene, r, 1280, 720, 1.0f, render::Theme::Light, false);
  const render::PlotModel& m = panel.model();
  EXPECT_EQ(m.x.unit, "°");
  EXPECT_EQ(m.y[0].unit, "°");
  EXPECT_FALSE(m.x_is_time);
  const render::PlotArea& a = panel.area();
  const int theta2 = scene.model.coordinateIndex("theta2");
  const int theta4 = scene.model.coordinateIndex("theta4");
  ASSERT_GE(theta2, 0);
  ASSERT_GE(theta4, 0);
  Data data(scene.model);
  const auto evaluated = [&](double t) {
    evaluate(scene.model, data, t);
    const double x = data.q[std::size_t(theta2)].v * 180.0 / std::numbers::pi;
    const double y = data.q[std::size_t(theta4)].v * 180.0 / std::numbers::pi;
    return Eigen::Vector2f(a.px(x), a.py(y));
  };
  for (const std::size_t k : {std::size_t(0), std::size_t(233), std::size_t(599)}) {
    const auto dot = panel.dotAt(0, m.times[k]);
    ASSERT_TRUE(dot);
    EXPECT_EQ(*dot, evaluated(m.times[k])) << "t = " << m.times[k];
  }
  for (const int frame : {7, 50, 101}) {
    const double t = scene.model.start_time + frame / scene.fps;
    const auto dot = panel.dotAt(0, t);
    ASSERT_TRUE(dot);
    EXPECT_LT((*dot - evaluated(t)).norm(), 0.01f) << "t = " << t;
  }
}

TEST(PlotPanelRequest, AxisOptionsNeedPlotAndNameTheirOption) {
  const auto error = [](const std::vector<std::string>& words) {
    Args args("kinviz figure SCENE");
    declarePlotPanelOptions(args);
    declarePlotPanelAxisOptions(args);
    args.parse(words);
    try {
      plotPanelRequest(args);
    } catch (const UsageError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error({"--plot-x", "coordinates.theta2.q"}),
            "option --plot-x: needs --plot QUANTITIES");
  EXPECT_EQ(error({"--plot-yrange", "0:1"}), "option --plot-yrange: needs --plot QUANTITIES");
  EXPECT_EQ(error({"--plot", "coordinates.theta4.q", "--plot-units", "gon"}),
            "option --plot-units: 'gon' is not a unit of angles, expected deg or rad");
  EXPECT_EQ(error({"--plot", "coordinates.theta4.q", "--plot-x", "coordinates.theta2.q:deg",
                   "--plot-xrange", "0:360"}),
            "");
  const Scene scene = loadScene("four_bar");
  PlotPanelRequest r = request({"coordinates.theta4.q:deg"});
  r.x = "points.K.position.x:deg";
  try {
    PlotPanel(scene, r, 1280, 720, 1.0f, render::Theme::Light, false);
    FAIL() << "no error";
  } catch (const UsageError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("option --plot-x: 'points.K.position.x:deg'", 0), 0u)
        << e.what();
  }
}

TEST(PlotPanelRequest, SeriesWithoutAFiniteValueAreAPlotOptionError) {
  const Scene scene = loadScene("two_link");
  const PlotPanelRequest r = request({"coordinates.theta1.q"});
  render::PlotModel m = PlotPanel::sample(scene, r);
  for (double& v : m.y[0].values) v = NAN;
  try {
    PlotPanel(m, r, 1280, 720, 1.0f, render::Theme::Light, false);
    FAIL() << "no error";
  } catch (const UsageError& e) {
    EXPECT_EQ(std::string(e.what()),
              "option --plot: plot: no finite value to draw in the chosen time range");
  }
}

}  // namespace
}  // namespace kinviz
