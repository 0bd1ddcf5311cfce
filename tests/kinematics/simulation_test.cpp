// Coordinates driven by forward dynamics: the state at t does not depend on which times were
// evaluated before (frame ranges), energy is conserved by the unforced examples, a pendulum on a
// scripted moving pivot follows its closed-form equation of motion, applied forces and damping,
// and the scene errors of simulated motion.
#include "kinematics/simulation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "kinematics/energy.hpp"
#include "kinematics/evaluate.hpp"
#include "kinematics/scene.hpp"

namespace kinviz {
namespace {

Scene load(const std::string& name) {
  return loadSceneFile(std::string(KINVIZ_SOURCE_DIR) + "/assets/scenes/" + name + ".yaml");
}

TEST(Simulation, StateAtTDoesNotDependOnEarlierEvaluations) {
  const Scene s = load("double_pendulum");
  Data all(s.model), part(s.model), backwards(s.model);
  // Frames 0..180 in order, against frames 100..180 in a fresh Data, and in reverse.
  std::vector<std::vector<Jet>> forward;
  for (int f = 0; f <= 180; ++f) {
    evaluate(s.model, all, f / 30.0);
    forward.push_back(all.q);
  }
  for (int f = 100; f <= 180; ++f) {
    evaluate(s.model, part, f / 30.0);
    for (std::size_t i = 0; i < part.q.size(); ++i) {
      ASSERT_EQ(part.q[i].v, forward[f][i].v) << "frame " << f;
      ASSERT_EQ(part.q[i].d, forward[f][i].d) << "frame " << f;
      ASSERT_EQ(part.q[i].dd, forward[f][i].dd) << "frame " << f;
    }
  }
  for (int f = 180; f >= 150; --f) {
    evaluate(s.model, backwards, f / 30.0);
    for (std::size_t i = 0; i < backwards.q.size(); ++i)
      ASSERT_EQ(backwards.q[i].v, forward[f][i].v) << "frame " << f;
  }
}

TEST(Simulation, UnforcedExamplesConserveEnergy) {
  for (const char* name : {"pendulum", "double_pendulum"}) {
    const Scene s = load(name);
    Data data(s.model);
    evaluate(s.model, data, s.model.start_time);
    const double E0 = mechanicalEnergy(s.model, data).total();
    double worst = 0.0;
    for (double t = s.model.start_time; t <= s.model.end_time; t += 0.25) {
      evaluate(s.model, data, t);
      worst = std::max(worst, std::abs(mechanicalEnergy(s.model, data).total() - E0));
    }
    EXPECT_LT(worst, 5e-8 * std::abs(E0)) << name;  // measured: 1e-13 and 1.2e-8
  }
}

TEST(Simulation, ChaosPartsTheTwoDoublePendulums) {
  const Scene s = load("double_pendulum");
  Data data(s.model);
  const auto gap = [&](double t) {
    evaluate(s.model, data, t);
    return std::abs(data.q[1].v - data.q[3].v);
  };
  EXPECT_LT(gap(1.0), 0.01);
  EXPECT_GT(gap(s.model.end_time), 0.1);
}

// A pendulum on a pivot scripted along e1, x(t) = A sin(w t): with theta from e1,
// (I_C + m l^2) theta'' = m l sin(theta) x'' - m g l cos(theta) + tau - d theta'.
TEST(Simulation, PendulumOnAScriptedPivotFollowsItsEquationOfMotion) {
  const Scene s = parseScene(R"yaml(
parameters: {m: 1.5, l: 0.7, Ic: 0.04}
simulation: {integrator: rk4, step: 0.0005}
frames:
  - name: cart
    joint: {type: prismatic, axis: x, coordinate: x, motion: "0.3*sin(2*t)"}
  - name: arm
    parent: cart
    joint:
      type: revolute
      coordinate: theta
      damping: 0.1
      motion: {simulate: -1.2, rate: 0.5, force: "0.2*cos(t)"}
    inertia: {mass: m, com: [l, 0, 0], tensor: [0.01, Ic, Ic]}
)yaml",
                             "pivot.yaml");
  const double m = 1.5, l = 0.7, Ic = 0.04, g = 9.81;
  Data data(s.model);
  for (double t : {0.0, 0.37, 1.0, 2.5, 4.0}) {
    evaluate(s.model, data, t);
    const Jet x = data.q[0], th = data.q[1];
    EXPECT_DOUBLE_EQ(x.v, 0.3 * std::sin(2 * t));
    const double rhs =
        m * l * std::sin(th.v) * x.dd - m * g * l * std::cos(th.v) + 0.2 * std::cos(t) - 0.1 * th.d;
    EXPECT_NEAR(th.dd, rhs / (Ic + m * l * l), 1e-12) << "t = " << t;
  }
  evaluate(s.model, data, 0.0);
  EXPECT_DOUBLE_EQ(data.q[1].v, -1.2);
  EXPECT_DOUBLE_EQ(data.q[1].d, 0.5);
}

void expectError(const std::string& yaml, int line, int column, const std::string& part) {
  try {
    parseScene(yaml, "test.yaml");
    ADD_FAILURE() << "no SceneError";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.column(), column) << e.what();
    EXPECT_NE(e.message().find(part), std::string::npos) << e.what();
  }
}

TEST(Simulation, SceneErrors) {
  expectError("frames:\n  - {name: A, joint: {type: revolute, motion: {simulate: 0}}}\n", 2, 47,
              "nothing in the scene has mass");
  expectError("simulation: {integrator: euler}\nframes:\n  - {name: A, joint: {type: revolute}}\n",
              1, 26, "expected rk4 or semi_implicit_euler");
  expectError("simulation: {step: 0}\nframes:\n  - {name: A, joint: {type: revolute}}\n", 1, 20,
              "step must be > 0");
  expectError("frames:\n  - {name: A, joint: {type: revolute, motion: {simulate: 0, rat: 1}}}\n", 2,
              61, "unknown key 'rat'");
}

}  // namespace
}  // namespace kinviz
