// The fixed-step integrators (kinematics/dynamics/fixed_step.hpp) on the equations of motion
//   M(q) qdd + h(q, qd) = tau(t, q, qd) - D qd     (accelerations from aba, as a simulation has)
// the period of a small-amplitude pendulum, energy conserved by unforced, undamped motion (drift
// bounds per integrator and step, as stated in docs/dynamics.md), energy lost to damping, and a
// PD law with gravity compensation.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

#include "kinematics/algorithm/energy.hpp"
#include "kinematics/dynamics/aba.hpp"
#include "kinematics/dynamics/fixed_step.hpp"
#include "kinematics/dynamics/rnea.hpp"
#include "kinematics/multibody/evaluate.hpp"

namespace kinviz {
namespace {

// Generalized coordinates and their rates, indexed like model.coordinates.
struct MechanicalState {
  Eigen::VectorXd q;
  Eigen::VectorXd qd;
};

// tau(t, q, qd): the applied joint forces, written into `tau` (sized like q).
using JointForceLaw = std::function<void(double t, const Eigen::VectorXd& q,
                                         const Eigen::VectorXd& qd, Eigen::VectorXd& tau)>;

// Advances `s` from t to t + h: qdd from aba with tau(t, q, qd) - D qd (no law: no force).
void stepDynamics(const Model& model, DynamicsData& data, Integrator integrator,
                  const JointForceLaw& law, double t, double h, MechanicalState& s) {
  const auto a = [&](double time, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
    Eigen::VectorXd tau = Eigen::VectorXd::Zero(q.size());
    if (law) law(time, q, qd, tau);
    for (std::size_t i = 0; i < model.coordinates.size(); ++i)
      tau(Eigen::Index(i)) -= model.coordinates[i].damping * qd(Eigen::Index(i));
    return aba(model, data, q, qd, tau);
  };
  if (integrator == Integrator::SemiImplicitEuler)
    semiImplicitEulerStep(a, t, s.q, s.qd, h);
  else
    rk4StepSecondOrder(a, t, s.q, s.qd, h);
}

// A chain of revolute links about z in the xy plane, gravity -y; link k of length a, mass m,
// centre of mass at l along it and moment of inertia Izz about it.
Model planarChain(int links, double a = 1.0, double m = 1.0, double l = 0.5, double Izz = 0.05) {
  Model model;
  model.coordinates.resize(links);
  for (int k = 0; k < links; ++k) {
    model.coordinates[k].name = "theta" + std::to_string(k + 1);
    Node n;
    n.joint = AxisJoint::Revolute;
    n.coordinate = k;
    n.parent = k - 1;
    if (k > 0) n.r_placement = Eigen::Vector3d(a, 0, 0);
    n.inertia = SpatialInertia(m, Eigen::Vector3d(l, 0, 0),
                               Eigen::Vector3d(Izz / 2, Izz, Izz).asDiagonal());
    model.nodes.push_back(n);
  }
  model.gravity = Eigen::Vector3d(0, -9.81, 0);
  return model;
}

double energyAt(const Model& m, const MechanicalState& s) {
  Data data(m);
  for (std::size_t k = 0; k < m.coordinates.size(); ++k)
    data.q[k] = {s.q(Eigen::Index(k)), s.qd(Eigen::Index(k)), 0.0};
  forwardKinematics(m, data);
  return mechanicalEnergy(m, data).total();
}

TEST(DynamicsStep, SmallAmplitudePendulumPeriod) {
  const double l = 0.8, mass = 1.3, Izz = 0.01, g = 9.81, amplitude = 0.01;
  const Model m = planarChain(1, 1.0, mass, l, Izz);
  DynamicsData data(m);
  // T = 2 pi sqrt(I_O / (m g l)) (1 + amplitude^2 / 16 + ...), I_O = Izz + m l^2.
  const double T0 = 2.0 * std::numbers::pi * std::sqrt((Izz + mass * l * l) / (mass * g * l));
  const double expected = T0 * (1.0 + amplitude * amplitude / 16.0);
  const double hanging = -std::numbers::pi / 2.0;
  MechanicalState s{Eigen::VectorXd::Constant(1, hanging + amplitude), Eigen::VectorXd::Zero(1)};
  const double h = 1e-3;
  std::vector<double> crossings;  // upward passes through the hanging position
  for (int k = 0; crossings.size() < 11; ++k) {
    const double before = s.q(0) - hanging;
    stepDynamics(m, data, Integrator::Rk4, {}, k * h, h, s);
    const double after = s.q(0) - hanging;
    if (before < 0.0 && after >= 0.0) crossings.push_back((k + before / (before - after)) * h);
    ASSERT_LT(k, 100000);
  }
  const double period = (crossings.back() - crossings.front()) / 10.0;
  EXPECT_NEAR(period, expected, 1e-8 * expected);
  EXPECT_GT(std::abs(period - T0), 1e-6 * T0);  // the amplitude correction is resolved
}

// Max |E(t) - E(0)| / |E(0)| over `seconds` of an unforced, undamped chain from (q, qd).
double energyDrift(const Model& m, Integrator integrator, double h, double seconds,
                   const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  DynamicsData data(m);
  MechanicalState s{q, qd};
  const double E0 = energyAt(m, s);
  double worst = 0.0;
  const int steps = int(std::lround(seconds / h));
  for (int k = 0; k < steps; ++k) {
    stepDynamics(m, data, integrator, {}, k * h, h, s);
    worst = std::max(worst, std::abs(energyAt(m, s) - E0) / std::abs(E0));
  }
  return worst;
}

TEST(DynamicsStep, Rk4ConservesEnergy) {
  const Model m = planarChain(2);
  // A swinging double pendulum (measured: 3e-12 and 2e-7) ...
  const Eigen::Vector2d q(-1.2, 0.4), qd(0.5, -0.5);
  EXPECT_LT(energyDrift(m, Integrator::Rk4, 1e-3, 20.0, q, qd), 1e-10);
  EXPECT_LT(energyDrift(m, Integrator::Rk4, 1e-2, 20.0, q, qd), 1e-6);
  // ... and a whirling, chaotic one (measured: 3e-8).
  EXPECT_LT(energyDrift(m, Integrator::Rk4, 1e-3, 10.0, Eigen::Vector2d(0.3, 1.1),
                        Eigen::Vector2d(1.5, -2.0)),
            1e-7);
}

TEST(DynamicsStep, SemiImplicitEulerEnergyErrorStaysBoundedForAPendulum) {
  // One link (constant mass matrix: the step is symplectic); 0.5 rad amplitude. Measured: 5e-3
  // at 1 ms and 5e-2 at 10 ms, the same after 5 s and 80 s.
  const Model m = planarChain(1);
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(1, 0.5), qd = Eigen::VectorXd::Zero(1);
  const double shortRun = energyDrift(m, Integrator::SemiImplicitEuler, 1e-3, 5.0, q, qd);
  const double longRun = energyDrift(m, Integrator::SemiImplicitEuler, 1e-3, 80.0, q, qd);
  const double coarse = energyDrift(m, Integrator::SemiImplicitEuler, 1e-2, 5.0, q, qd);
  EXPECT_LT(longRun, 1e-2);
  EXPECT_LT(longRun, 1.01 * shortRun);        // no secular drift
  EXPECT_NEAR(coarse / shortRun, 10.0, 1.0);  // first order in h
}

TEST(DynamicsStep, DampingRemovesEnergy) {
  Model m = planarChain(2);
  m.coordinates[0].damping = 0.3;
  m.coordinates[1].damping = 0.2;
  DynamicsData data(m);
  MechanicalState s{Eigen::Vector2d(0.3, 1.1), Eigen::Vector2d(1.5, -2.0)};
  double E = energyAt(m, s);
  for (int k = 0; k < 2000; ++k) {
    stepDynamics(m, data, Integrator::Rk4, {}, k * 1e-3, 1e-3, s);
    const double next = energyAt(m, s);
    ASSERT_LE(next, E + 1e-12) << "step " << k;
    E = next;
  }
}

TEST(DynamicsStep, PdWithGravityCompensationReachesTheTarget) {
  const Model m = planarChain(2);
  DynamicsData data(m), law_data(m);
  const Eigen::Vector2d target(0.7, -0.4);
  const JointForceLaw pd = [&](double, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                               Eigen::VectorXd& tau) {
    tau = gravityForces(m, law_data, q) + 40.0 * (target - q) - 12.0 * qd;
  };
  MechanicalState s{Eigen::Vector2d(-1.0, 0.5), Eigen::Vector2d::Zero()};
  for (int k = 0; k < 8000; ++k) stepDynamics(m, data, Integrator::Rk4, pd, k * 1e-3, 1e-3, s);
  EXPECT_LT((s.q - target).norm(), 1e-6);
  EXPECT_LT(s.qd.norm(), 1e-5);
}

}  // namespace
}  // namespace kinviz
