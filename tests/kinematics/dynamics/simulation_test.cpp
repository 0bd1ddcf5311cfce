// Coordinates driven by forward dynamics: the state at t does not depend on which times were
// evaluated before (frame ranges), energy is conserved by the unforced examples, a pendulum on a
// scripted moving pivot follows its closed-form equation of motion, applied forces and damping,
// and the scene errors of simulated motion.
#include "kinematics/dynamics/simulation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "kinematics/algorithm/energy.hpp"
#include "kinematics/multibody/evaluate.hpp"
#include "kinematics/scene/scene.hpp"
#include "tests/kinematics/dynamics/momentum_oracle.hpp"

namespace kinviz {
namespace {

Scene load(const std::string& name) {
  return loadSceneFile(std::string(KINVIZ_SOURCE_DIR) + "/assets/scenes/" + name + ".yaml");
}

TEST(Simulation, StateAtTDoesNotDependOnEarlierEvaluations) {
  const Scene s = load("double_pendulum");
  Data all(s.model), part(s.model), backwards(s.model);
  // Frames 0..180 in order, against frames 100..180 in a fresh Data, and 180..150 in reverse.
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
  // Backwards, each time resumes from a kept state before it.
  for (int f = 180; f >= 150; f -= 10) {
    evaluate(s.model, backwards, f / 30.0);
    for (std::size_t i = 0; i < backwards.q.size(); ++i)
      ASSERT_EQ(backwards.q[i].v, forward[f][i].v) << "frame " << f;
  }
}

TEST(Simulation, AnEarlierTimeResumesFromAKeptStateWithTheSameResult) {
  const Scene s = load("four_bar_dynamics");  // loops: the projection after every step too
  Data passes(s.model);
  const double t_end = s.model.start_time + 1.5;
  // Two passes over the span (as trace refinement makes), the second one after the first
  // reached its end: its states are those of a fresh evaluation at each time, bit for bit.
  evaluate(s.model, passes, t_end);
  const std::size_t kept = passes.simulation.checkpoints.size();
  EXPECT_GT(kept, 0u);
  for (double t = s.model.start_time + 0.0137; t < t_end; t += 0.211) {
    evaluate(s.model, passes, t);
    Data fresh(s.model);
    evaluate(s.model, fresh, t);
    for (std::size_t i = 0; i < fresh.q.size(); ++i) {
      ASSERT_EQ(passes.q[i].v, fresh.q[i].v) << "t " << t;
      ASSERT_EQ(passes.q[i].d, fresh.q[i].d) << "t " << t;
      ASSERT_EQ(passes.q[i].dd, fresh.q[i].dd) << "t " << t;
    }
  }
  // Going back kept nothing twice.
  EXPECT_EQ(passes.simulation.checkpoints.size(), kept);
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

// A state far from the start would take unbounded work: beyond kMaxSimulationSteps it is a
// clear error at the simulated coordinate's motion (found by the fuzz driver at t = 1e300).
TEST(Simulation, StatesBeyondTheStepLimitAreAnErrorAtTheCoordinate) {
  const Scene s = load("pendulum");
  Data data(s.model);
  const double limit = double(kMaxSimulationSteps) * s.model.simulation_step;
  for (const double t : {limit + 1.0, -limit - 1.0, 1e300, -1e300}) {
    try {
      evaluate(s.model, data, t);
      FAIL() << "no error at t = " << t;
    } catch (const EvaluationError& e) {
      EXPECT_NE(std::string(e.what()).find("simulated coordinate 'theta' cannot be evaluated"),
                std::string::npos)
          << e.what();
      EXPECT_GT(e.line(), 1) << e.what();
    }
  }
  EXPECT_NO_THROW(evaluate(s.model, data, 10.0));
}

// The heavy symmetric top of spinning_top_dynamics (three simulated z-x-z Euler angles): the
// energy, the angular momentum about the vertical through the tip and about the symmetry axis
// are constants of its motion.
struct TopRun {
  double energy = 0.0, vertical = 0.0, axial = 0.0;
};

TopRun conservedDrift(const Scene& s) {
  const Model& m = s.model;
  Data data(m);
  const int top = m.frameIndex("top");
  const auto axial = [&] {
    return oracle::momentum(m, data).I_L_O.dot(data.nodes[m.frames[top].node].R_IN.col(2));
  };
  evaluate(m, data, m.start_time);
  const double E0 = mechanicalEnergy(m, data).total();
  const double Lz0 = oracle::momentum(m, data).I_L_O.z(), L30 = axial();
  TopRun out;
  for (double t = m.start_time; t <= m.end_time + 1e-9; t += 0.1) {
    evaluate(m, data, t);
    out.energy = std::max(out.energy, std::abs(mechanicalEnergy(m, data).total() - E0) / E0);
    out.vertical =
        std::max(out.vertical, std::abs(oracle::momentum(m, data).I_L_O.z() - Lz0) / L30);
    out.axial = std::max(out.axial, std::abs(axial() - L30) / L30);
  }
  return out;
}

TEST(Simulation, HeavyTopConservesEnergyAndTwoAngularMomenta) {
  const TopRun r = conservedDrift(load("spinning_top_dynamics"));
  std::printf("heavy top over 8 s: |dE/E| %.1e, |dL_z|/L_3 %.1e, |dL_3/L_3| %.1e\n", r.energy,
              r.vertical, r.axial);
  EXPECT_LT(r.energy, 1e-11);  // RK4 at 0.5 ms; measured 2e-14 (docs/dynamics.md)
  EXPECT_LT(r.vertical, 1e-11);
  EXPECT_LT(r.axial, 1e-11);
}

// Steady precession: with the spin rate phi' = ws0 at the tilt theta0, the precession rate
// Omega of the closed form m g l = Omega (I3 w3 - I1 Omega cos theta0), w3 = phi' + Omega cos
// theta0 (I1 about the tip), i.e. (I3 - I1) cos theta0 Omega^2 + I3 phi' Omega - m g l = 0 (the
// slow root), keeps theta constant and psi' = Omega.
TEST(Simulation, HeavyTopPrecessesSteadilyAtTheClosedFormRate) {
  const double m = 1.0, r = 0.4, h = 0.9, g = 9.81, theta0 = 30.0 * M_PI / 180.0, spin = 120;
  const double l = 0.75 * h, I3 = 0.3 * m * r * r;
  const double I1 = 0.15 * m * r * r + 0.0375 * m * h * h + m * l * l;
  const double A = (I3 - I1) * std::cos(theta0), B = I3 * spin, C = -m * g * l;
  const double Omega = (-B + std::sqrt(B * B - 4 * A * C)) / (2 * A);  // the slow root
  ASSERT_GT(Omega, 0.0);
  ASSERT_LT(Omega, 2.0);
  char value[64];
  std::snprintf(value, sizeof value, "%.17g", Omega);
  const Scene s =
      loadSceneFile(std::string(KINVIZ_SOURCE_DIR) + "/assets/scenes/spinning_top_dynamics.yaml",
                    {{"wp0", value}});
  ASSERT_NEAR(s.model.gravity.z(), -g, 1e-15);
  Data data(s.model);
  double theta_drift = 0.0, rate_drift = 0.0;
  for (double t = 0.0; t <= s.model.end_time + 1e-9; t += 0.1) {
    evaluate(s.model, data, t);
    theta_drift = std::max(theta_drift, std::abs(data.q[1].v - theta0));
    rate_drift = std::max(rate_drift, std::abs(data.q[0].d - Omega));
  }
  std::printf(
      "steady precession at %.6f rad/s over 8 s: |theta - theta0| %.1e rad, "
      "|psi' - Omega| %.1e rad/s\n",
      Omega, theta_drift, rate_drift);
  EXPECT_LT(theta_drift, 1e-9);
  EXPECT_LT(rate_drift, 1e-8);
  // Released without precession it nods: theta leaves theta0 and comes back (nutation).
  const Scene nodding = load("spinning_top_dynamics");
  Data free(nodding.model);
  double lowest = 10.0, highest = 0.0;
  for (double t = 0.0; t <= 2.0; t += 0.01) {
    evaluate(nodding.model, free, t);
    lowest = std::min(lowest, free.q[1].v);
    highest = std::max(highest, free.q[1].v);
  }
  EXPECT_NEAR(lowest, theta0, 1e-6);  // the cusps touch the starting tilt
  EXPECT_GT(highest, theta0 + 0.05);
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
