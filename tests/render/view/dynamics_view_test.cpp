// Draw-list tests of the dynamics layer, without GL: the torque arcs (sense, sweep, label), the
// prismatic joint force, the gravity forces at the centres of mass, the centre-of-mass marker,
// the legend, the layer switch and the show errors. Scenes are real YAML.

#include "render/view/dynamics_view.hpp"

#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <string>
#include <tuple>
#include <utility>

#include "kinematics/algorithm/centre_of_mass.hpp"
#include "kinematics/multibody/evaluate.hpp"
#include "render/view/scene_view.hpp"
#include "render/view/torque_arc_side.hpp"

namespace kinviz::render {
namespace {

// One link of mass m, centre of mass at l, scripted theta(t) = 0.3 + 0.5 t^2 (theta'' = 1): the
// torque it needs is tau = (I_C + m l^2) theta'' + m g l cos(theta) (gravity -g e2), with
// I_C = 0.05 about the centre of mass.
constexpr const char* kLink = R"(
parameters: {m: 2.0, l: 0.5}
frames:
  - name: B
    joint: {type: revolute, axis: z, coordinate: theta, motion: "0.3 + 0.5*t^2"}
    inertia: {mass: m, com: [l, 0, 0], tensor: [0, 0.05, 0.05]}
  - name: S
    joint: {type: prismatic, axis: x, coordinate: s, motion: "0.4*t^2"}
    position: [0, -1, 0]
    inertia: {mass: 3, com: [0, 0, 0]}
show:
  torques: [theta, s]
  gravity_forces: all
  centre_of_mass: true
  torque_scale: 0.1
  force_scale: 0.05
)";

Data at(const Scene& scene, double t) {
  Data data(scene.model);
  evaluate(scene.model, data, t);
  return data;
}

ViewOptions options() {
  ViewOptions o;
  o.width = 640;
  o.height = 400;
  return o;
}

std::string plain(const Text& t) {
  std::string s;
  for (const TextSpan& span : t.spans)
    s += (span.script == Script::Subscript ? "_" : "") + span.text;
  return s;
}

const Text* labelNaming(const DrawList& list, ItemKind kind, std::size_t index) {
  for (const Text& t : list.texts)
    if (t.names.kind == kind && t.names.index == int(index)) return &t;
  return nullptr;
}

bool sameColor(const Color& a, const Color& b) {
  return a.r == b.r && a.g == b.g && a.b == b.b;
}

TEST(DynamicsView, TorqueArcTurnsWithTheTorqueAndSweepsInProportion) {
  const Scene s = parseScene(kLink, "link.yaml");
  const DynamicsColors colors = dynamicsColors(false);
  for (const double t : {0.2, 1.9}) {  // theta = 0.32 (tau > 0) and 2.105 (tau < 0 + 1.2)
    const Data data = at(s, t);
    const SceneView view(s, options());
    const DrawList list = view.build(data);
    const double th = 0.3 + 0.5 * t * t;
    const double tau = (0.05 + 2.0 * 0.25) * 1.0 + 2.0 * 9.81 * 0.5 * std::cos(th);
    const Polyline* arc = nullptr;
    std::size_t index = 0;
    for (std::size_t i = 0; i < list.polylines.size(); ++i)
      if (sameColor(list.polylines[i].color, colors.torque)) arc = &list.polylines[i], index = i;
    ASSERT_NE(arc, nullptr) << t;
    // Around the joint at O: the arc and its head (an arrow from the arc's end) sweep
    // |tau| * torque_scale, in the sense of tau.
    std::vector<Eigen::Vector3f> path = arc->points;
    for (const Arrow& a : list.arrows)
      if (sameColor(a.color, colors.torque) && (a.tail - path.back()).norm() < 1e-6f)
        path.push_back(a.head);
    ASSERT_EQ(path.size(), arc->points.size() + 1);
    double swept = 0.0;
    for (std::size_t k = 1; k < path.size(); ++k) {
      const Eigen::Vector2d a = path[k - 1].head<2>().cast<double>();
      const Eigen::Vector2d b = path[k].head<2>().cast<double>();
      swept += std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));
    }
    EXPECT_NEAR(swept, tau * 0.1, 1e-5) << t;
    const Text* label = labelNaming(list, ItemKind::Polyline, index);
    ASSERT_NE(label, nullptr);
    EXPECT_EQ(plain(*label), "\u03c4_\u03b8");  // tau of the coordinate theta
    EXPECT_TRUE(sameColor(label->color, colors.torque));
  }
}

// The drawer draws the evaluation's numbers (Data::dynamics) and computes none of its own: the
// arc sweeps data.dynamics.tau * torque_scale, follows a changed tau, and draws nothing when the
// evaluation computed no dynamics.
TEST(DynamicsView, DrawsTheTorquesOfTheEvaluation) {
  const Scene s = parseScene(kLink, "link.yaml");
  ASSERT_TRUE(s.model.evaluate_dynamics);
  const DynamicsColors colors = dynamicsColors(false);
  const SceneView view(s, options());
  const auto sweptAndSlide = [&](const Data& data) {
    const DrawList list = view.build(data);
    double swept = 0.0, slide = 0.0;
    for (std::size_t i = 0; i < list.polylines.size(); ++i) {
      const Polyline& arc = list.polylines[i];
      if (!sameColor(arc.color, colors.torque)) continue;
      std::vector<Eigen::Vector3f> path = arc.points;
      for (const Arrow& a : list.arrows)
        if (sameColor(a.color, colors.torque) && (a.tail - path.back()).norm() < 1e-6f)
          path.push_back(a.head);
      for (std::size_t k = 1; k < path.size(); ++k) {
        const Eigen::Vector2d a = path[k - 1].head<2>().cast<double>();
        const Eigen::Vector2d b = path[k].head<2>().cast<double>();
        swept += std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));
      }
    }
    for (std::size_t i = 0; i < list.arrows.size(); ++i) {
      const Text* label = labelNaming(list, ItemKind::Arrow, i);
      if (label != nullptr && plain(*label) == "\u03c4_s")
        slide = double(list.arrows[i].head.x() - list.arrows[i].tail.x());
    }
    return std::pair(swept, slide);
  };
  Data data = at(s, 0.5);
  ASSERT_TRUE(data.dynamics.evaluated);
  ASSERT_EQ(data.dynamics.coordinates, (std::vector<int>{0, 1}));
  auto [swept, slide] = sweptAndSlide(data);
  EXPECT_NEAR(swept, data.dynamics.tau(0) * 0.1, 1e-5);
  EXPECT_NEAR(slide, data.dynamics.tau(1) * 0.1, 1e-6);
  data.dynamics.tau << -4.0, 5.0;
  std::tie(swept, slide) = sweptAndSlide(data);
  EXPECT_NEAR(swept, -0.4, 1e-5);
  EXPECT_NEAR(slide, 0.5, 1e-6);
  data.dynamics.evaluated = false;
  std::tie(swept, slide) = sweptAndSlide(data);
  EXPECT_EQ(swept, 0.0);
  EXPECT_EQ(slide, 0.0);
}

TEST(DynamicsView, PrismaticForceGravityForcesAndCentreOfMass) {
  const Scene s = parseScene(kLink, "link.yaml");
  const DynamicsColors colors = dynamicsColors(false);
  const Data data = at(s, 1.0);
  const DrawList list = SceneView(s, options()).build(data);
  const float lift = float(0.05 * SceneView(s, options()).motion().characteristic);
  int forces = 0, prismatic = 0;
  for (std::size_t i = 0; i < list.arrows.size(); ++i) {
    const Arrow& a = list.arrows[i];
    const Text* label = labelNaming(list, ItemKind::Arrow, i);
    if (sameColor(a.color, colors.force)) {
      ++forces;
      // m_i g from the centre of mass: link (m = 2 at l along B), slider (3 kg at S's origin).
      ASSERT_NE(label, nullptr);
      const bool link = plain(*label) == "m_1 g";
      const double mass = link ? 2.0 : 3.0;
      EXPECT_NEAR(a.head.y() - a.tail.y(), -mass * 9.81 * 0.05, 1e-5);
      EXPECT_NEAR(a.head.x() - a.tail.x(), 0.0, 1e-6);
      const double th = 0.8;
      const Eigen::Vector2d C = link ? Eigen::Vector2d(0.5 * std::cos(th), 0.5 * std::sin(th))
                                     : Eigen::Vector2d(0.4, -1.0);
      EXPECT_NEAR(a.tail.x(), C.x(), 1e-6);
      EXPECT_NEAR(a.tail.y(), C.y(), 1e-6);
      EXPECT_NEAR(a.tail.z(), lift, 1e-6);
      if (!link) {
        EXPECT_EQ(plain(*label), "m_2 g");
      }
    } else if (label != nullptr && plain(*label) == "\u03c4_s") {
      // The slider's force: m s'' = 3 * 0.8 along x (gravity is across the axis).
      ++prismatic;
      EXPECT_NEAR(a.head.x() - a.tail.x(), 3.0 * 0.8 * 0.1, 1e-6);
      EXPECT_NEAR(a.head.y() - a.tail.y(), 0.0, 1e-6);
    }
  }
  EXPECT_EQ(forces, 2);
  EXPECT_EQ(prismatic, 1);
  // The whole mechanism's centre of mass: a quartered disc over an open one, labelled C.
  const CentreOfMass c = centreOfMass(s.model, data);
  int found = 0;
  for (std::size_t i = 0; i < list.markers.size(); ++i) {
    const Marker& mk = list.markers[i];
    if (mk.shape != MarkerShape::CentreOfMass) continue;
    ASSERT_GT(i, 0u);
    EXPECT_EQ(list.markers[i - 1].shape, MarkerShape::Dot);
    EXPECT_TRUE(sameColor(list.markers[i - 1].color, colors.background));
    if (const Text* label = labelNaming(list, ItemKind::Marker, i)) {
      EXPECT_EQ(plain(*label), "C");
      EXPECT_NEAR(mk.position.x(), c.I_r_OC.x(), 1e-6);
      EXPECT_NEAR(mk.position.y(), c.I_r_OC.y(), 1e-6);
      EXPECT_GT(mk.size_px, 15.0f);
    }
    ++found;
  }
  EXPECT_EQ(found, 3);  // two bodies' centres and the mechanism's
  // The legend explains the three.
  std::string legend;
  for (const Text& t : list.texts)
    if (t.screen_space) legend += plain(t) + "|";
  EXPECT_NE(legend.find("joint torque"), std::string::npos) << legend;
  EXPECT_NE(legend.find("gravity force"), std::string::npos) << legend;
  EXPECT_NE(legend.find("centre of mass"), std::string::npos) << legend;
}

// The torque arc keeps off the link that meets its joint: a link held straight up has its arc
// below the joint; with the grid's axis lines through the joint as well, the arc lies in a free
// quadrant, touching neither the link nor an axis.
TEST(DynamicsView, TorqueArcSitsOnTheSideAwayFromTheLink) {
  const std::string link = R"(
frames:
  - name: B
    joint: {type: revolute, axis: z, coordinate: theta, motion: "1.5707963267948966 + 0.5*t^2"}
    inertia: {mass: 2, com: [0.5, 0, 0], tensor: [0, 0.05, 0.05]}
bodies:
  - {frame: B, shape: link, to: [1, 0, 0], width: 0.05}
show:
  frames: []
  torques: [theta]
  torque_scale: 2   # tau = 0.55 N m: an arc of 1.1 rad, which fits in a free quadrant
  grid: GRID
)";
  const DynamicsColors colors = dynamicsColors(false);
  for (const std::string grid : {"false", "true"}) {
    std::string text = link;
    text.replace(text.find("GRID"), 4, grid);
    const Scene s = parseScene(text, "link.yaml");
    const DrawList list = SceneView(s, options()).build(at(s, 0.0));
    const Polyline* arc = nullptr;
    for (const Polyline& p : list.polylines)
      if (sameColor(p.color, colors.torque)) arc = &p;
    ASSERT_NE(arc, nullptr) << grid;
    if (grid == "false") {
      const Eigen::Vector3f mid = arc->points[arc->points.size() / 2];
      EXPECT_LT(mid.y(), 0.0f);  // below the joint at O, the link pointing up
      // (the polyline stops short of the head, so its middle is 0.2 rad off the arc's)
      EXPECT_LT(std::abs(mid.x()), 0.3f * std::abs(mid.y()));
    }
    // No point of the arc on the link (+y) or, with the grid, on an axis through O.
    for (const Eigen::Vector3f& p : arc->points) {
      const double a = std::atan2(p.y(), p.x());
      const double to_link = std::abs(std::remainder(a - M_PI / 2, 2 * M_PI));
      EXPECT_GT(to_link, 0.05) << grid;
      if (grid == "true") {
        EXPECT_GT(std::abs(std::remainder(a, M_PI / 2)), 0.05) << grid << " at " << a;
      }
    }
  }
}

// Torque and weight labels are set like every other label (label_markup.hpp): the variable in
// italic serif, the index an upright serif subscript, g bold italic.
// The elbow of an arm bends through straight (the forearm from 0.6 rad below the upper arm's
// line to 0.4 above): chosen frame by frame the arc would flip from above the elbow to below it;
// the render keeps it above for the whole animation, in every frame.
TEST(DynamicsView, TorqueArcKeepsItsSideOverAnAnimation) {
  const Scene s = parseScene(R"yaml(
time: {start: 0, end: 4}
frames:
  - name: A
    joint: {type: revolute, axis: z, coordinate: a, motion: "0"}
    inertia: {mass: 1, com: [0.5, 0, 0]}
  - name: B
    parent: A
    position: [1, 0, 0]
    joint: {type: revolute, axis: z, coordinate: b, motion: "-0.6 + 0.25*t"}
    inertia: {mass: 1, com: [0.5, 0, 0]}
bodies:
  - {frame: A, shape: link, to: [1, 0, 0]}
  - {frame: B, shape: link, to: [1, 0, 0]}
show: {grid: false, torques: [b]}
)yaml",
                             "elbow.yaml");
  const DynamicsColors colors = dynamicsColors(false);
  const SceneView view(s, options());
  int frames = 0;
  for (int k = 0; k <= 40; ++k) {
    const double t = 0.1 * k, b = -0.6 + 0.25 * t;
    const Data data = at(s, t);
    const DrawList list = view.build(data);
    const Text* label = nullptr;
    for (std::size_t i = 0; i < list.polylines.size(); ++i)
      if (sameColor(list.polylines[i].color, colors.torque))
        label = labelNaming(list, ItemKind::Polyline, i);
    ASSERT_NE(label, nullptr) << t;
    // The label sits at the arc's middle, r from the elbow at (1, 0) along the side.
    EXPECT_GT(label->anchor.y(), 0.0f) << "t = " << t;
    // Frame by frame the widest free angle is below the elbow once the forearm points above.
    const std::vector<Eigen::Vector3d> blocked = {-Eigen::Vector3d::UnitX(),
                                                  {std::cos(b), std::sin(b), 0.0}};
    if (torqueArcSide(Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY(), blocked).y() < 0.0)
      ++frames;
  }
  EXPECT_GT(frames, 10);  // the frames where the side would otherwise flip
}

TEST(DynamicsView, TorqueAndWeightLabelsUseTheMathTypography) {
  const Scene s = parseScene(kLink, "link.yaml");
  const DrawList list = SceneView(s, options()).build(at(s, 1.0));
  int checked = 0;
  for (const Text& t : list.texts) {
    const std::string p = plain(t);
    if (p != "\u03c4_\u03b8" && p != "m_1 g" && p != "C") continue;
    ++checked;
    for (const TextSpan& span : t.spans) {
      if (span.text == " ") continue;
      EXPECT_TRUE(span.serif) << p << ": " << span.text;
      const bool digit = std::isdigit(static_cast<unsigned char>(span.text[0])) != 0;
      EXPECT_EQ(span.italic, !digit) << p << ": " << span.text;
      // The subscripts: the 1 of m_1, the theta of tau_theta (the coordinate's name).
      const bool subscript = digit || span.text == "\u03b8";
      EXPECT_EQ(span.script == Script::Subscript, subscript) << p << ": " << span.text;
      EXPECT_EQ(span.bold, span.text == "g") << p << ": " << span.text;
    }
  }
  EXPECT_GE(checked, 3);
}

TEST(DynamicsView, HiddenLayerAndSceneWithoutTheKeysDrawNothing) {
  const Scene s = parseScene(kLink, "link.yaml");
  ViewOptions o = options();
  o.layers.dynamics = false;
  const DrawList hidden = SceneView(s, o).build(at(s, 1.0));
  for (const Marker& m : hidden.markers) EXPECT_NE(m.shape, MarkerShape::CentreOfMass);
  EXPECT_TRUE(hidden.arrows.empty());
  const Scene plainScene = parseScene(
      "frames:\n  - name: B\n    joint: {type: revolute, motion: t}\n"
      "    inertia: {mass: 1, com: [1, 0, 0]}\n",
      "plain.yaml");
  DrawList list;
  list.camera = SceneView(plainScene, options()).camera();
  addDynamics(list, plainScene, at(plainScene, 0.5), false, 0.0f);
  EXPECT_TRUE(list.arrows.empty());
  EXPECT_TRUE(list.markers.empty());
  EXPECT_TRUE(list.polylines.empty());
}

void expectError(const std::string& yaml, int line, int column, const std::string& part) {
  try {
    parseScene(yaml, "test.yaml");
    ADD_FAILURE() << "no SceneError for " << part;
  } catch (const SceneError& e) {
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.column(), column) << e.what();
    EXPECT_NE(e.message().find(part), std::string::npos) << e.what();
  }
}

TEST(DynamicsView, ShowKeyErrors) {
  const std::string frames =
      "frames:\n  - name: B\n    joint: {type: revolute, coordinate: th, motion: t}\n"
      "    inertia: {mass: 1, com: [1, 0, 0]}\n";
  expectError(frames + "show: {torques: [thx]}\n", 5, 18,
              "show torques 'thx' is not a coordinate (did you mean 'th'?)");
  expectError(frames + "show: {gravity_forces: [C]}\n", 5, 25, "is not a frame");
  expectError(frames + "show: {centre_of_mass: maybe}\n", 5, 24, "must be true or false");
  expectError(frames + "show: {torque_scale: -1}\n", 5, 22, "must be greater than 0");
  expectError(frames + "show: {torques: theta}\n", 5, 17, "must be a list of coordinate names");
}

}  // namespace
}  // namespace kinviz::render
