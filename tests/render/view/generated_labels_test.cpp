// Draw-list tests of the generated labels (arrow_view, icr_view, dynamics_view): their
// subscripts come from the names the scene gives, and `labels:` of the scene file replaces or
// removes them. Scenes are real YAML.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "kinematics/multibody/evaluate.hpp"
#include "kinematics/scene/figure/quantity_names.hpp"
#include "render/text/label_markup.hpp"
#include "render/view/scene_view.hpp"

namespace kinviz::render {
namespace {

// A crank "link3" about z carrying the points P_1 and Q, a slider "2" on the ground.
constexpr const char* kCrank = R"(
parameters: {l: 1.0}
frames:
  - name: link3
    joint: {type: revolute, axis: z, coordinate: theta3, motion: "0.4 + 0.7*t"}
    inertia: {mass: 1, com: [0.5, 0, 0], tensor: [0, 0.1, 0.1]}
  - name: "2"
    joint: {type: prismatic, axis: x, coordinate: s, motion: "0.2*t^2"}
    position: [0, -1, 0]
    inertia: {mass: 1, com: [0, 0, 0]}
points:
  - {name: P_1, frame: link3, position: [l, 0, 0]}
  - {name: Q, frame: link3, position: [0.5, 0.3, 0]}
show:
  velocity: [P_1]
  acceleration: [P_1]
  angular_velocity: [link3]
  velocity_sum: [{point: Q, base: P_1, frame: link3}]
  icr: [link3]
  torques: [theta3, s]
  scale: {velocity: 0.3, acceleration: 0.3}
)";

ViewOptions options() {
  ViewOptions o;
  o.width = 640;
  o.height = 400;
  return o;
}

std::vector<std::string> texts(const Scene& scene, double t) {
  Data data(scene.model);
  evaluate(scene.model, data, t);
  const DrawList list = SceneView(scene, options()).build(data);
  std::vector<std::string> out;
  for (const Text& text : list.texts) out.push_back(plainText(text.spans));
  return out;
}

bool has(const std::vector<std::string>& texts, const std::string& what) {
  for (const std::string& t : texts)
    if (t == what) return true;
  return false;
}

const Text* find(const DrawList& list, const std::string& what) {
  for (const Text& t : list.texts)
    if (plainText(t.spans) == what) return &t;
  return nullptr;
}

TEST(GeneratedLabels, SubscriptsComeFromTheNamesAsATextbookSetsThem) {
  const Scene scene = parseScene(kCrank, "crank.yaml");
  const std::vector<std::string> t = texts(scene, 0.5);
  // v and a of P_1: P in the subscript, its 1 a subscript of P.
  EXPECT_TRUE(has(t, "v_P_1"));
  EXPECT_TRUE(has(t, "a_P_1"));
  EXPECT_FALSE(has(t, "v_P1"));
  // The frame "link3" is body 3: omega_I3 for its angular velocity, omega_3 x r_P1Q for the
  // relative part of the velocity sum at Q, I_13 for its ICR (ground 1).
  EXPECT_TRUE(has(t, "\u03c9_I3"));
  EXPECT_TRUE(has(t, "\u03c9_3 \u00d7 r_P_1Q"));
  EXPECT_TRUE(has(t, "I_13"));
  EXPECT_FALSE(has(t, "ICR"));
  // Joint forces as jointForceMarkup names them: theta3 -> tau_3, s (no index) -> tau_s.
  EXPECT_TRUE(has(t, "\u03c4_3"));
  EXPECT_TRUE(has(t, "\u03c4_s"));
}

TEST(GeneratedLabels, TheIndexOfANameIsSmallerAndLowerThanItsStem) {
  const Scene scene = parseScene(kCrank, "crank.yaml");
  Data data(scene.model);
  evaluate(scene.model, data, 0.5);
  const DrawList list = SceneView(scene, options()).build(data);
  const Text* v = find(list, "v_P_1");
  ASSERT_NE(v, nullptr);
  ASSERT_EQ(v->spans.size(), 3u);
  EXPECT_TRUE(v->spans[0].bold);
  EXPECT_EQ(v->spans[1].script, Script::Subscript);
  EXPECT_TRUE(v->spans[1].italic);  // P italic
  EXPECT_EQ(v->spans[2].script, Script::Subsubscript);
  EXPECT_FALSE(v->spans[2].italic);  // 1 upright
}

TEST(GeneratedLabels, ThePointNamesP1AndP_1AreTheSameSubscript) {
  std::string yaml = kCrank;
  for (std::size_t at = yaml.find("P_1"); at != std::string::npos; at = yaml.find("P_1"))
    yaml.replace(at, 3, "P1");
  const Scene scene = parseScene(yaml, "crank.yaml");
  const std::vector<std::string> t = texts(scene, 0.5);
  EXPECT_TRUE(has(t, "v_P_1"));
  EXPECT_TRUE(has(t, "\u03c9_3 \u00d7 r_P_1Q"));
}

TEST(GeneratedLabels, TheSceneReplacesOrRemovesEachGeneratedLabel) {
  const std::string yaml = std::string(kCrank) + R"(labels:
  velocity.P_1: "v_1"
  acceleration.P_1: false
  angular_velocity.link3: "omega_3"
  icr.link3: "ICR"
  velocity_sum.Q.base: "v_A"
  velocity_sum.Q.relative: false
  torque.theta3: "M_3"
  torque.s: false
)";
  const Scene scene = parseScene(yaml, "crank.yaml");
  const std::vector<std::string> t = texts(scene, 0.5);
  EXPECT_TRUE(has(t, "v_1"));
  EXPECT_FALSE(has(t, "v_P_1"));
  EXPECT_FALSE(has(t, "a_P_1"));
  EXPECT_TRUE(has(t, "\u03c9_3"));
  EXPECT_FALSE(has(t, "\u03c9_I3"));
  EXPECT_TRUE(has(t, "ICR"));
  EXPECT_FALSE(has(t, "I_13"));
  EXPECT_TRUE(has(t, "v_A"));
  EXPECT_FALSE(has(t, "\u03c9_3 \u00d7 r_P_1Q"));
  EXPECT_TRUE(has(t, "M_3"));
  EXPECT_FALSE(has(t, "\u03c4_3"));
  EXPECT_FALSE(has(t, "\u03c4_s"));
}

TEST(GeneratedLabels, ALabelKeyThatNamesNoDrawnItemIsAnErrorAtTheKey) {
  const std::string yaml = std::string(kCrank) + "labels:\n  velocity.P1: \"v_1\"\n";
  try {
    parseScene(yaml, "crank.yaml");
    FAIL() << "no error";
  } catch (const SceneError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("crank.yaml:23:3:"), std::string::npos) << what;
    EXPECT_NE(what.find("did you mean 'velocity.P_1'?"), std::string::npos) << what;
  }
}

TEST(GeneratedLabels, JointForceNamesTakeTheCoordinatesIndexUnlessADrawnOneShares) {
  const Scene scene = parseScene(kCrank, "crank.yaml");
  const std::vector<int>& drawn = scene.show.dynamics.torques;
  EXPECT_EQ(jointForceMarkup(scene.model, drawn, 0), "tau_{3}");
  EXPECT_EQ(jointForceMarkup(scene.model, drawn, 1), "tau_{s}");
  EXPECT_EQ(jointForceText(scene.model, drawn, 0), "tau_3");
  std::string yaml = kCrank;
  yaml.replace(yaml.find("coordinate: s,"), 14, "coordinate: s3,");
  yaml.replace(yaml.find("theta3, s]"), 10, "theta3, s3]");
  const Scene shared = parseScene(yaml, "crank.yaml");
  EXPECT_EQ(jointForceMarkup(shared.model, shared.show.dynamics.torques, 0), "tau_{theta3}");
  EXPECT_EQ(jointForceMarkup(shared.model, shared.show.dynamics.torques, 1), "tau_{s3}");
  // Only theta3 drawn: it keeps tau_3; s3, plotted, is named in full.
  EXPECT_EQ(jointForceMarkup(shared.model, {0}, 0), "tau_{3}");
  EXPECT_EQ(jointForceMarkup(shared.model, {0}, 1), "tau_{s3}");
}

}  // namespace
}  // namespace kinviz::render
