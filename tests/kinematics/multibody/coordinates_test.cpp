// Coordinates: a motion that is not finite at the evaluated time is an input error at the
// place where the motion is written, whatever kind of motion it is.
#include "kinematics/multibody/coordinates.hpp"

#include <gtest/gtest.h>

#include <string>

#include "kinematics/multibody/evaluate.hpp"
#include "kinematics/scene/scene.hpp"

namespace kinviz {
namespace {

void expectNotFiniteAt(const Scene& s, double t, int line, int column, const std::string& part) {
  Data d(s.model);
  try {
    evaluate(s.model, d, t);
    ADD_FAILURE() << "no EvaluationError at t = " << t;
  } catch (const EvaluationError& e) {
    EXPECT_EQ(e.file(), "test.yaml");
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.column(), column) << e.what();
    EXPECT_NE(e.message().find(part), std::string::npos) << e.what();
  }
}

TEST(Coordinates, APoleBetweenTheCheckSamplesIsAnErrorAtTheMotion) {
  // check samples the span at 65 points and misses t = 1.01; evaluating there fails clearly.
  const Scene s = parseScene(
      "name: x\n"
      "frames:\n"
      "  - name: A\n"
      "    joint: {type: revolute, coordinate: q, motion: \"1/(t-1.01)\"}\n",
      "test.yaml");
  Data d(s.model);
  EXPECT_NO_THROW(evaluate(s.model, d, 1.0));
  expectNotFiniteAt(s, 1.01, 4, 52, "motion of 'q' is not finite at t = 1.01");
}

TEST(Coordinates, HugeKeyframesAreAnErrorAtTheMotion) {
  // Keys near the largest double: the spline's rates overflow, found when the scene is built
  // (the keyframes' own check), at the motion.
  try {
    parseScene(
        "name: x\n"
        "frames:\n"
        "  - name: A\n"
        "    joint:\n"
        "      type: revolute\n"
        "      coordinate: q\n"
        "      motion: {keyframes: [[0, -1e308], [0.001, 1e308], [1, 0]]}\n",
        "test.yaml");
    FAIL() << "no error";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.line(), 7);
    EXPECT_EQ(e.column(), 15);
    EXPECT_NE(std::string(e.what()).find("overflows a double"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace kinviz
