// The dynamics of an evaluated state (kinematics/dynamics/dynamics_state.hpp): evaluate() fills
// Data::dynamics only for a scene that shows joint torques or loop reactions, with the numbers of
// RNEA, CRBA and the loops' KKT solve to the last bit.
#include "kinematics/dynamics/dynamics_state.hpp"

#include <gtest/gtest.h>

#include <string>

#include "kinematics/dynamics/crba.hpp"
#include "kinematics/dynamics/loop_inverse_dynamics.hpp"
#include "kinematics/dynamics/rnea.hpp"
#include "kinematics/multibody/evaluate.hpp"
#include "kinematics/scene/scene.hpp"

namespace kinviz {
namespace {

// Two scripted links, the elbow damped; `show` is the scene's show block.
std::string twoLinks(const std::string& show) {
  return R"yaml(
frames:
  - name: A
    joint: {type: revolute, axis: z, coordinate: a, motion: "0.3 + sin(t)"}
    inertia: {mass: 2, com: [0.5, 0, 0], tensor: [0, 0.05, 0.05]}
  - name: B
    parent: A
    position: [1, 0, 0]
    joint: {type: revolute, axis: z, coordinate: b, motion: "0.5*t^2", damping: 0.3}
    inertia: {mass: 1, com: [0.4, 0, 0], tensor: [0, 0.02, 0.02]}
show: )yaml" +
         show + "\n";
}

TEST(DynamicsState, EvaluateFillsItOnlyWhenTheSceneShowsTorquesOrReactions) {
  const Scene shown = parseScene(twoLinks("{torques: [b]}"), "links.yaml");
  EXPECT_TRUE(shown.model.evaluate_dynamics);
  Data data(shown.model);
  evaluate(shown.model, data, 0.8);
  ASSERT_TRUE(data.dynamics.evaluated);
  const Model& m = shown.model;
  Eigen::VectorXd q(2), qd(2), qdd(2);
  for (int i = 0; i < 2; ++i)
    q(i) = data.q[std::size_t(i)].v, qd(i) = data.q[std::size_t(i)].d,
    qdd(i) = data.q[std::size_t(i)].dd;
  DynamicsData dd(m);
  Eigen::VectorXd tau = rnea(m, dd, q, qd, qdd);
  tau(1) += 0.3 * qd(1);
  EXPECT_EQ(data.dynamics.coordinates, (std::vector<int>{0, 1}));
  EXPECT_EQ(data.dynamics.tau, tau);
  EXPECT_EQ(data.dynamics.bias, biasForces(m, dd, q, qd));
  EXPECT_EQ(data.dynamics.M, crba(m, dd, q));
  EXPECT_TRUE(data.dynamics.reactions.empty());
  EXPECT_FALSE(data.dynamics.singular);

  for (const char* show : {"{gravity_forces: all}", "{centre_of_mass: true}", "{grid: true}"}) {
    const Scene s = parseScene(twoLinks(show), "links.yaml");
    EXPECT_FALSE(s.model.evaluate_dynamics) << show;
    Data d(s.model);
    evaluate(s.model, d, 0.8);
    EXPECT_FALSE(d.dynamics.evaluated) << show;
  }
}

TEST(DynamicsState, LoopsCarryTheReducedForcesAndTheReactionsOfTheKktSolve) {
  const Scene s =
      loadSceneFile(std::string(KINVIZ_SOURCE_DIR) + "/assets/scenes/four_bar_dynamics.yaml");
  ASSERT_TRUE(s.model.evaluate_dynamics);
  Data data(s.model);
  evaluate(s.model, data, 0.9);
  ASSERT_TRUE(data.dynamics.evaluated);
  DynamicsData dd(s.model);
  const LoopInverseDynamics r = loopInverseDynamics(s.model, data, dd);
  EXPECT_EQ(data.dynamics.coordinates, r.independent);
  EXPECT_EQ(data.dynamics.tau, r.tau);
  EXPECT_EQ(data.dynamics.bias, r.bias);
  EXPECT_EQ(data.dynamics.M, r.M);
  ASSERT_EQ(data.dynamics.reactions.size(), 1u);
  EXPECT_EQ(data.dynamics.reactions[0].I_r_a, r.I_r_a[0]);
  EXPECT_EQ(data.dynamics.reactions[0].I_F_a, r.I_F_a[0]);
  EXPECT_GT(r.I_F_a[0].norm(), 1.0);
}

}  // namespace
}  // namespace kinviz
