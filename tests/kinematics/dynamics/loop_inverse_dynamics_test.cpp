// The dynamics of loop scenes at an evaluated state: the loop reactions (the KKT multipliers)
// against statics and Newton-Euler of single links, and the equations of motion reduced to the
// independent coordinates against the four-bar's one-degree-of-freedom Lagrange equation.
#include "kinematics/dynamics/loop_inverse_dynamics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "kinematics/dynamics/crba.hpp"
#include "kinematics/dynamics/loop_dynamics.hpp"
#include "kinematics/dynamics/rnea.hpp"
#include "kinematics/multibody/evaluate.hpp"
#include "kinematics/multibody/forward_kinematics.hpp"
#include "kinematics/scene/scene.hpp"
#include "tests/kinematics/reduced_four_bar.hpp"
#include "tests/kinematics/slider_crank_scene.hpp"

namespace kinviz {
namespace {

std::string assetText(const std::string& name) {
  std::ifstream in(std::string(KINVIZ_SOURCE_DIR) + "/assets/scenes/" + name + ".yaml");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void replace(std::string& text, const std::string& what, const std::string& with) {
  const std::size_t at = text.find(what);
  ASSERT_NE(at, std::string::npos) << what;
  text.replace(at, what.size(), with);
}

// four_bar_dynamics with its crank scripted by `motion` instead of simulated, and the solved
// angles' initial guesses from the closed-form position analysis at `theta2`.
Scene scriptedFourBar(const std::string& motion, double theta2 = 0.6) {
  std::string text = assetText("four_bar_dynamics");
  replace(text, "motion: {simulate: 0.6, rate: 0}", "motion: \"" + motion + "\"");
  const Eigen::Vector3d q = ReducedFourBar().q(theta2);
  replace(text, "{solve: -0.008}", "{solve: " + std::to_string(q(1)) + "}");
  replace(text, "{solve: 1.369}", "{solve: " + std::to_string(q(2)) + "}");
  return parseScene(text, "four_bar_scripted");
}

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

// The mass and centre of mass (in I) of the body on frame `name`.
struct Body {
  double m;
  Eigen::Vector2d C;
};
Body body(const Model& m, const Data& data, const std::string& name) {
  const int f = m.frameIndex(name);
  const SpatialInertia& I = m.nodes[std::size_t(m.frames[std::size_t(f)].node)].inertia;
  const NodeState s = frameState(m, data, f);
  const Eigen::Vector3d C = s.I_r_ON + s.R_IN * I.centreOfMass();
  return {I.mass(), C.head<2>()};
}

// Held still against gravity, the four-bar's reaction at C follows from the moments about the
// pins: the coupler (3) about B and the rocker (4) about D, with F the force of 4 on 3 at C:
//   (C - B) x F + (C3 - B) x m3 g = 0,    (C - D) x (-F) + (C4 - D) x m4 g = 0
// and the crank torque from the crank's moment about A: tau2 + B x (F + m3 g) + C2 x m2 g = 0.
TEST(LoopInverseDynamics, FourBarHeldStillMatchesStatics) {
  for (const double th2 : {0.6, 1.4, 2.5, -0.7}) {
    const Scene s = scriptedFourBar(std::to_string(th2), th2);
    const Model& m = s.model;
    Data data(m);
    evaluate(m, data, 0.0);
    ReducedFourBar red;
    if (std::abs(std::remainder(red.q(th2)(2) - data.q[2].v, 2 * M_PI)) > 1e-6) red.branch = -1.0;
    const Eigen::Vector2d A(0, 0), B(red.a * std::cos(th2), red.a * std::sin(th2)), C = red.C(th2),
                                                                                    D(red.d, 0);
    const Eigen::Vector2d g = m.gravity.head<2>();
    const Body b2 = body(m, data, "crank"), b3 = body(m, data, "coupler"),
               b4 = body(m, data, "rocker");
    // (C-B) x F = -(C3-B) x m3 g ; (C-D) x F = (C4-D) x m4 g, linear in F = (Fx, Fy).
    Eigen::Matrix2d K;
    K << -(C - B).y(), (C - B).x(), -(C - D).y(), (C - D).x();
    const Eigen::Vector2d rhs(-cross(b3.C - B, b3.m * g), cross(b4.C - D, b4.m * g));
    const Eigen::Vector2d F = K.inverse() * rhs;
    const double tau2 = -cross(B - A, F + b3.m * g) - cross(b2.C - A, b2.m * g);

    DynamicsData dd(m);
    const LoopInverseDynamics r = loopInverseDynamics(m, data, dd);
    ASSERT_FALSE(r.singular);
    ASSERT_EQ(r.I_F_a.size(), 1u);
    EXPECT_NEAR(r.I_r_a[0].x(), C.x(), 1e-9);
    EXPECT_NEAR(r.I_r_a[0].y(), C.y(), 1e-9);
    EXPECT_NEAR(r.I_F_a[0].x(), F.x(), 1e-9) << "theta2 = " << th2;
    EXPECT_NEAR(r.I_F_a[0].y(), F.y(), 1e-9) << "theta2 = " << th2;
    EXPECT_EQ(r.I_F_a[0].z(), 0.0);
    ASSERT_EQ(r.independent, std::vector<int>{0});
    EXPECT_NEAR(r.tau(0), tau2, 1e-9) << "theta2 = " << th2;
    EXPECT_NEAR(r.bias(0), tau2, 1e-9);  // at rest: the reduced gravity force
  }
}

// The slider-crank with mass (slider_crank_scene.hpp), its crank turning at a constant rate. The
// slider (mass m_s, frictionless along x) is accelerated only by the rod: the force F of the
// slider on the rod at B has F_x = -m_s s''. Euler's law of the rod about its centre of mass G,
// with the crank's pin force F_A = m_r (a_G - g) - F at A:
//   I_G alpha = (A - G) x F_A + (B - G) x F,
// gives F_y.
const std::string kSliderCrank = sliderCrankScene("\"0.4 + 2*t\"", "time: {start: 0, end: 3}\n");

TEST(LoopInverseDynamics, SliderCrankReactionFollowsNewtonEulerOfTheRod) {
  const Scene s = parseScene(kSliderCrank, "slider_crank_dynamics");
  const Model& m = s.model;
  Data data(m);
  DynamicsData dd(m);
  const int rod = m.frameIndex("rod");
  const SpatialInertia& Ir = m.nodes[std::size_t(m.frames[std::size_t(rod)].node)].inertia;
  const double ms =
      m.nodes[std::size_t(m.frames[std::size_t(m.frameIndex("slider"))].node)].inertia.mass();
  for (double t = 0.0; t < 3.0; t += 0.29) {
    evaluate(m, data, t);
    const NodeState rs = frameState(m, data, rod);
    const PointState G = pointState(m, data, rod, Ir.centreOfMass());
    const Eigen::Vector2d A = rs.I_r_ON.head<2>();
    const Eigen::Vector2d B = pointState(m, data, rod, Eigen::Vector3d(1.0, 0, 0)).I_r_OP.head<2>();
    const Eigen::Vector2d aG = G.I_a_P.head<2>(), g = m.gravity.head<2>();
    const double alpha = rs.I_alpha_IN.z(), IG = Ir.rotationalInertia()(2, 2);
    const double mr = Ir.mass();
    const double Fx = -ms * data.q[2].dd;
    // I_G alpha = (A-G) x (m_r (a_G - g) - F) + (B-G) x F = (A-G) x m_r(a_G - g) + (B-A) x F
    //   (B-A) x F = (B-A).x Fy - (B-A).y Fx
    const Eigen::Vector2d Gp = G.I_r_OP.head<2>();
    const double Fy = (IG * alpha - cross(A - Gp, mr * (aG - g)) + (B - A).y() * Fx) / (B - A).x();
    const LoopInverseDynamics r = loopInverseDynamics(m, data, dd);
    ASSERT_FALSE(r.singular);
    EXPECT_NEAR(r.I_F_a[0].x(), Fx, 1e-9 * (1 + std::abs(Fx))) << "t = " << t;
    EXPECT_NEAR(r.I_F_a[0].y(), Fy, 1e-9 * (1 + std::abs(Fy))) << "t = " << t;
  }
}

// The reduced quantities of a scripted four-bar against Lagrange's equation in theta2.
TEST(LoopInverseDynamics, FourBarReducesToItsOneDegreeOfFreedomLagrangeEquation) {
  const Scene s = scriptedFourBar("0.6 + 0.9*sin(1.7*t)");
  const Model& m = s.model;
  Data data(m);
  evaluate(m, data, 0.0);
  ReducedFourBar red;
  if (std::abs(std::remainder(red.q(data.q[0].v)(2) - data.q[2].v, 2 * M_PI)) > 1e-6)
    red.branch = -1.0;
  DynamicsData dd(m);
  const auto reducedMass = [&](double th2) {
    const Eigen::Vector3d G = red.G(th2);
    return G.dot(crba(m, dd, red.q(th2)) * G);
  };
  double worst = 0.0;
  for (double t = 0.0; t <= 4.0; t += 0.23) {
    evaluate(m, data, t);
    const double th2 = data.q[0].v, w = data.q[0].d, wd = data.q[0].dd;
    const Eigen::Vector3d q(data.q[0].v, data.q[1].v, data.q[2].v);
    const Eigen::Vector3d G = red.G(th2);
    const double e = 1e-3;
    const double mass = reducedMass(th2);
    const double dmass = (reducedMass(th2 - 2 * e) - 8 * reducedMass(th2 - e) +
                          8 * reducedMass(th2 + e) - reducedMass(th2 + 2 * e)) /
                         (12 * e);
    const double bias = 0.5 * dmass * w * w + G.dot(gravityForces(m, dd, q));
    const LoopInverseDynamics r = loopInverseDynamics(m, data, dd);
    ASSERT_EQ(r.M.rows(), 1);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(r.G(i, 0), G(i), 1e-7);
    const auto rel = [](double x, double y) { return std::abs(x - y) / (1 + std::abs(y)); };
    worst = std::max(
        {worst, rel(r.M(0, 0), mass), rel(r.bias(0), bias), rel(r.tau(0), mass * wd + bias)});
  }
  EXPECT_LT(worst, 1e-7);  // the finite differences' error
  std::printf("scripted four-bar's reduced M, h, tau against Lagrange: %.1e relative\n", worst);
}

// Simulated and unforced: the reduced force on theta2 is its (zero) force law, and the
// multipliers are those of the simulation's own KKT system over all three coordinates.
TEST(LoopInverseDynamics, SimulatedFourBarAgreesWithTheSimulationsKktSolve) {
  const Scene s =
      loadSceneFile(std::string(KINVIZ_SOURCE_DIR) + "/assets/scenes/four_bar_dynamics.yaml");
  const Model& m = s.model;
  Data data(m);
  DynamicsData dd(m);
  for (const double t : {0.0, 1.1, 2.7, 5.3}) {
    evaluate(m, data, t);
    const LoopInverseDynamics r = loopInverseDynamics(m, data, dd);
    EXPECT_NEAR(r.tau(0), 0.0, 1e-9) << "t = " << t;
    // The simulation's system: f = every coordinate, tau_f = 0.
    Eigen::VectorXd q(3), qd(3);
    for (int i = 0; i < 3; ++i) q(i) = data.q[std::size_t(i)].v, qd(i) = data.q[std::size_t(i)].d;
    LoopDynamics loops(m, {0, 1, 2});
    loops.evaluate(q, qd, Eigen::VectorXd::Zero(3));
    const Eigen::VectorXd h = rnea(m, dd, q, qd, Eigen::VectorXd::Zero(3));
    const Eigen::MatrixXd M = crba(m, dd, q);
    const Eigen::VectorXd qdd = loops.accelerations(M, -h);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(qdd(i), data.q[std::size_t(i)].dd, 1e-9);
    for (int k = 0; k < 2; ++k)
      EXPECT_NEAR(r.lambda(k), loops.lambda(k), 1e-9 * (1 + std::abs(loops.lambda(k))));
  }
}

}  // namespace
}  // namespace kinviz
