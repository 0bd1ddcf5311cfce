#include "app/plot/plot_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <sstream>

#include "app/cli/args.hpp"
#include "app/cli/time_list.hpp"
#include "app/commands/scene_commands.hpp"
#include "app/eval/eval_table.hpp"
#include "app/io/scene_source.hpp"
#include "kinematics/multibody/evaluate.hpp"
#include "kinematics/multibody/forward_kinematics.hpp"
#include "kinematics/scene/figure/quantity_names.hpp"
#include "render/text/label_markup.hpp"
#include "render/view/scene_view.hpp"

namespace kinviz {
namespace {

// The CSV `kinviz eval --times T1,T2,... --csv` prints, as columns by name.
std::map<std::string, std::vector<double>> evalCsv(const Scene& scene,
                                                   const std::vector<double>& times) {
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
  std::vector<std::string> names;
  std::stringstream hs(line);
  while (std::getline(hs, cell, ',')) names.push_back(cell);
  std::map<std::string, std::vector<double>> columns;
  while (std::getline(ss, line)) {
    std::stringstream rs(line + ",");
    for (const std::string& name : names) {
      std::getline(rs, cell, ',');
      columns[name].push_back(cell.empty() ? NAN : std::strtod(cell.c_str(), nullptr));
    }
  }
  return columns;
}

TEST(PlotModel, QuantityListsSplitAtCommasInOrderAndNameTheirOption) {
  EXPECT_EQ(quantityList({"a.q,b.qd", "c.x"}, "y"),
            (std::vector<std::string>{"a.q", "b.qd", "c.x"}));
  EXPECT_TRUE(quantityList({}, "plot").empty());
  for (const std::string bad : {"a,,b", "a,", ",a", ""}) {
    try {
      quantityList({bad}, "plot");
      FAIL() << bad;
    } catch (const UsageError& e) {
      EXPECT_EQ(std::string(e.what()), "option --plot: '" + bad +
                                           "' has an empty quantity name, expected names "
                                           "separated by commas");
    }
  }
}

TEST(PlotModel, PlottedDataAreTheEvalOutputAtTheSameTimes) {
  const Scene scene = loadScene("spatial_arm");
  PlotRequest r;
  r.y = {"coordinates.q1.qd", "points.E.velocity.x", "frames.L3.angular_velocity.z"};
  r.from = 0.0;
  r.to = 2.0;
  r.samples = 57;
  const render::PlotModel model = buildPlotModel(scene, r);
  ASSERT_EQ(model.times, evenTimes(0.0, 2.0, 57));
  const auto csv = evalCsv(scene, model.times);
  ASSERT_EQ(model.y.size(), 3u);
  for (const render::PlotQuantity& q : model.y) {
    ASSERT_TRUE(csv.count(q.path)) << q.path;
    EXPECT_EQ(q.values, csv.at(q.path)) << q.path;  // exactly: the same doubles
  }
  EXPECT_EQ(model.x.values, model.times);
  EXPECT_TRUE(model.x_is_time);
}

TEST(PlotModel, PhasePortraitPairsQuantitiesAtEachInstant) {
  const Scene scene = loadScene("two_link");
  PlotRequest r;
  r.x = "coordinates.theta1.q";
  r.y = {"coordinates.theta1.qd"};
  r.from = 0.0;
  r.to = 3.0;
  r.samples = 31;
  const render::PlotModel model = buildPlotModel(scene, r);
  Data data(scene.model);
  for (std::size_t k = 0; k < model.times.size(); ++k) {
    evaluate(scene.model, data, model.times[k]);
    EXPECT_EQ(model.x.values[k], data.q[0].v);
    EXPECT_EQ(model.y[0].values[k], data.q[0].d);
  }
  EXPECT_FALSE(model.x_is_time);
  EXPECT_EQ(model.x.unit, "rad");
  EXPECT_EQ(model.y[0].unit, "rad/s");
  EXPECT_EQ(model.y[0].markup, "thetadot_{1}");
}

TEST(PlotModel, BadNameIsAUsageErrorWithASuggestion) {
  const Scene scene = loadScene("two_link");
  PlotRequest r;
  r.y = {"points.Q.velocty.x"};
  r.to = 1.0;
  try {
    buildPlotModel(scene, r);
    FAIL() << "no error";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("option --y: 'points.Q.velocty.x' is not a quantity"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("did you mean 'points.Q.velocity.x'"), std::string::npos)
        << e.what();
  }
  r.y = {"time"};
  r.x = "tme";
  EXPECT_THROW(buildPlotModel(scene, r), UsageError);
}

// Degrees on request: per quantity with ":deg", for every angle quantity with --units deg (a
// ":rad" keeps one in radians); each value exactly q * 180 / pi of the value eval prints, the
// unit as ISO 80000 writes it.
TEST(PlotModel, AnglesInDegreesAreTheEvalValuesTimes180OverPi) {
  const Scene scene = loadScene("two_link");
  PlotRequest r;
  r.x = "coordinates.theta1.q:deg";
  r.y = {"coordinates.theta2.q:deg", "coordinates.theta1.qd", "frames.F2.angular_velocity.z",
         "points.Q.position.x"};
  r.to = 3.0;
  r.samples = 23;
  r.angles = AngleUnit::Radian;
  const render::PlotModel rad = buildPlotModel(scene, r);
  const auto csv = evalCsv(scene, rad.times);
  EXPECT_EQ(rad.x.unit, "°");
  EXPECT_EQ(rad.y[0].unit, "°");
  EXPECT_EQ(rad.y[1].unit, "rad/s");
  for (std::size_t k = 0; k < rad.times.size(); ++k) {
    EXPECT_EQ(rad.x.values[k], csv.at("coordinates.theta1.q")[k] * 180.0 / std::numbers::pi);
    EXPECT_EQ(rad.y[0].values[k], csv.at("coordinates.theta2.q")[k] * 180.0 / std::numbers::pi);
    EXPECT_EQ(rad.y[1].values[k], csv.at("coordinates.theta1.qd")[k]);
  }
  EXPECT_FALSE(rad.x_is_time);
  r.angles = AngleUnit::Degree;  // --units deg
  r.y[0] = "coordinates.theta2.q:rad";
  const render::PlotModel deg = buildPlotModel(scene, r);
  EXPECT_EQ(deg.y[0].unit, "rad");
  EXPECT_EQ(deg.y[1].unit, "°/s");
  EXPECT_EQ(deg.y[2].unit, "°/s");
  EXPECT_EQ(deg.y[3].unit, "m");  // not an angle: as it is
  for (std::size_t k = 0; k < deg.times.size(); ++k) {
    EXPECT_EQ(deg.y[0].values[k], csv.at("coordinates.theta2.q")[k]);
    EXPECT_EQ(deg.y[1].values[k], csv.at("coordinates.theta1.qd")[k] * 180.0 / std::numbers::pi);
    EXPECT_EQ(deg.y[2].values[k],
              csv.at("frames.F2.angular_velocity.z")[k] * 180.0 / std::numbers::pi);
    EXPECT_EQ(deg.y[3].values[k], csv.at("points.Q.position.x")[k]);
  }
}

TEST(PlotModel, AUnitSuffixOnlyDegOrRadAndOnlyOnAnAngle) {
  const Scene scene = loadScene("two_link");
  const auto error = [&](const std::string& x, const std::string& y) {
    PlotRequest r;
    r.x = x;
    r.y = {y};
    r.to = 1.0;
    r.samples = 3;
    try {
      buildPlotModel(scene, r);
    } catch (const UsageError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error("time", "coordinates.theta1.q:grad"),
            "option --y: 'coordinates.theta1.q:grad' asks for the unit 'grad', expected :deg or "
            ":rad after an angle quantity");
  EXPECT_EQ(error("points.Q.position.x:deg", "time"),
            "option --x: 'points.Q.position.x:deg': 'points.Q.position.x' is in m, not an angle, "
            "expected :deg or :rad only after an angle or an angular rate (rad, rad/s, rad/s²)");
  EXPECT_EQ(error("time", "coordinates.theta1.qq:deg")
                .rfind("option --y: 'coordinates.theta1.qq' is not a quantity of the scene (did "
                       "you mean 'coordinates.theta1.q'?)",
                       0),
            0u);
}

TEST(PlotModel, LabelsUseTheSeedNotation) {
  EXPECT_EQ(quantityMarkup("time", "I"), "t");
  EXPECT_EQ(quantityMarkup("coordinates.theta1.q", "I"), "theta_{1}");
  EXPECT_EQ(quantityMarkup("coordinates.phi.qdd", "I"), "phiddot");
  EXPECT_EQ(quantityMarkup("points.Q.velocity.x", "I"), "v_{Q,x}");
  EXPECT_EQ(quantityMarkup("points.Q.position.y", "I"), "y_{Q}");
  EXPECT_EQ(quantityMarkup("frames.B.angular_velocity.z", "I"), "omega_{IB,z}");
  EXPECT_EQ(quantityMarkup("frames.B.rotation.x.y", "I"), "R_{IB,xy}");
  EXPECT_EQ(quantityMarkup("frames.B.icr.position.x", "I"), "x_{C,B}");
  EXPECT_EQ(quantityMarkup("dynamics.tau.theta1", "I"), "tau_{theta1}");
  EXPECT_EQ(quantityMarkup("dynamics.mass_matrix.0.1", "I"), "M_{12}");
  EXPECT_EQ(quantityMarkup("dynamics.energy.kinetic", "I"), "T");
  EXPECT_EQ(quantityMarkup("coordinates.W.travel.qd", "I"), "W.traveldot");
  EXPECT_EQ(quantityMarkup("points.W.c.velocity.y", "I"), "v_{W.c,y}");
  EXPECT_EQ(quantityMarkup("vectors.r_OP.components.x", "I"), "r_{OP,x}");
}

// One naming source for joint forces: the plot legend, the picture's torque labels and the rows
// of `kinviz eval` name the torque of theta1 alike (jointForceMarkup).
TEST(PlotModel, JointForcesAreNamedAsThePictureAndEvalNameThem) {
  const Scene scene = loadScene("two_link_pd");
  ASSERT_EQ(scene.show.dynamics.torques.size(), 2u);
  PlotRequest r;
  r.y = {"dynamics.tau.theta1", "dynamics.tau.theta2"};
  r.from = 0.0;
  r.to = 1.0;
  r.samples = 3;
  const render::PlotModel model = buildPlotModel(scene, r);
  Data data(scene.model);
  evaluate(scene.model, data, 0.5);
  render::ViewOptions o;
  o.width = 800;
  o.height = 600;
  const render::DrawList list = render::SceneView(scene, o).build(data);
  testing::internal::CaptureStdout();
  ASSERT_EQ(runEval({"two_link_pd", "--time", "0.5"}), 0);
  const std::string eval = testing::internal::GetCapturedStdout();
  for (int c = 0; c < 2; ++c) {
    SCOPED_TRACE(c);
    EXPECT_EQ(model.y[std::size_t(c)].markup,
              jointForceMarkup(scene.model, scene.show.dynamics.torques, c));
    EXPECT_EQ(model.y[std::size_t(c)].markup, "tau_{" + std::to_string(c + 1) + "}");
    const std::string drawn = render::plainText(render::parseLabel(model.y[std::size_t(c)].markup));
    bool in_picture = false;
    for (const render::Text& t : list.texts) in_picture |= render::plainText(t.spans) == drawn;
    EXPECT_TRUE(in_picture) << drawn;
    const std::string row = scene.model.coordinates[std::size_t(c)].name + " (" +
                            jointForceText(scene.model, scene.show.dynamics.torques, c) + ")";
    EXPECT_NE(eval.find(row), std::string::npos) << eval;
  }
  // Without the model (no scene to ask) the path's name stays.
  EXPECT_EQ(quantityMarkup("dynamics.tau.theta1", "I"), "tau_{theta1}");
}

}  // namespace
}  // namespace kinviz
