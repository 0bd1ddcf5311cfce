// Loop closure: the continuation's documented limit gives a clear error, not unbounded work.
#include "kinematics/loop_closure.hpp"

#include <gtest/gtest.h>

#include <string>

#include "kinematics/evaluate.hpp"
#include "kinematics/scene.hpp"

namespace kinviz {
namespace {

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
