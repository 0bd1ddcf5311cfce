// Closed loops under forward dynamics (the KKT system with projection onto the constraints):
// the loop stays closed over long runs, the energy of unforced, undamped loops is conserved,
// the four-bar's accelerations agree with its reduced one-degree-of-freedom Lagrange equation
// computed from the closed-form position analysis, and the slider-crank (a prismatic joint in
// the loop) behaves the same.
#include "kinematics/dynamics/loop_dynamics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "kinematics/algorithm/energy.hpp"
#include "kinematics/dynamics/crba.hpp"
#include "kinematics/dynamics/dynamics_data.hpp"
#include "kinematics/dynamics/rnea.hpp"
#include "kinematics/multibody/evaluate.hpp"
#include "kinematics/multibody/forward_kinematics.hpp"
#include "kinematics/scene/scene.hpp"
#include "tests/kinematics/reduced_four_bar.hpp"
#include "tests/kinematics/slider_crank_scene.hpp"

namespace kinviz {
namespace {

Scene load(const std::string& name) {
  return loadSceneFile(std::string(KINVIZ_SOURCE_DIR) + "/assets/scenes/" + name + ".yaml");
}

// The slider-crank with mass, its crank released from rest.
const std::string kSliderCrank =
    sliderCrankScene("{simulate: 1.0, rate: 2.0}",
                     "time: {start: 0, end: 20}\nsimulation: {integrator: rk4, step: 0.001}\n");

// Largest loop residual (position and velocity) and relative energy change over a run.
struct LoopRun {
  double phi = 0.0, phidot = 0.0, energy = 0.0;
  double energy_15 = 0.0, energy_30 = 0.0;  // the largest energy error over the first 15 s, 30 s
};

LoopRun run(const Model& m, double end, double every) {
  Data data(m);
  evaluate(m, data, m.start_time);
  const double E0 = mechanicalEnergy(m, data).total();
  LoopRun out;
  for (double t = m.start_time; t <= end + 1e-9; t += every) {
    evaluate(m, data, t);
    for (const LoopConstraint& loop : m.loops) {
      const PointState a = pointState(m, data, loop.frame_a, loop.a);
      const PointState b = pointState(m, data, loop.frame_b, loop.b);
      for (const int c : loop.components) {
        out.phi = std::max(out.phi, std::abs(a.I_r_OP(c) - b.I_r_OP(c)));
        out.phidot = std::max(out.phidot, std::abs(a.I_v_P(c) - b.I_v_P(c)));
      }
    }
    out.energy =
        std::max(out.energy, std::abs(mechanicalEnergy(m, data).total() - E0) / std::abs(E0));
    if (t <= 15.0 + 1e-9) out.energy_15 = out.energy;
    if (t <= 30.0 + 1e-9) out.energy_30 = out.energy;
  }
  return out;
}

TEST(LoopDynamics, FourBarStaysClosedAndConservesEnergyOverALongRun) {
  const Scene s = load("four_bar_dynamics");
  // The energy error does not drift away over the run: over 60 s it is less than 4 times that
  // over the first 15 s, slower than linear growth (measured at 15, 30, 60 s: docs/dynamics.md).
  const LoopRun r = run(s.model, 60.0, 0.1);
  std::printf("four_bar_dynamics |dE/E| over 15 s %.2e, 30 s %.2e, 60 s %.2e\n", r.energy_15,
              r.energy_30, r.energy);
  EXPECT_LT(r.phi, 2 * LoopDynamics::kTolerance);
  EXPECT_LT(r.phidot, 2 * LoopDynamics::kTolerance);
  EXPECT_LT(r.energy, 5e-9);             // measured: 4.4e-10 over 60 s (docs/dynamics.md)
  EXPECT_LT(r.energy, 4 * r.energy_15);  // slower than linear growth (measured: 2.4 times)
  std::printf("four_bar_dynamics over 60 s: |phi| %.1e m, |phidot| %.1e m/s, |dE/E| %.1e\n", r.phi,
              r.phidot, r.energy);
}

TEST(LoopDynamics, SliderCrankStaysClosedAndConservesEnergy) {
  const Scene s = parseScene(kSliderCrank, "slider_crank_dynamics");
  const LoopRun r = run(s.model, 20.0, 0.1);
  EXPECT_LT(r.phi, 2 * LoopDynamics::kTolerance);
  EXPECT_LT(r.phidot, 2 * LoopDynamics::kTolerance);
  EXPECT_LT(r.energy, 2e-8);  // measured: 5e-9 over 20 s
  std::printf("slider-crank over 20 s: |phi| %.1e m, |phidot| %.1e m/s, |dE/E| %.1e\n", r.phi,
              r.phidot, r.energy);
}

// The four-bar against its reduced equation (tests/kinematics/reduced_four_bar.hpp).
// A solved coordinate that moves no mass (a slider without a body) leaves M_ff only semi-definite;
// the loop still determines its motion, so the projection takes the KKT form of the same
// M-weighted correction and the run stays closed (found by fuzz_smoke: the four-bar without its
// rocker's body ended in an uncaught exception).
TEST(LoopDynamics, ACoordinateThatMovesNoMassIsStillProjected) {
  std::string text = kSliderCrank;
  const std::string slider = ", mass: 2.0}";
  text.replace(text.find(slider), slider.size(), ", mass: 0}");
  const Scene s = parseScene(text, "massless_slider");
  const LoopRun r = run(s.model, 2.0, 0.1);
  EXPECT_LT(r.phi, 2 * LoopDynamics::kTolerance);
  EXPECT_LT(r.phidot, 2 * LoopDynamics::kTolerance);
  EXPECT_LT(r.energy, 1e-8);
}

TEST(LoopDynamics, FourBarAgreesWithItsReducedLagrangeEquation) {
  const Scene s = load("four_bar_dynamics");
  const Model& m = s.model;
  ASSERT_EQ(m.coordinates.size(), 3u);
  ReducedFourBar red;
  Data data(m);
  evaluate(m, data, 0.0);
  // The branch of the example's assembly.
  if (std::abs(std::remainder(red.q(data.q[0].v)(2) - data.q[2].v, 2 * M_PI)) > 1e-6)
    red.branch = -1.0;
  DynamicsData dd(m);
  const auto reducedMass = [&](double th2) {
    const Eigen::Vector3d G = red.G(th2);
    return G.dot(crba(m, dd, red.q(th2)) * G);
  };
  double worst = 0.0;
  for (double t = 0.0; t <= 8.0; t += 0.37) {
    evaluate(m, data, t);
    const double th2 = data.q[0].v, w = data.q[0].d;
    const Eigen::Vector3d q(data.q[0].v, data.q[1].v, data.q[2].v);
    for (int i = 0; i < 3; ++i)
      ASSERT_LT(std::abs(std::remainder(red.q(th2)(i) - q(i), 2 * M_PI)), 1e-9) << "t = " << t;
    const Eigen::Vector3d G = red.G(th2);
    // The dependent rates follow from theta2's.
    EXPECT_NEAR(data.q[1].d, G(1) * w, 1e-6 * (1 + std::abs(w)));
    EXPECT_NEAR(data.q[2].d, G(2) * w, 1e-6 * (1 + std::abs(w)));
    const double e = 1e-3;  // five-point differences: error ~ e^4
    const double mass = reducedMass(th2);
    const double dmass = (reducedMass(th2 - 2 * e) - 8 * reducedMass(th2 - e) +
                          8 * reducedMass(th2 + e) - reducedMass(th2 + 2 * e)) /
                         (12 * e);
    const double Q = -G.dot(gravityForces(m, dd, q));
    const double acc = (Q - 0.5 * dmass * w * w) / mass;
    worst = std::max(worst, std::abs(data.q[0].dd - acc) / (1 + std::abs(acc)));
  }
  EXPECT_LT(worst, 1e-7);  // the finite differences' error
  std::printf("four-bar against its reduced equation: %.1e relative\n", worst);
}

TEST(LoopDynamics, StateAtTDoesNotDependOnEarlierEvaluations) {
  const Scene s = load("four_bar_dynamics");
  Data in_order(s.model), fresh(s.model);
  for (int f = 0; f <= 90; ++f) evaluate(s.model, in_order, f / 30.0);
  evaluate(s.model, fresh, 3.0);
  for (std::size_t i = 0; i < fresh.q.size(); ++i) {
    EXPECT_EQ(fresh.q[i].v, in_order.q[i].v);
    EXPECT_EQ(fresh.q[i].d, in_order.q[i].d);
    EXPECT_EQ(fresh.q[i].dd, in_order.q[i].dd);
  }
}

// The accelerations of the KKT system keep the loop ends together to second order.
TEST(LoopDynamics, AccelerationsSatisfyTheConstraintExactly) {
  const Scene s = load("four_bar_dynamics");
  const Model& m = s.model;
  Data data(m);
  evaluate(m, data, 1.3);
  // The acceleration residual of the loop ends is zero with the accelerations of the KKT system.
  for (const LoopConstraint& loop : m.loops) {
    const PointState a = pointState(m, data, loop.frame_a, loop.a);
    const PointState b = pointState(m, data, loop.frame_b, loop.b);
    for (const int c : loop.components) EXPECT_NEAR(a.I_a_P(c), b.I_a_P(c), 1e-10);
  }
}

// The projection onto the constraints is the M-orthogonal one: the corrections of q and qd lie
// in the range of M^-1 J^T (M-orthogonal to every motion the loop allows, G^T M dq = 0), so the
// velocity projection removes exactly the kinetic energy of the constraint-violating part,
// T' = T - 1/2 dqd^T M dqd, and never adds any.
TEST(LoopDynamics, ProjectionIsMassWeighted) {
  const Scene s = load("four_bar_dynamics");
  const Model& m = s.model;
  Data data(m);
  evaluate(m, data, 1.3);
  Eigen::VectorXd q(3), qd(3);
  for (int i = 0; i < 3; ++i) q(i) = data.q[std::size_t(i)].v, qd(i) = data.q[std::size_t(i)].d;
  const Eigen::VectorXd q0 = q + Eigen::Vector3d(2e-6, -1e-6, 3e-6);
  const Eigen::VectorXd qd0 = qd + Eigen::Vector3d(1e-3, 2e-3, -1e-3);
  DynamicsData dd(m);
  const Eigen::MatrixXd M = crba(m, dd, q0);
  LoopDynamics loops(m, {0, 1, 2});
  Eigen::VectorXd q1 = q0, qd1 = qd0;
  loops.project(1.3, q1, qd1, M);
  loops.evaluate(q1, qd1, Eigen::VectorXd::Zero(3));
  EXPECT_LE(loops.phi.lpNorm<Eigen::Infinity>(), LoopDynamics::kTolerance);
  EXPECT_LE(loops.phidot.lpNorm<Eigen::Infinity>(), LoopDynamics::kTolerance);
  // The motions the loop allows: the null space of J (one direction for the four-bar).
  const Eigen::Vector3d G = Eigen::Vector3d(loops.J.row(0)).cross(Eigen::Vector3d(loops.J.row(1)));
  const Eigen::VectorXd dq = q1 - q0, dqd = qd1 - qd0;
  EXPECT_LT(std::abs(G.dot(M * dq)), 1e-6 * G.norm() * (M * dq).norm());  // 2nd order in dq
  EXPECT_LT(std::abs(G.dot(M * dqd)), 1e-9 * G.norm() * (M * dqd).norm());
  const double T0 = 0.5 * qd0.dot(M * qd0), T1 = 0.5 * qd1.dot(M * qd1);
  EXPECT_LT(T1, T0);
  EXPECT_NEAR(T1, T0 - 0.5 * dqd.dot(M * dqd), 1e-12 * T0);
}

TEST(LoopDynamics, AssemblyErrorsAreSceneErrors) {
  std::string text = kSliderCrank;
  text.replace(text.find("l: 1.0}"), 7, "l: 0.1}");  // the rod cannot reach the slider's line
  EXPECT_THROW(parseScene(text, "slider_crank_dynamics"), SceneError);
}

}  // namespace
}  // namespace kinviz
