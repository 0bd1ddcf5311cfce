// Label markup that does not close (a group "{" or upright "quoted" text) is a scene error at
// its character, wherever a scene file holds markup: frame, point and vector labels,
// annotation labels and texts, panel titles, captions and arrows.
#include "kinematics/scene/figure/label_syntax.hpp"

#include <gtest/gtest.h>

#include <string>

#include "kinematics/scene/scene.hpp"
#include "kinematics/scene/scene_builder.hpp"
#include "kinematics/scene/scene_yaml.hpp"

namespace kinviz {
namespace {

TEST(LabelSyntax, ClosedMarkupPasses) {
  for (const char* ok : {"", "B''", "_{B'} r_OP", "v_{Q/P}", "l = 0.75 \"m\"", "F_\"max\"",
                         "F_{\"s\",1}", "a = 9.81 \"m/s^{2}\"", "{ and } alone", "x^2", "\"a_{b\""})
    EXPECT_FALSE(labelSyntaxError(ok)) << ok;
}

TEST(LabelSyntax, UnclosedGroupsAndQuotesNameTheirOpening) {
  const auto group = labelSyntaxError("omega_{B'");
  ASSERT_TRUE(group);
  EXPECT_EQ(group->offset, 6u);
  EXPECT_NE(group->message.find("expected '}'"), std::string::npos) << group->message;
  const auto quote = labelSyntaxError("l = 0.75 \"m");
  ASSERT_TRUE(quote);
  EXPECT_EQ(quote->offset, 9u);
  EXPECT_NE(quote->message.find("expected a closing '\"'"), std::string::npos) << quote->message;
  // Inside a group or quoted text, what opens there closes there too.
  EXPECT_EQ(labelSyntaxError("F_{\"max}\"")->offset, 3u);
  EXPECT_EQ(labelSyntaxError("a = 1 \"m/s^{2\"")->offset, 11u);
  EXPECT_EQ(labelSyntaxError("x^{2")->offset, 2u);
}

// A scene whose every kind of markup is good; each test breaks one.
const std::string kScene = R"yaml(name: labels
frames:
  - {name: F1, label: "F_{1}", joint: {type: revolute, axis: z, coordinate: q, motion: "t"}}
points:
  - {name: P, frame: F1, position: [1, 0, 0], label: 'P_"tip"'}
annotations:
  - {type: text, at: P, text: l = 0.75 "m"}
  - {type: caption, text: 'caption θ "ok"'}
panels:
  list:
    - {time: 0, frames: [F1], caption: "x_{a}"}
    - {time: 0.5, frames: [F1], arrow: "R_z(q)"}
)yaml";

// Loads kScene with `good` replaced by `bad`, expecting the error at line:column.
void expectError(const std::string& good, const std::string& bad, int line, int column,
                 const std::string& part) {
  std::string scene = kScene;
  const std::size_t at = scene.find(good);
  ASSERT_NE(at, std::string::npos) << good;
  scene.replace(at, good.size(), bad);
  try {
    buildScene(readSceneYaml(scene, "labels.yaml"));
    ADD_FAILURE() << "no SceneError for\n" << scene;
  } catch (const SceneError& e) {
    EXPECT_EQ(e.file(), "labels.yaml");
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.column(), column) << e.what();
    EXPECT_NE(e.message().find(part), std::string::npos) << "'" << part << "' not in " << e.what();
  }
}

TEST(LabelSyntax, GoodMarkupLoads) {
  EXPECT_NO_THROW(buildScene(readSceneYaml(kScene, "labels.yaml")));
}

TEST(LabelSyntax, BadMarkupInASceneIsAnErrorAtItsCharacter) {
  // At the '{' or '"' that does not close: the scalar's column, one more inside quotes, plus
  // the characters before it (θ is one column).
  expectError("\"F_{1}\"", "\"F_{1\"", 3, 26,
              "frame label 'F_{1': '{' opens a group that is not closed, expected '}'");
  expectError("'P_\"tip\"'", "'P_\"tip'", 5, 57,
              "point label 'P_\"tip': '\"' opens upright text that is not closed");
  expectError("0.75 \"m\"}", "0.75 \"m}", 7, 40, "text 'l = 0.75 \"m'");
  expectError("\"ok\"'", "\"ok'", 8, 38, "annotation text 'caption θ \"ok': '\"' opens upright");
  expectError("\"x_{a}\"", "\"x_{a\"", 11, 43, "panel caption 'x_{a'");
  expectError("R_z(q)", "R_{z(q)", 12, 43, "panel arrow 'R_{z(q)'");
}

}  // namespace
}  // namespace kinviz
