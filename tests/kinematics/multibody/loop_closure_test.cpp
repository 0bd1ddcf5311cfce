// Loop closure: a loop driven past its limit names the loop and the time; times beyond the
// continuation's documented limit give a clear error, not unbounded work.
#include "kinematics/multibody/loop_closure.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "kinematics/multibody/evaluate.hpp"
#include "kinematics/scene/scene.hpp"

namespace kinviz {
namespace {

// A linkage with crank 0.6, coupler 0.5, rocker 0.5 and ground 1: |BD| = b + c = 1 when
// cos(theta2) = 0.3, beyond which it cannot close.
std::string shortLinkage() {
  return R"(
name: short
time: {start: 0, end: 3}
frames:
  - name: crank
    joint: {type: revolute, axis: z, coordinate: theta2, motion: "0.3 + t"}
  - name: coupler
    parent: crank
    position: [0.6, 0, 0]
    joint: {type: revolute, axis: z, coordinate: theta3, motion: {solve: 1.0}}
  - name: rocker
    position: [1.0, 0, 0]
    joint: {type: revolute, axis: z, coordinate: theta4, motion: {solve: 2.0}}
loops:
  - name: closing_loop
    a: {frame: coupler, position: [0.5, 0, 0]}
    b: {frame: rocker, position: [0.5, 0, 0]}
)";
}

TEST(LoopClosure, LoopErrorNamesLoopAndTimePastTheLimit) {
  const Scene s = parseScene(shortLinkage(), "short.yaml");
  const Model& m = s.model;
  const double t_limit = std::acos(0.3) - 0.3;  // where |BD| reaches b + c
  Data data(m);
  // Inside the range it closes.
  ASSERT_NO_THROW(evaluate(m, data, 0.5 * t_limit));
  for (const double t : {t_limit + 0.2, 2.5}) {
    Data fresh(m);
    try {
      evaluate(m, fresh, t);
      ADD_FAILURE() << "no LoopError at t = " << t;
    } catch (const LoopError& e) {
      EXPECT_EQ(e.loop(), "closing_loop");
      EXPECT_GT(e.time(), t_limit - 2 * m.continuation_step);
      EXPECT_LE(e.time(), t_limit + 2 * m.continuation_step);
      const std::string what = e.what();
      EXPECT_NE(what.find("loop 'closing_loop' at t = "), std::string::npos) << what;
    }
  }
}

TEST(LoopClosure, TimesBeyondTheContinuationLimitAreAClearError) {
  const Scene s = loadSceneFile(std::string(KINVIZ_SOURCE_DIR) + "/assets/scenes/four_bar.yaml");
  const Model& m = s.model;
  const double limit = double(kMaxContinuationSteps) * m.continuation_step;
  for (const double t : {m.start_time + limit + 1.0, 1e5, 1e308, -1e20}) {
    Data d(m);
    try {
      evaluate(m, d, t);
      ADD_FAILURE() << "no EvaluationError at t = " << t;
    } catch (const EvaluationError& e) {
      EXPECT_EQ(e.file(), m.source);
      EXPECT_NE(e.message().find("cannot be closed at t = "), std::string::npos) << e.what();
      EXPECT_NE(e.message().find("docs/limits.md"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace kinviz
