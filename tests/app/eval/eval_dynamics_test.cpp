// The dynamics block of `kinviz eval` for scenes with loops: the reduced quantities of the
// independent coordinates (tau, mass matrix, bias) and each loop's reaction, equal to the
// kinematics' own (loop_inverse_dynamics) and reachable by their dotted names (plots, CSV).
#include "app/eval/eval_dynamics.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "app/eval/quantities.hpp"
#include "kinematics/dynamics/loop_inverse_dynamics.hpp"
#include "kinematics/multibody/evaluate.hpp"
#include "kinematics/scene/scene.hpp"

namespace kinviz {
namespace {

Scene fourBar() {
  return loadSceneFile(std::string(KINVIZ_SOURCE_DIR) + "/assets/scenes/four_bar_dynamics.yaml");
}

TEST(EvalDynamics, LoopScenesReportTheReducedQuantitiesAndTheReactions) {
  const Scene s = fourBar();
  const Model& m = s.model;
  Data data(m);
  evaluate(m, data, 1.3);
  const std::optional<DynamicsAtT> dyn = dynamicsAt(m, data);
  ASSERT_TRUE(dyn);
  DynamicsData dd(m);
  const LoopInverseDynamics r = loopInverseDynamics(m, data, dd);
  EXPECT_EQ(dyn->coordinates, std::vector<int>{0});  // theta2; theta3, theta4 are solved
  ASSERT_EQ(dyn->M.rows(), 1);
  EXPECT_EQ(dyn->M(0, 0), r.M(0, 0));
  EXPECT_EQ(dyn->bias(0), r.bias(0));
  EXPECT_EQ(dyn->tau(0), r.tau(0));
  ASSERT_EQ(dyn->reactions.size(), 1u);
  EXPECT_EQ(dyn->reactions[0].I_F_a, r.I_F_a[0]);

  QuantitySet q(s);
  std::vector<double> values;
  q.evaluate(1.3, values);
  const auto value = [&](const std::string& path) {
    const int c = q.columnIndex(path);
    EXPECT_GE(c, 0) << path;
    return c < 0 ? 0.0 : values[std::size_t(q.columns()[std::size_t(c)].slot)];
  };
  EXPECT_EQ(q.columnIndex("dynamics.tau.theta3"), -1);
  EXPECT_EQ(value("dynamics.tau.theta2"), r.tau(0));
  EXPECT_EQ(value("dynamics.bias.theta2"), r.bias(0));
  EXPECT_EQ(value("dynamics.reactions.coupler_rocker.force.x"), r.I_F_a[0].x());
  EXPECT_EQ(value("dynamics.reactions.coupler_rocker.force.y"), r.I_F_a[0].y());
  EXPECT_EQ(value("dynamics.reactions.coupler_rocker.at.y"), r.I_r_a[0].y());
  // The unforced crank needs no torque: the loop's forces are in tau_r.
  EXPECT_NEAR(value("dynamics.tau.theta2"), 0.0, 1e-9);
}

// eval reads the dynamics the evaluation computed (a scene that shows torques or reactions)
// instead of computing them again, and computes the same numbers itself for a Data without them.
TEST(EvalDynamics, ReusesTheDynamicsOfTheEvaluation) {
  const Scene s = fourBar();
  const Model& m = s.model;
  Data data(m);
  evaluate(m, data, 1.1);
  ASSERT_TRUE(data.dynamics.evaluated);
  const std::optional<DynamicsAtT> computed = dynamicsAt(m, data);
  ASSERT_TRUE(computed);
  EXPECT_EQ(computed->tau, data.dynamics.tau);
  data.dynamics.tau(0) = 123.0;  // a marker: read, not computed again
  EXPECT_EQ(dynamicsAt(m, data)->tau(0), 123.0);
  data.dynamics.evaluated = false;
  const std::optional<DynamicsAtT> again = dynamicsAt(m, data);
  EXPECT_EQ(again->tau, computed->tau);
  EXPECT_EQ(again->M, computed->M);
  EXPECT_EQ(again->bias, computed->bias);
  EXPECT_EQ(again->reactions[0].I_F_a, computed->reactions[0].I_F_a);
  EXPECT_EQ(again->energy.total(), computed->energy.total());
}

}  // namespace
}  // namespace kinviz
