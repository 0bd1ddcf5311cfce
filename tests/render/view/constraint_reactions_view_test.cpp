// Draw-list tests of the loop reactions, without GL: two opposite arrows at the closing joint of
// four_bar_dynamics, |F| * force_scale long along the KKT reaction and labelled F_43 and F_34;
// only the named body's with a list; the show errors.
#include "render/view/constraint_reactions_view.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "kinematics/dynamics/loop_inverse_dynamics.hpp"
#include "kinematics/multibody/evaluate.hpp"
#include "render/text/label_markup.hpp"
#include "render/view/dynamics_view.hpp"
#include "render/view/scene_view.hpp"

namespace kinviz::render {
namespace {

// four_bar_dynamics without its trace (which would simulate the whole run).
std::string fourBarText() {
  std::ifstream in(std::string(KINVIZ_SOURCE_DIR) + "/assets/scenes/four_bar_dynamics.yaml");
  std::stringstream s;
  s << in.rdbuf();
  std::string text = s.str();
  const std::string trace = "traces: [K]";
  text.replace(text.find(trace), trace.size(), "traces: []");
  return text;
}

std::string with(std::string text, const std::string& what, const std::string& by) {
  const std::size_t at = text.find(what);
  EXPECT_NE(at, std::string::npos) << what;
  if (at != std::string::npos) text.replace(at, what.size(), by);
  return text;
}

ViewOptions options() {
  ViewOptions o;
  o.width = 640;
  o.height = 400;
  return o;
}

bool sameColor(const Color& a, const Color& b) {
  return a.r == b.r && a.g == b.g && a.b == b.b;
}

struct Drawn {
  Eigen::Vector3f tail, head;
  std::string label;
};

std::vector<Drawn> reactions(const DrawList& list) {
  const Color c = dynamicsColors(false).reaction;
  std::vector<Drawn> out;
  for (std::size_t i = 0; i < list.arrows.size(); ++i) {
    if (!sameColor(list.arrows[i].color, c)) continue;
    Drawn d{list.arrows[i].tail, list.arrows[i].head, ""};
    for (const Text& t : list.texts)
      if (t.names.kind == ItemKind::Arrow && t.names.index == int(i)) d.label = plainText(t.spans);
    out.push_back(d);
  }
  return out;
}

TEST(ConstraintReactionsView, BothSidesAtTheClosingJointAlongTheReaction) {
  const Scene s = parseScene(fourBarText(), "four_bar_dynamics.yaml");
  ASSERT_TRUE(s.show.dynamics.constraint_reactions);
  Data data(s.model);
  evaluate(s.model, data, 1.3);
  DynamicsData dd(s.model);
  const LoopInverseDynamics r = loopInverseDynamics(s.model, data, dd);
  const SceneView view(s, options());
  const std::vector<Drawn> drawn = reactions(view.build(data));
  ASSERT_EQ(drawn.size(), 2u);
  const double scale = s.show.dynamics.force_scale;
  for (const Drawn& d : drawn) {
    // At C (lifted towards the viewer only), the end of the coupler and of the rocker.
    EXPECT_NEAR(d.tail.x(), r.I_r_a[0].x(), 1e-5);
    EXPECT_NEAR(d.tail.y(), r.I_r_a[0].y(), 1e-5);
    const Eigen::Vector3d F = d.label == "F_43" ? r.I_F_a[0] : Eigen::Vector3d(-r.I_F_a[0]);
    EXPECT_TRUE(d.label == "F_43" || d.label == "F_34") << d.label;
    EXPECT_NEAR(d.head.x() - d.tail.x(), F.x() * scale, 1e-5);
    EXPECT_NEAR(d.head.y() - d.tail.y(), F.y() * scale, 1e-5);
    EXPECT_NEAR(d.head.z(), d.tail.z(), 1e-6);
  }
  EXPECT_NE(drawn[0].label, drawn[1].label);
  EXPECT_GT(r.I_F_a[0].norm(), 1.0);  // a real force, not a zero arrow
  // The legend names them.
  std::vector<std::pair<std::string, Color>> entries;
  addDynamicsLegend(view.build(data), false, entries);
  bool named = false;
  for (const auto& e : entries) named = named || e.first == "constraint reaction F";
  EXPECT_TRUE(named);
}

// The arrows are the evaluation's reactions (Data::dynamics, equal to the KKT solve's to the
// last bit): a changed reaction moves them, a singular or missing one draws none.
TEST(ConstraintReactionsView, DrawsTheReactionsOfTheEvaluation) {
  const Scene s = parseScene(fourBarText(), "four_bar_dynamics.yaml");
  ASSERT_TRUE(s.model.evaluate_dynamics);
  Data data(s.model);
  evaluate(s.model, data, 0.7);
  ASSERT_TRUE(data.dynamics.evaluated);
  ASSERT_EQ(data.dynamics.reactions.size(), 1u);
  DynamicsData dd(s.model);
  const LoopInverseDynamics r = loopInverseDynamics(s.model, data, dd);
  EXPECT_EQ(data.dynamics.reactions[0].I_F_a, r.I_F_a[0]);
  EXPECT_EQ(data.dynamics.reactions[0].I_r_a, r.I_r_a[0]);
  const SceneView view(s, options());
  const double scale = s.show.dynamics.force_scale;
  const Eigen::Vector3d F(30.0, -20.0, 0.0);
  data.dynamics.reactions[0].I_F_a = F;
  const std::vector<Drawn> drawn = reactions(view.build(data));
  ASSERT_EQ(drawn.size(), 2u);
  for (const Drawn& d : drawn) {
    const Eigen::Vector3d f = d.label == "F_43" ? F : Eigen::Vector3d(-F);
    EXPECT_NEAR(d.head.x() - d.tail.x(), f.x() * scale, 1e-5);
    EXPECT_NEAR(d.head.y() - d.tail.y(), f.y() * scale, 1e-5);
  }
  data.dynamics.singular = true;
  EXPECT_TRUE(reactions(view.build(data)).empty());
  data.dynamics.singular = false;
  data.dynamics.evaluated = false;
  EXPECT_TRUE(reactions(view.build(data)).empty());
}

TEST(ConstraintReactionsView, OnlyTheNamedBodysForce) {
  const Scene s = parseScene(
      with(fourBarText(), "constraint_reactions: true", "constraint_reactions: [rocker]"),
      "four_bar_dynamics.yaml");
  Data data(s.model);
  evaluate(s.model, data, 0.4);
  const std::vector<Drawn> drawn = reactions(SceneView(s, options()).build(data));
  ASSERT_EQ(drawn.size(), 1u);
  EXPECT_EQ(drawn[0].label, "F_34");
  const Scene off =
      parseScene(with(fourBarText(), "constraint_reactions: true", "constraint_reactions: false"),
                 "four_bar_dynamics.yaml");
  EXPECT_TRUE(reactions(SceneView(off, options()).build(data)).empty());
}

TEST(ConstraintReactionsView, ShowErrors) {
  const auto message = [](const std::string& text) {
    try {
      parseScene(text, "f.yaml");
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(
      message(with(fourBarText(), "constraint_reactions: true", "constraint_reactions: [crank]"))
          .find("'crank' is not a frame a loop closes on"),
      std::string::npos);
  EXPECT_NE(message(with(fourBarText(), "constraint_reactions: true", "constraint_reactions: 3"))
                .find("must be true, false or a list"),
            std::string::npos);
  const std::string no_loops = R"(
frames:
  - {name: B, joint: {type: revolute, axis: z, coordinate: q, motion: "t"}, inertia: {mass: 1}}
show: {constraint_reactions: true}
)";
  EXPECT_NE(message(no_loops).find("f.yaml:4:30: show constraint_reactions needs loops"),
            std::string::npos)
      << message(no_loops);
}

}  // namespace
}  // namespace kinviz::render
