// Force laws of simulated coordinates: the dynamics functions against RNEA and CRBA at random
// states, PD control with gravity compensation reaching its set point, computed torque tracking a
// reference to the integrator's tolerance (RK4 and semi-implicit Euler), torques that eval
// reports equal to the law, and the errors of the names and arities.
#include "kinematics/dynamics/force_law.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "kinematics/dynamics/crba.hpp"
#include "kinematics/dynamics/loop_inverse_dynamics.hpp"
#include "kinematics/dynamics/rnea.hpp"
#include "kinematics/multibody/evaluate.hpp"
#include "kinematics/scene/scene.hpp"

namespace kinviz {
namespace {

// The seed's two-link arm (links 1 m and 0.8 m, uniform bars), both joints simulated under the
// force laws tau1 and tau2, in the xy plane under gravity -9.81 e2.
std::string twoLink(const std::string& tau1, const std::string& tau2,
                    const std::string& integrator = "rk4", const std::string& q0 = "0.3") {
  return R"yaml(
parameters: {a1: 1.0, a2: 0.8, m1: 2.0, m2: 1.5, kp: 40, kd: 12, r1: 0.7, r2: -0.4, w: 1.3}
simulation: {integrator: )yaml" +
         integrator + R"yaml(, step: 0.001}
frames:
  - name: L1
    joint: {type: revolute, coordinate: theta1, motion: {simulate: )yaml" +
         q0 + R"yaml(, force: ")yaml" + tau1 + R"yaml("}}
    inertia: {mass: m1, com: [a1/2, 0, 0], tensor: [0, m1*a1^2/12, m1*a1^2/12]}
  - name: L2
    parent: L1
    position: [a1, 0, 0]
    joint: {type: revolute, coordinate: theta2, motion: {simulate: 0.2, rate: -0.5, force: ")yaml" +
         tau2 + R"yaml("}}
    inertia: {mass: m2, com: [a2/2, 0, 0], tensor: [0, m2*a2^2/12, m2*a2^2/12]}
)yaml";
}

Expression law(const Scene& s, const std::string& text) {
  return compileForceLaw(text, s.model,
                         [&s](std::string_view name) -> std::optional<double> {
                           const auto it = s.parameters.find(name);
                           if (it == s.parameters.end()) return std::nullopt;
                           return it->second;
                         },
                         {});
}

TEST(ForceLaw, DynamicsFunctionsEqualRneaAndCrbaAtRandomStates) {
  const Scene s = parseScene(twoLink("0", "0"), "two_link.yaml");
  ForceLawState state(s.model);
  DynamicsData dd(s.model);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  const Expression g1 = law(s, "gravity(theta1)"), g2 = law(s, "gravity(theta2)");
  const Expression h1 = law(s, "bias(theta1)"), h2 = law(s, "bias(theta2)");
  const Expression m12 = law(s, "mass(theta1, theta2)"), m22 = law(s, "mass(theta2, theta2)");
  const Expression mu = law(s, "mass_times(theta1, 0.5, -2)");
  const Expression q = law(s, "theta1 - 2*theta2_dot");
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::VectorXd qv(2), qd(2), zero = Eigen::VectorXd::Zero(2);
    qv << u(rng), u(rng);
    qd << u(rng), u(rng);
    state.set(qv, qd, zero);
    const Eigen::VectorXd g = rnea(s.model, dd, qv, zero, zero);
    EXPECT_NEAR(state.force(g1, 0.0), g(0), 1e-12);
    EXPECT_NEAR(state.force(g2, 0.0), g(1), 1e-12);
    // The seed's closed form G1 = (m1 l1 + m2 a1) g c1 + m2 l2 g c12.
    const double c1 = std::cos(qv(0)), c12 = std::cos(qv(0) + qv(1));
    EXPECT_NEAR(state.force(g1, 0.0), (2.0 * 0.5 + 1.5 * 1.0) * 9.81 * c1 + 1.5 * 0.4 * 9.81 * c12,
                1e-12);
    const Eigen::VectorXd h = rnea(s.model, dd, qv, qd, zero);
    EXPECT_NEAR(state.force(h1, 0.0), h(0), 1e-12);
    EXPECT_NEAR(state.force(h2, 0.0), h(1), 1e-12);
    const Eigen::MatrixXd M = crba(s.model, dd, qv);
    EXPECT_NEAR(state.force(m12, 0.0), M(0, 1), 1e-12);
    EXPECT_NEAR(state.force(m22, 0.0), M(1, 1), 1e-12);
    EXPECT_NEAR(state.force(mu, 0.0), 0.5 * M(0, 0) - 2.0 * M(0, 1), 1e-12);
    EXPECT_EQ(state.force(q, 0.0), qv(0) - 2.0 * qd(1));
  }
}

TEST(ForceLaw, ComputedTorqueIsRneaAtTheCommandedAcceleration) {
  const Scene s = parseScene(twoLink("0", "0"), "two_link.yaml");
  ForceLawState state(s.model);
  DynamicsData dd(s.model);
  Eigen::VectorXd q(2), qd(2), zero = Eigen::VectorXd::Zero(2);
  q << 0.4, -1.1;
  qd << 0.3, 0.9;
  state.set(q, qd, zero);
  const double t = 0.8, kp = 40, kd = 12;
  const Expression ct = law(s, "computed_torque(theta2, kp, kd, sin(w*t), 0.5*t^2)");
  // q̈* = r̈ + kd (ṙ - q̇) + kp (r - q) from the references' exact derivatives.
  Eigen::VectorXd qdd(2);
  const double w = 1.3;
  qdd(0) =
      -w * w * std::sin(w * t) + kd * (w * std::cos(w * t) - qd(0)) + kp * (std::sin(w * t) - q(0));
  qdd(1) = 1.0 + kd * (t - qd(1)) + kp * (0.5 * t * t - q(1));
  EXPECT_NEAR(state.force(ct, t), rnea(s.model, dd, q, qd, qdd)(1), 1e-12);
}

TEST(ForceLaw, PdWithGravityCompensationReachesTheSetPoint) {
  for (const char* integrator : {"rk4", "semi_implicit_euler"}) {
    const Scene s =
        parseScene(twoLink("-kp*(theta1 - r1) - kd*theta1_dot + gravity(theta1)",
                           "-kp*(theta2 - r2) - kd*theta2_dot + gravity(theta2)", integrator),
                   "pd.yaml");
    Data data(s.model);
    evaluate(s.model, data, 0.5);
    EXPECT_GT(std::abs(data.q[0].v - 0.7), 1e-2) << integrator;  // still on its way
    evaluate(s.model, data, 12.0);
    EXPECT_NEAR(data.q[0].v, 0.7, 1e-6) << integrator;
    EXPECT_NEAR(data.q[1].v, -0.4, 1e-6) << integrator;
    EXPECT_NEAR(data.q[0].d, 0.0, 1e-6) << integrator;
    // Without the compensation the arm sags below the set point under its weight.
    const Scene p = parseScene(twoLink("-kp*(theta1 - r1) - kd*theta1_dot",
                                       "-kp*(theta2 - r2) - kd*theta2_dot", integrator),
                               "p.yaml");
    Data pd(p.model);
    evaluate(p.model, pd, 12.0);
    EXPECT_LT(pd.q[0].v, 0.7 - 0.05) << integrator;
  }
}

// Started on the reference, the closed loop e'' + kd e' + kp e = 0 keeps e = 0 up to the
// integration error: O(h^4) for RK4, O(h) for semi-implicit Euler.
TEST(ForceLaw, ComputedTorqueTracksTheReferenceToTheIntegratorTolerance) {
  const std::string r1 = "0.3 + 0.5*sin(w*t)", r2 = "0.2 - 0.5*t + 0.3*cos(2*t) - 0.3";
  const std::string ct1 = "computed_torque(theta1, kp, kd, " + r1 + ", " + r2 + ")";
  const std::string ct2 = "computed_torque(theta2, kp, kd, " + r1 + ", " + r2 + ")";
  for (const auto& [integrator, tolerance] :
       {std::pair<std::string, double>{"rk4", 1e-10}, {"semi_implicit_euler", 1e-3}}) {
    // theta1 starts at r1(0) = 0.3 with r1'(0) = 0.65, theta2 at r2(0) = 0.2 with r2'(0) = -0.5.
    const Scene s = parseScene(twoLink(ct1, ct2, integrator, "0.3, rate: 0.65"), "ct.yaml");
    Data data(s.model);
    double worst = 0.0;
    for (double t = 0.0; t <= 6.0; t += 0.1) {
      evaluate(s.model, data, t);
      const double e1 = data.q[0].v - (0.3 + 0.5 * std::sin(1.3 * t));
      const double e2 = data.q[1].v - (0.2 - 0.5 * t + 0.3 * std::cos(2 * t) - 0.3);
      worst = std::max({worst, std::abs(e1), std::abs(e2)});
    }
    EXPECT_LT(worst, tolerance) << integrator;
    EXPECT_GT(worst, 0.0) << integrator;
  }
  // Started off the reference, the error decays like exp(-kd t / 2) (kp = 40, kd = 12: critical
  // damping is kd = 2 sqrt(kp) = 12.6).
  const Scene off = parseScene(twoLink(ct1, ct2, "rk4", "0.6"), "ct.yaml");
  Data data(off.model);
  evaluate(off.model, data, 4.0);
  EXPECT_NEAR(data.q[0].v, 0.3 + 0.5 * std::sin(1.3 * 4.0), 1e-6);
}

// kinviz eval reports tau = RNEA(q, q̇, q̈) + d q̇ at the evaluated state: for a simulated
// coordinate that is its force law there.
TEST(ForceLaw, TorqueOfTheMotionEqualsTheLawAtTheEvaluatedState) {
  const Scene s = parseScene(twoLink("-kp*(theta1 - r1) - kd*theta1_dot + gravity(theta1) + sin(t)",
                                     "computed_torque(theta2, kp, kd, r1, r2*cos(t))"),
                             "eval.yaml");
  Data data(s.model);
  DynamicsData dd(s.model);
  ForceLawState state(s.model);
  for (const double t : {0.0, 0.35, 2.0}) {
    evaluate(s.model, data, t);
    Eigen::VectorXd q(2), qd(2), qdd(2);
    for (int i = 0; i < 2; ++i) q(i) = data.q[i].v, qd(i) = data.q[i].d, qdd(i) = data.q[i].dd;
    const Eigen::VectorXd tau = rnea(s.model, dd, q, qd, qdd);
    state.set(q, qd, Eigen::VectorXd::Zero(2));
    EXPECT_NEAR(tau(0), state.force(*s.model.coordinates[0].force, t), 1e-9) << t;
    EXPECT_NEAR(tau(1), state.force(*s.model.coordinates[1].force, t), 1e-9) << t;
  }
}

// A pendulum on a scripted cart: computed torque includes the cart's scripted acceleration
// (RNEA at the commanded and the scripted accelerations), so it still tracks exactly.
TEST(ForceLaw, ComputedTorqueOnAScriptedPivotTracks) {
  const Scene s = parseScene(R"yaml(
parameters: {m: 1.5, l: 0.7}
frames:
  - name: cart
    joint: {type: prismatic, axis: x, coordinate: x, motion: "0.3*sin(2*t)"}
  - name: arm
    parent: cart
    joint: {type: revolute, coordinate: theta, motion: {simulate: -1.0, rate: 0.5,
            force: "computed_torque(theta, 30, 11, -1 + 0.5*t)"}}
    inertia: {mass: m, com: [l, 0, 0], tensor: [0.01, 0.04, 0.04]}
)yaml",
                             "cart.yaml");
  Data data(s.model);
  for (const double t : {1.0, 3.0}) {
    evaluate(s.model, data, t);
    EXPECT_NEAR(data.q[1].v, -1.0 + 0.5 * t, 1e-10) << t;
  }
}

// four_bar_dynamics with its crank's motion {simulate: ...} replaced by `motion`.
std::string fourBar(const std::string& motion) {
  std::ifstream in(std::string(KINVIZ_SOURCE_DIR) + "/assets/scenes/four_bar_dynamics.yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  const std::string sim = "motion: {simulate: 0.6, rate: 0}";
  text.replace(text.find(sim), sim.size(), "motion: " + motion);
  return text;
}

// With loops the functions are those of the reduced equations in the free coordinate theta2
// (loop_inverse_dynamics.hpp), at the evaluated states of a simulated run.
TEST(ForceLaw, OnLoopsTheFunctionsAreThoseOfTheReducedEquations) {
  const Scene s = parseScene(
      fourBar("{simulate: 0.6, rate: 0, force: \"-0.5*theta2_dot + 0.3*gravity(theta2)\"}"),
      "four_bar.yaml");
  const Model& m = s.model;
  Data data(m);
  DynamicsData dd(m);
  ForceLawState state(m);
  const Expression g = law(s, "gravity(theta2)"), h = law(s, "bias(theta2)"),
                   M = law(s, "mass(theta2, theta2)"), Mu = law(s, "mass_times(theta2, 1.7)"),
                   ct = law(s, "computed_torque(theta2, 40, 12, 0.6 + 0.3*sin(2*t))");
  for (const double t : {0.0, 0.9, 2.3}) {
    evaluate(m, data, t);
    Eigen::VectorXd q(3), qd(3), qdd(3);
    for (int i = 0; i < 3; ++i) q(i) = data.q[i].v, qd(i) = data.q[i].d, qdd(i) = data.q[i].dd;
    const LoopInverseDynamics r = loopInverseDynamics(m, data, dd);
    state.set(q, qd, Eigen::VectorXd::Zero(3));
    // gravity: G^T g(q), the reduced bias at rest.
    EXPECT_NEAR(state.force(g, t), r.G.col(0).dot(gravityForces(m, dd, q)), 1e-12);
    EXPECT_NEAR(state.force(h, t), r.bias(0), 1e-12);
    EXPECT_NEAR(state.force(M, t), r.M(0, 0), 1e-12);
    EXPECT_NEAR(state.force(Mu, t), 1.7 * r.M(0, 0), 1e-12);
    const double e = 0.6 + 0.3 * std::sin(2 * t) - q(0), ed = 0.6 * std::cos(2 * t) - qd(0);
    const double udd = -1.2 * std::sin(2 * t) + 12 * ed + 40 * e;
    EXPECT_NEAR(state.force(ct, t), r.M(0, 0) * udd + r.bias(0), 1e-9);
    // kinviz eval's tau of the simulated crank is its law, the loop's forces included.
    EXPECT_NEAR(r.tau(0), state.force(*m.coordinates[0].force, t), 1e-9) << t;
  }
}

// Computed torque cancels the loop's dynamics too: the crank follows its reference to the
// integrator's error (the tree's law, without the loop's forces, would miss it by far).
TEST(ForceLaw, ComputedTorqueOnAFourBarTracksTheReference) {
  const Scene s = parseScene(fourBar("{simulate: 0.6, rate: 0.6, force: \"computed_torque(theta2, "
                                     "40, 12, 0.6 + 0.3*sin(2*t))\"}"),
                             "four_bar.yaml");
  Data data(s.model);
  double worst = 0.0;
  for (double t = 0.0; t <= 4.0; t += 0.1) {
    evaluate(s.model, data, t);
    worst = std::max(worst, std::abs(data.q[0].v - (0.6 + 0.3 * std::sin(2 * t))));
  }
  EXPECT_LT(worst, 1e-9);
  std::printf("four-bar computed torque over 4 s: |e| <= %.1e rad\n", worst);
}

void expectError(const std::string& yaml, int line, int column, const std::string& part) {
  try {
    parseScene(yaml, "test.yaml");
    ADD_FAILURE() << "no SceneError for " << part;
  } catch (const SceneError& e) {
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.column(), column) << e.what();
    EXPECT_NE(e.message().find(part), std::string::npos) << e.what();
  }
}

TEST(ForceLaw, ErrorsPointIntoTheExpression) {
  // The force of theta1 is on line 6, its text starts at column 81 (after the opening quote).
  const auto at = [](const std::string& tau) { return twoLink(tau, "0"); };
  expectError(at("-kp*theta3"), 6, 85, "unknown name 'theta3' (did you mean 'theta1'?)");
  expectError(at("theta1_dt"), 6, 81, "unknown name 'theta1_dt' (did you mean 'theta1_dot'?)");
  expectError(at("gravity(theta1, theta2)"), 6, 81,
              "function 'gravity' takes 1 argument, got 2; expected gravity(coordinate)");
  expectError(at("gravity(theta)"), 6, 89,
              "'theta' is not a coordinate (argument 1 of "
              "gravity(coordinate)) (did you mean 'theta1'?)");
  expectError(at("gravity(2)"), 6, 89, "expected a coordinate name as argument 1");
  expectError(at("mass_times(theta1, 1)"), 6, 81,
              "takes 3 arguments, got 2; expected mass_times(coordinate, u...) with u one per "
              "simulated coordinate: theta1, theta2");
  expectError(at("computed_torque(theta1, kp, kd, theta1, 0)"), 6, 113,
              "argument 4 of computed_torque(coordinate, kp, kd, reference...) with a reference "
              "of t one per simulated coordinate: theta1, theta2 must depend on t and the "
              "parameters only");
  expectError(at("gravty(theta1)"), 6, 81, "unknown function 'gravty' (did you mean 'gravity'?)");
  // A parameter named like a coordinate is ambiguous in a force law.
  expectError(R"yaml(
parameters: {x: 1}
frames:
  - name: A
    joint: {type: revolute, coordinate: x, motion: {simulate: 0, force: "-x"}}
    inertia: {mass: 1, com: [1, 0, 0]}
)yaml",
              5, 75, "'x' is both a scene parameter and a coordinate");
  // With loops, the dynamics functions take the coordinates the loops leave free.
  const std::string fb =
      fourBar("{simulate: 0.6, rate: 0, force: \"mass_times(theta3, 1) + gravity(theta2)\"}");
  try {
    parseScene(fb, "fb.yaml");
    ADD_FAILURE() << "no SceneError for a solved coordinate";
  } catch (const SceneError& e) {
    EXPECT_NE(e.message().find("'theta3' is not a free coordinate (one the loops do not solve) "
                               "(argument 1 of mass_times"),
              std::string::npos)
        << e.what();
    // At theta3 inside the force law's text.
    const std::size_t at = fb.find("theta3, 1)");
    const std::size_t bol = fb.rfind('\n', at) + 1;
    EXPECT_EQ(e.column(), int(at - bol) + 1) << e.what();
    EXPECT_EQ(e.line(), int(std::count(fb.begin(), fb.begin() + long(at), '\n')) + 1);
  }
}

}  // namespace
}  // namespace kinviz
