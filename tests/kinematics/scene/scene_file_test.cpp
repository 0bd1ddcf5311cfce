// Scene files: every kind of bad input gives "file:line:col: message" pointing at the offending
// text; --set overrides.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "kinematics/multibody/evaluate.hpp"
#include "kinematics/scene/scene.hpp"
#include "tests/eigen_near.hpp"

namespace kinviz {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Parses yaml (named test.yaml) and expects a SceneError at line:column whose message contains
// every one of `parts`; what() must be exactly "test.yaml:LINE:COL: message".
void expectError(const std::string& yaml, int line, int column,
                 const std::vector<std::string>& parts, const std::vector<Override>& overrides = {},
                 const std::string& file = "test.yaml") {
  try {
    parseScene(yaml, "test.yaml", overrides);
    ADD_FAILURE() << "no SceneError for\n" << yaml;
  } catch (const SceneError& e) {
    EXPECT_EQ(e.file(), file);
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.column(), column) << e.what();
    EXPECT_EQ(std::string(e.what()), file + ":" + std::to_string(line) + ":" +
                                         std::to_string(column) + ": " + e.message());
    for (const std::string& p : parts)
      EXPECT_NE(e.message().find(p), std::string::npos) << "'" << p << "' not in: " << e.what();
  }
}

TEST(SceneFile, YamlSyntaxError) {
  // The flow sequence opened on line 2 is never closed; the parser stops at line 3, column 12
  // where a mapping value appears inside it.
  expectError(
      "name: x\n"
      "title: [a, b\n"
      "description: y\n",
      3, 12, {"YAML syntax error"});
}

TEST(SceneFile, UnknownKeyWithSuggestion) {
  expectError(
      "name: x\n"
      "frames:\n"
      "  - name: upper_arm\n"
      "    joinr: {type: revolute}\n",
      4, 5, {"unknown key 'joinr' in frame", "did you mean 'joint'", "expected one of"});
  // A transposition, the commonest typo, gets its suggestion too.
  expectError(
      "name: x\n"
      "frames:\n"
      "  - name: upper_arm\n"
      "    joitn: {type: revolute}\n",
      4, 5, {"unknown key 'joitn' in frame", "did you mean 'joint'"});
  expectError(
      "name: x\n"
      "paramters: {a: 1}\n",
      2, 1, {"unknown key 'paramters'", "did you mean 'parameters'"});
}

TEST(SceneFile, WrongType) {
  expectError(
      "name: x\n"
      "parameters:\n"
      "  a1: [1, 2]\n",
      3, 7, {"parameter 'a1' must be a number or an expression"});
  expectError(
      "name: x\n"
      "show: {labels: maybe}\n",
      2, 16, {"show labels must be true or false (got 'maybe')"});
  expectError(
      "name: x\n"
      "frames: 5\n",
      2, 9, {"frames must be a list"});
  expectError(
      "name: x\n"
      "points:\n"
      "  - {name: P, position: [1, 2, 3, 4]}\n",
      3, 25, {"point 'P' position must be a list of 3 numbers"});
}

TEST(SceneFile, UnknownFrameReferenceWithSuggestion) {
  expectError(
      "name: x\n"
      "frames:\n"
      "  - name: upper_arm\n"
      "  - name: fore_arm\n"
      "    parent: uper_arm\n",
      5, 13,
      {"frame 'fore_arm' has parent 'uper_arm', which is not a frame", "did you mean 'upper_arm'"});
  expectError(
      "name: x\n"
      "frames:\n"
      "  - name: upper_arm\n"
      "points:\n"
      "  - {name: P, frame: upper_am}\n",
      5, 22, {"point frame 'upper_am' is not a frame", "did you mean 'upper_arm'"});
  expectError(
      "name: x\n"
      "frames:\n"
      "  - name: A\n"
      "    joint: {type: revolut}\n",
      4, 19, {"unknown joint type 'revolut'", "did you mean 'revolute'"});
}

TEST(SceneFile, ParentCycle) {
  expectError(
      "name: x\n"
      "frames:\n"
      "  - name: A\n"
      "    parent: B\n"
      "  - name: B\n"
      "    parent: A\n"
      "  - name: C\n",
      4, 13, {"frames 'A', 'B' form a cycle of parents"});
}

TEST(SceneFile, DuplicateNames) {
  expectError(
      "name: x\n"
      "frames:\n"
      "  - name: A\n"
      "  - name: A\n",
      4, 11, {"duplicate frame name 'A'"});
  expectError(
      "name: x\n"
      "points:\n"
      "  - {name: P}\n"
      "  - {name: P, position: [1, 0, 0]}\n",
      4, 12, {"duplicate point name 'P'"});
  expectError(
      "name: x\n"
      "frames:\n"
      "  - name: A\n"
      "    joint: {type: revolute, coordinate: q}\n"
      "  - name: B\n"
      "    joint: {type: revolute, coordinate: q}\n",
      6, 12, {"duplicate coordinate name 'q'"});
}

TEST(SceneFile, ExpressionErrorsPointInsideTheExpression) {
  // Double-quoted: the quote is column 37, '0' column 38, 'sinn' column 42.
  expectError(
      "name: x\n"
      "frames:\n"
      "  - name: A\n"
      "    joint: {type: revolute, motion: \"0.5*sinn(t)\"}\n",
      4, 42, {"in joint of frame 'A' motion '0.5*sinn(t)'", "sinn"});
  // Plain block scalar: '0' is column 15, 'bb' column 28.
  expectError(
      "name: x\n"
      "parameters: {b: 2}\n"
      "frames:\n"
      "  - name: A\n"
      "    joint:\n"
      "      type: revolute\n"
      "      motion: 0.5*sin(t) + bb\n",
      7, 28, {"'bb'", "did you mean 'b'"});
  // Single-quoted: the quote is column 6, '2' column 7, the stray ')' column 14.
  expectError(
      "name: x\n"
      "parameters:\n"
      "  k: '2*(3 + )'\n",
      3, 14, {"parameter 'k'"});
  // With a degree unit: the column points at 'pii'.
  expectError(
      "name: x\n"
      "frames:\n"
      "  - name: A\n"
      "    rotation: {axis: z, angle: \"3*pii deg\"}\n",
      4, 35, {"pii", "did you mean 'pi'"});
}

TEST(SceneFile, DegreesAreAUnitNotASuffixOfTheText) {
  const Scene s = parseScene(
      "name: x\n"
      "parameters: {adeg: 0.5}\n"
      "frames:\n"
      "  - name: A\n"
      "    rotation: {axis: z, angle: 30*deg}\n"
      "    joint: {type: revolute, coordinate: qa, motion: adeg}\n"
      "  - name: B\n"
      "    rotation: {axis: z, angle: 30 deg}\n",
      "test.yaml");
  const Model& m = s.model;
  Data d(m);
  evaluate(m, d, 0.0);
  EXPECT_EQ(d.q[std::size_t(m.coordinateIndex("qa"))].v, 0.5);  // 0.5 rad, not 0.5 deg
  const Eigen::Matrix3d Rz30 = Eigen::AngleAxisd(kPi / 6, Eigen::Vector3d::UnitZ()).matrix();
  EXPECT_EIGEN_NEAR(frameState(m, d, m.frameIndex("A")).R_IN,
                    Eigen::AngleAxisd(kPi / 6 + 0.5, Eigen::Vector3d::UnitZ()).matrix(), 1e-15);
  EXPECT_EIGEN_NEAR(frameState(m, d, m.frameIndex("B")).R_IN, Rz30, 1e-15);
  expectError(
      "name: x\n"
      "parameters:\n"
      "  deg: 2\n",
      3, 3, {"parameter name 'deg' is reserved"});
}

TEST(SceneFile, NonFiniteValues) {
  // Constant sub-expressions are folded when parsing: the column is that of the operation.
  expectError(
      "name: x\n"
      "parameters:\n"
      "  k: 1/0\n",
      3, 7, {"in parameter 'k' '1/0': division by zero"});
  expectError(
      "name: x\n"
      "parameters:\n"
      "  k: 2*exp(1000)\n",
      3, 8, {"parameter 'k'", "exp gives a non-finite value"});
  expectError(
      "name: x\n"
      "parameters:\n"
      "  k: .inf\n",
      3, 6, {"parameter 'k' '.inf'", "(YAML's not-a-number or infinity) is not a finite number"});
  expectError(
      "name: x\n"
      "parameters:\n"
      "  k: .nan\n",
      3, 6, {"parameter 'k' '.nan'", "(YAML's not-a-number or infinity) is not a finite number"});
  expectError(
      "name: x\n"
      "time: {start: 0, end: 2}\n"
      "frames:\n"
      "  - name: A\n"
      "    joint: {type: revolute, coordinate: q, motion: \"1/(t - 1)\"}\n",
      5, 52, {"motion of 'q' is not finite at t = 1"});
  expectError(
      "name: x\n"
      "points:\n"
      "  - {name: P, position: [1, log(0), 0]}\n",
      3, 29, {"log of 0 is -infinity"});
}

// A four-bar whose loop starts on line 13, column 3; GROUND and THETA4 are replaced.
std::string linkage(const std::string& ground, const std::string& theta4_motion) {
  std::string yaml = R"(name: x
frames:
  - name: crank
    joint: {type: revolute, axis: z, coordinate: theta2, motion: "0.3 + t"}
  - name: coupler
    parent: crank
    position: [0.6, 0, 0]
    joint: {type: revolute, axis: z, coordinate: theta3, motion: {solve: 1.0}}
  - name: rocker
    position: [GROUND, 0, 0]
    joint: {type: revolute, axis: z, coordinate: theta4, motion: THETA4}
loops:
  - name: closing_loop
    a: {frame: coupler, position: [0.5, 0, 0]}
    b: {frame: rocker, position: [0.5, 0, 0]}
)";
  yaml.replace(yaml.find("GROUND"), 6, ground);
  yaml.replace(yaml.find("THETA4"), 6, theta4_motion);
  return yaml;
}

TEST(SceneFile, LoopThatCannotClose) {
  // Closes with ground 1.0 at the start; with ground 3.0 the links (0.6 + 0.5 + 0.5) are too
  // short.
  EXPECT_NO_THROW(parseScene(linkage("1.0", "{solve: 2.0}"), "test.yaml"));
  expectError(linkage("3.0", "{solve: 2.0}"), 13, 3,
              {"loop 'closing_loop' at t = 0 s", "cannot close"});
  // When --set made it so, the message says which overrides were in force.
  std::string scene = linkage("ground", "{solve: 2.0}");
  scene.insert(0, "parameters: {ground: 1.0}\n");
  EXPECT_NO_THROW(parseScene(scene, "test.yaml"));
  expectError(scene, 14, 3, {"cannot close", "(with --set ground=3)"}, {{"ground", "3"}});
}

TEST(SceneFile, LoopEquationsMustEqualSolvedUnknowns) {
  expectError(linkage("1.0", "\"2.0\""), 13, 3,
              {"the loops give 2 equations but 1 coordinates are marked {solve: ...}"});
}

const char* kOneLink =
    "name: one_link\n"
    "parameters: {a1: 1.0, w: 0.8}\n"
    "frames:\n"
    "  - name: F1\n"
    "    joint: {type: revolute, axis: z, coordinate: theta1, motion: \"pi/8 + w*t\"}\n"
    "points:\n"
    "  - {name: P, frame: F1, position: [a1, 0, 0]}\n";

TEST(SceneFile, OverrideParameterAndCoordinateMotion) {
  const Scene base = parseScene(kOneLink, "one_link.yaml");
  const Scene s = parseScene(kOneLink, "one_link.yaml", {{"a1", "2*1.5"}, {"theta1", "0.3*t^2"}});
  EXPECT_EQ(base.parameters.at("a1"), 1.0);
  EXPECT_EQ(s.parameters.at("a1"), 3.0);
  const int P = s.model.pointIndex("P");
  EXPECT_EIGEN_NEAR(s.model.points[std::size_t(P)].position, Eigen::Vector3d(3, 0, 0), 0.0);
  Data d(s.model), db(base.model);
  evaluate(s.model, d, 2.0);
  evaluate(base.model, db, 2.0);
  const Jet q = d.q[std::size_t(s.model.coordinateIndex("theta1"))];
  EXPECT_DOUBLE_EQ(q.v, 1.2);
  EXPECT_DOUBLE_EQ(q.d, 1.2);
  EXPECT_DOUBLE_EQ(q.dd, 0.6);
  EXPECT_EIGEN_NEAR(pointState(s.model, d, P).I_r_OP,
                    Eigen::Vector3d(3 * std::cos(1.2), 3 * std::sin(1.2), 0), 1e-12);
  EXPECT_NEAR(db.q[0].v, kPi / 8 + 1.6, 1e-15);
  // A parameter override feeds the expressions that use it.
  const Scene fast = parseScene(kOneLink, "one_link.yaml", {{"w", "2"}});
  Data df(fast.model);
  evaluate(fast.model, df, 1.0);
  EXPECT_NEAR(df.q[0].d, 2.0, 1e-15);
  // A constant override makes the coordinate constant.
  const Scene still = parseScene(kOneLink, "one_link.yaml", {{"theta1", "0.25"}});
  EXPECT_EQ(still.model.coordinates[0].kind, MotionKind::Constant);
  EXPECT_EQ(still.model.coordinates[0].value, 0.25);
}

TEST(SceneFile, BadOverrides) {
  expectError(kOneLink, 1, 1,
              {"'a11' is neither a parameter nor a coordinate of the scene", "did you mean 'a1'"},
              {{"a11", "2"}}, "--set");
  // The column points into the --set argument NAME=VALUE: 't' of 'tt' in "theta1=0.3*tt" is
  // the 12th character; an error about the whole value points at its first character.
  expectError(kOneLink, 1, 12, {"'tt'"}, {{"theta1", "0.3*tt"}}, "--set");
  expectError(kOneLink, 1, 4, {"must not depend on time"}, {{"a1", "t"}}, "--set");
  // A motion that --set makes non-finite is reported at --set, not in the scene file.
  expectError(kOneLink, 1, 8, {"in --set theta1: motion is not finite at t = 0"},
              {{"theta1", "log(t)"}}, "--set");
}

TEST(SceneFile, DerivedCoordinatesCannotBeSetAndSaySo) {
  const std::string scene =
      "frames:\n"
      "  - name: robot\n"
      "    joint: {type: diff_drive, wheel_radius: 0.1, track: 0.5, left: 1, right: 2}\n";
  expectError(scene, 1, 1,
              {"'robot.x' is integrated from the inputs of mobile base 'robot' and cannot be set"},
              {{"robot.x", "1"}}, "--set");
}

TEST(SceneFile, KeysMustBeNames) {
  expectError("[a, b]: 1\n", 1, 1, {"a key in the scene is a list, expected a name"});
  expectError("parameters:\n  {a: 1}: 2\n", 2, 3,
              {"a key in parameters is a mapping, expected a name"});
}

TEST(SceneFile, NamesAndLabelsAreBounded) {
  const std::string label(257, 'W');
  expectError("frames:\n  - name: A\n    label: " + label + "\n", 3, 12,
              {"frame label is 257 bytes long, expected at most 256"});
}

TEST(SceneFile, DeepNestingIsRefusedBeforeParsing) {
  expectError("a: " + std::string(5000, '[') + "\n", 1, 67,
              {"nested more than 64 levels deep, expected at most 64"});
}

TEST(SceneFile, PositionsStayInsideTheText) {
  // yaml-cpp places this error one past the end of the one-byte file.
  expectError("&", 1, 1, {"YAML syntax error: anchor not found after &"});
  // Control characters in messages are escaped: the error stays one line.
  try {
    parseScene("\"a\\nb\": 1\n", "s.yaml");
    ADD_FAILURE() << "no SceneError";
  } catch (const SceneError& e) {
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("unknown key 'a\\nb'"), std::string::npos) << e.what();
  }
}

TEST(SceneFile, MissingFileNamesThePath) {
  try {
    loadSceneFile("no/such/scene.yaml");
    ADD_FAILURE() << "no SceneError";
  } catch (const SceneError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("no/such/scene.yaml:1:1: ", 0), 0u) << e.what();
  }
}

}  // namespace
}  // namespace kinviz
