// Draw-list tests of the CPU layer (scene state -> draw list), without GL: what is drawn, where,
// in which colour, with which label. Scenes are real YAML parsed by the scene-file reader.

#include "render/view/scene_view.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <thread>

#include "tests/eigen_near.hpp"
#include "tests/example_names.hpp"

namespace kinviz::render {
namespace {

// The seed's one-link example: frame B turns about z by phi(t) = 0.3 + 0.8 t; P sits at
// B_r_BP = (l, 0, 0), so I_v_P = l phidot (-sin phi, cos phi, 0).
constexpr const char* kOneLink = R"(name: one_link_test
parameters: {l: 1.5}
time: {start: 0, end: 2, fps: 10}
frames:
  - name: B
    joint: {type: revolute, axis: z, coordinate: phi, motion: "0.3 + 0.8*t"}
points:
  - {name: O, frame: I}
  - {name: P, frame: B, position: [l, 0, 0]}
vectors:
  - {from: O, to: P, label: "r_OP"}
bodies:
  - {frame: B, shape: link, to: [l, 0, 0], width: 0.1, color: "#ff0000"}
show:
  frames: [I, B]
  points: [P]
  velocity: [P]
  scale: {velocity: 0.5}
)";

constexpr double kL = 1.5;
double phi(double t) {
  return 0.3 + 0.8 * t;
}

// The scene evaluated at t (the scene view evaluates nothing itself).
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
  for (const TextSpan& sp : t.spans) s += sp.text;
  return s;
}

std::vector<const Arrow*> arrowsOf(const DrawList& list, Quantity q) {
  std::vector<const Arrow*> out;
  for (const Arrow& a : list.arrows) {
    if (a.quantity == q) out.push_back(&a);
  }
  return out;
}

const Text* textSaying(const DrawList& list, const std::string& what) {
  for (const Text& t : list.texts) {
    if (plain(t) == what) return &t;
  }
  return nullptr;
}

bool sameColor(const Color& a, const Color& b) {
  return a.r == b.r && a.g == b.g && a.b == b.b && a.a == b.a;
}

bool legendSays(const DrawList& list, const std::string& entry) {
  return std::any_of(list.texts.begin(), list.texts.end(), [&](const Text& t) {
    return t.screen_space && plain(t).find(entry) != std::string::npos;
  });
}

TEST(SceneView, OneLinkVelocityArrowStartsAtPAndIsScaledVP) {
  const Scene scene = parseScene(kOneLink, "one_link_test.yaml");
  const SceneView view(scene, options());
  for (const double t : {0.0, 0.7, 1.9}) {
    SCOPED_TRACE(t);
    const DrawList list = view.build(at(scene, t));
    const double p = phi(t), phidot = 0.8;
    const Eigen::Vector3f I_r_OP(float(kL * std::cos(p)), float(kL * std::sin(p)), 0);
    const Eigen::Vector3f I_v_P(float(-kL * phidot * std::sin(p)), float(kL * phidot * std::cos(p)),
                                0);
    const auto v = arrowsOf(list, Quantity::Velocity);
    ASSERT_EQ(v.size(), 1u);
    // Planar scenes lift arrows slightly towards the viewer; compare in the plane.
    EXPECT_NEAR(v[0]->tail.x(), I_r_OP.x(), 1e-5);
    EXPECT_NEAR(v[0]->tail.y(), I_r_OP.y(), 1e-5);
    EXPECT_EIGEN_NEAR(Eigen::Vector3f(v[0]->head - v[0]->tail), Eigen::Vector3f(0.5f * I_v_P),
                      1e-5f);
    EXPECT_TRUE(sameColor(v[0]->color, palette(Theme::Light).velocity));

    // Label v_P (bold v, subscript P) anchored at the arrow's head.
    const Text* label = textSaying(list, "vP");
    ASSERT_NE(label, nullptr);
    ASSERT_EQ(label->spans.size(), 2u);
    EXPECT_TRUE(label->spans[0].bold);
    EXPECT_EQ(label->spans[1].script, Script::Subscript);
    EXPECT_EIGEN_NEAR(label->anchor, v[0]->head, 1e-6f);

    // The position vector r_OP from O to P, labelled at its middle.
    const auto r = arrowsOf(list, Quantity::Position);
    ASSERT_EQ(r.size(), 1u);
    EXPECT_EIGEN_NEAR(r[0]->tail, Eigen::Vector3f::Zero(), 1e-6f);
    EXPECT_EIGEN_NEAR(r[0]->head, I_r_OP, 1e-5f);
    const Text* r_label = textSaying(list, "rOP");
    ASSERT_NE(r_label, nullptr);
    EXPECT_EIGEN_NEAR(r_label->anchor, 0.5f * I_r_OP, 1e-5f);

    // Two triads (I and B), seen from +z: x red and y green as arrows, z (at the viewer) as the
    // "out of the page" circle with a dot. B's x axis points along the link.
    const Palette& pal = palette(Theme::Light);
    const auto axes = arrowsOf(list, Quantity::FrameAxis);
    ASSERT_EQ(axes.size(), 4u);
    for (std::size_t i = 0; i < axes.size(); ++i) {
      EXPECT_TRUE(sameColor(axes[i]->color, i % 2 == 0 ? pal.axis_x : pal.axis_y)) << i;
    }
    const Eigen::Vector3f B_x = (axes[2]->head - axes[2]->tail).normalized();
    EXPECT_EIGEN_NEAR(B_x, Eigen::Vector3f(float(std::cos(p)), float(std::sin(p)), 0), 1e-5);
    int z_rings = 0, p_dots = 0;
    for (const Marker& mk : list.markers) {
      z_rings += mk.shape == MarkerShape::Circle && sameColor(mk.color, pal.axis_z);
      p_dots += mk.shape == MarkerShape::Dot && sameColor(mk.color, pal.point) &&
                (mk.position - I_r_OP).norm() < 1e-5f;
    }
    EXPECT_EQ(z_rings, 2);
    EXPECT_EQ(p_dots, 1);

    // The red link body from O to P.
    ASSERT_EQ(list.meshes.size(), 1u);
    EXPECT_TRUE(sameColor(list.meshes[0].color, {1, 0, 0, 1}));
    EXPECT_EIGEN_NEAR(list.meshes[0].pose.translation(), 0.5f * I_r_OP, 1e-5);
  }
}

TEST(SceneView, LegendListsOnlyWhatIsDrawn) {
  const Scene scene = parseScene(kOneLink, "one_link_test.yaml");
  const DrawList all = SceneView(scene, options()).build(at(scene, 0.5));
  EXPECT_TRUE(legendSays(all, "velocity"));
  EXPECT_TRUE(legendSays(all, "position vector"));
  EXPECT_FALSE(legendSays(all, "acceleration"));
  EXPECT_FALSE(legendSays(all, "trajectory"));
  EXPECT_FALSE(legendSays(all, "instantaneous centre"));

  ViewOptions no_velocity = options();
  no_velocity.layers.velocity = false;
  const DrawList without = SceneView(scene, no_velocity).build(at(scene, 0.5));
  EXPECT_TRUE(arrowsOf(without, Quantity::Velocity).empty());
  EXPECT_EQ(textSaying(without, "vP"), nullptr);
  EXPECT_FALSE(legendSays(without, "velocity"));
  EXPECT_TRUE(legendSays(without, "position vector"));
}

TEST(SceneView, LayersAndThemes) {
  const Scene scene = parseScene(kOneLink, "one_link_test.yaml");
  ViewOptions o = options();
  o.layers.labels = false;
  const DrawList unlabelled = SceneView(scene, o).build(at(scene, 0.5));
  EXPECT_FALSE(unlabelled.texts.empty());  // the legend stays
  for (const Text& t : unlabelled.texts) EXPECT_TRUE(t.screen_space) << plain(t);

  o = options();
  o.layers.bodies = false;
  o.layers.frames = false;
  EXPECT_TRUE(SceneView(scene, o).build(at(scene, 0.5)).meshes.empty());
  EXPECT_TRUE(arrowsOf(SceneView(scene, o).build(at(scene, 0.5)), Quantity::FrameAxis).empty());

  o = options();
  o.theme = Theme::Dark;
  const DrawList dark = SceneView(scene, o).build(at(scene, 0.5));
  EXPECT_TRUE(sameColor(dark.background, palette(Theme::Dark).background));
  EXPECT_TRUE(
      sameColor(arrowsOf(dark, Quantity::Velocity)[0]->color, palette(Theme::Dark).velocity));
  EXPECT_FALSE(sameColor(palette(Theme::Dark).background, palette(Theme::Light).background));
}

// A tool frame E at P and a point E at its origin (as in spatial_arm): "E" is written once.
constexpr const char* kTool = R"(name: tool_test
time: {start: 0, end: 1, fps: 10}
frames:
  - name: B
    joint: {type: revolute, axis: z, coordinate: phi, motion: "0.3 + 0.8*t"}
  - name: tool
    label: "E"
    parent: B
    position: [1, 0, 0]
points:
  - {name: E, frame: tool, label: "E"}
  - {name: P, frame: B, position: [0.5, 0, 0]}
show:
  frames: [I, tool]
  points: [E, P]
)";

TEST(SceneView, PointAtAFrameOriginWithTheFramesNameIsLabelledOnce) {
  const Scene scene = parseScene(kTool, "tool_test.yaml");
  const DrawList list = SceneView(scene, options()).build(at(scene, 0.5));
  int e_labels = 0;
  for (const Text& t : list.texts) e_labels += !t.screen_space && plain(t) == "E";
  EXPECT_EQ(e_labels, 1);
  EXPECT_NE(textSaying(list, "P"), nullptr);  // other point labels stay
  int dots = 0;
  for (const Marker& mk : list.markers) dots += mk.shape == MarkerShape::Dot && mk.size_px > 5;
  EXPECT_EQ(dots, 2);  // both points are still marked
}

// build() is a function of its arguments: the same Data gives the same draw list, from any
// number of threads at once, and building does not change the Data.
TEST(SceneView, BuildIsAPureFunctionOfTheEvaluatedDataAndSafeFromThreads) {
  const Scene scene = parseScene(kOneLink, "one_link_test.yaml");
  const SceneView view(scene, options());
  const Data a = at(scene, 0.3), b = at(scene, 1.4);
  const DrawList ref_a = view.build(a), ref_b = view.build(b);
  const auto same = [](const DrawList& x, const DrawList& y) {
    if (x.arrows.size() != y.arrows.size() || x.texts.size() != y.texts.size()) return false;
    for (std::size_t i = 0; i < x.arrows.size(); ++i)
      if (x.arrows[i].tail != y.arrows[i].tail || x.arrows[i].head != y.arrows[i].head)
        return false;
    for (std::size_t i = 0; i < x.texts.size(); ++i)
      if (x.texts[i].anchor != y.texts[i].anchor || !(x.texts[i].names == y.texts[i].names))
        return false;
    return true;
  };
  EXPECT_FALSE(same(ref_a, ref_b)) << "two instants should differ";
  bool ok[2] = {true, true};
  std::thread t0([&] {
    for (int k = 0; k < 50; ++k) ok[0] = ok[0] && same(view.build(a), ref_a);
  });
  std::thread t1([&] {
    for (int k = 0; k < 50; ++k) ok[1] = ok[1] && same(view.build(b), ref_b);
  });
  t0.join();
  t1.join();
  EXPECT_TRUE(ok[0]);
  EXPECT_TRUE(ok[1]);
  EXPECT_TRUE(same(view.build(a), ref_a));
}

// CIE L*a*b* of an sRGB colour (D65), for colour differences as the eye sees them.
Eigen::Vector3d lab(const Color& c) {
  const auto linear = [](double v) {
    return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
  };
  const double r = linear(c.r), g = linear(c.g), b = linear(c.b);
  const double x = (0.4124 * r + 0.3576 * g + 0.1805 * b) / 0.95047;
  const double y = 0.2126 * r + 0.7152 * g + 0.0722 * b;
  const double z = (0.0193 * r + 0.1192 * g + 0.9505 * b) / 1.08883;
  const auto f = [](double t) { return t > 0.008856 ? std::cbrt(t) : 7.787 * t + 16.0 / 116.0; };
  return {116 * f(y) - 16, 500 * (f(x) - f(y)), 200 * (f(y) - f(z))};
}

// Every example's legend, in both themes: any two entries differ by a colour difference of at
// least 20 (CIE76 delta E; 2 is just noticeable). The red ICR and the red fixed centrode of
// four_bar and rolling_wheel once shared one colour.
TEST(SceneView, LegendEntriesOfEveryExampleHaveDistinctColours) {
  namespace fs = std::filesystem;
  int examples = 0;
  const std::vector<std::string> names = test_support::exampleNames();
  ASSERT_FALSE(names.empty());
  for (const std::string& name : names) {
    const Scene scene = loadSceneFile(
        (fs::path(KINVIZ_SOURCE_DIR) / "assets" / "scenes" / (name + ".yaml")).string());
    for (const Theme theme : {Theme::Light, Theme::Dark}) {
      ViewOptions o = options();
      o.theme = theme;
      const SceneView view(scene, o);
      const DrawList list = view.buildFigure(at(scene, scene.model.start_time));
      std::vector<const Text*> legend;
      for (const Text& t : list.texts)
        if (t.screen_space) legend.push_back(&t);
      ++examples;
      for (std::size_t i = 0; i < legend.size(); ++i) {
        for (std::size_t j = i + 1; j < legend.size(); ++j) {
          const double d = (lab(legend[i]->color) - lab(legend[j]->color)).norm();
          EXPECT_GE(d, 20.0) << name << ": '" << plain(*legend[i]) << "' and '" << plain(*legend[j])
                             << "'";
        }
      }
    }
  }
  EXPECT_EQ(examples, 2 * int(names.size()));
}

// The ICR construction of the rolling wheel: one dashed line per velocity point, through the
// point and the ICR (the contact point), reaching past both.
TEST(SceneView, IcrConstructionLinesRunThroughThePointsToTheCentreAndPast) {
  const Scene scene =
      loadSceneFile(std::string(KINVIZ_SOURCE_DIR) + "/assets/scenes/rolling_wheel.yaml");
  const SceneView view(scene, options());
  const DrawList list = view.buildFigure(at(scene, 0.8));
  const auto icr = std::find_if(list.markers.begin(), list.markers.end(),
                                [](const Marker& m) { return m.shape == MarkerShape::Icr; });
  ASSERT_NE(icr, list.markers.end());
  const Eigen::Vector2f c = icr->position.head<2>();
  int lines = 0;
  for (const Polyline& l : list.polylines) {
    if (!l.dashed || l.points.size() != 2 || l.on_top) continue;
    const Eigen::Vector2f a = l.points[0].head<2>(), b = l.points[1].head<2>();
    const Eigen::Vector2f u = (b - a).normalized();
    // The centre lies on the line, inside it, not at its end.
    const Eigen::Vector2f ca = c - a;
    EXPECT_NEAR(ca.x() * u.y() - ca.y() * u.x(), 0.0f, 1e-4f);
    EXPECT_GT(ca.dot(u), 10.0f * view.camera().worldPerPixel(view.camera().target, 400));
    EXPECT_GE(l.width_px, 1.8f);
    EXPECT_GE(l.color.a, 0.85f);
    ++lines;
  }
  // M and T are on the wheel; R is the contact point itself (its line has no direction).
  EXPECT_GE(lines, 2);
}

// A point at rest (here: moving a ten-millionth of a pixel per second) draws neither a velocity
// arrow nor a "v" label without one; the moving point keeps both.
TEST(SceneView, APointAtRestHasNoVelocityLabel) {
  std::string yaml = kOneLink;
  const std::string motion = "motion: \"0.3 + 0.8*t\"";
  yaml.replace(yaml.find(motion), motion.size(), "motion: \"0.3 + 1e-7*t\"");
  const Scene still = parseScene(yaml, "at_rest.yaml");
  const DrawList list = SceneView(still, options()).build(at(still, 0.5));
  EXPECT_TRUE(arrowsOf(list, Quantity::Velocity).empty());
  for (const Text& t : list.texts) EXPECT_NE(plain(t), "vP") << "orphan label";

  const Scene moving = parseScene(kOneLink, "moving.yaml");
  const DrawList m = SceneView(moving, options()).build(at(moving, 0.5));
  EXPECT_EQ(arrowsOf(m, Quantity::Velocity).size(), 1u);
  EXPECT_NE(textSaying(m, "vP"), nullptr);
}

}  // namespace
}  // namespace kinviz::render
