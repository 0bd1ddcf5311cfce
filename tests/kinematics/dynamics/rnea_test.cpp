// Recursive Newton-Euler inverse dynamics against the Euler-Lagrange equations of L = T - V
// (finite differences of the energies from the forward kinematics, as an oracle only), against
// the seed's two-link planar manipulator in closed form, and against Newton's law for the whole
// tree (the force of the ground on the roots is m (a_C - g)).
#include "kinematics/dynamics/rnea.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "kinematics/algorithm/centre_of_mass.hpp"
#include "kinematics/algorithm/energy.hpp"
#include "kinematics/multibody/evaluate.hpp"
#include "tests/eigen_near.hpp"
#include "tests/kinematics/random_tree.hpp"

namespace kinviz {
namespace {

using testing::randomState;
using testing::randomTree;

// L(q, qd) = T - V from the forward kinematics in I (independent of the body-frame recursion).
double lagrangian(const Model& m, Data& data, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  for (std::size_t k = 0; k < m.coordinates.size(); ++k)
    data.q[k] = {q(Eigen::Index(k)), qd(Eigen::Index(k)), 0.0};
  forwardKinematics(m, data);
  const Energy e = mechanicalEnergy(m, data);
  return e.kinetic - e.potential;
}

// Fourth-order central difference of f at 0 with step h.
template <typename F>
double derivative(F f, double h) {
  return (8.0 * (f(h) - f(-h)) - (f(2.0 * h) - f(-2.0 * h))) / (12.0 * h);
}

// tau_i = d/dt (dL/dqd_i) - dL/dq_i along q(s) = q + qd s + qdd s^2 / 2. dL/dqd_i is exact by a
// central difference of any step, since L is quadratic in qd.
Eigen::VectorXd eulerLagrange(const Model& m, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                              const Eigen::VectorXd& qdd) {
  Data data(m);
  const Eigen::Index n = q.size();
  Eigen::VectorXd tau(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::VectorXd e = Eigen::VectorXd::Unit(n, i);
    const auto momentum = [&](double s) {
      const Eigen::VectorXd qs = q + s * qd + 0.5 * s * s * qdd, qds = qd + s * qdd;
      return 0.5 * (lagrangian(m, data, qs, qds + e) - lagrangian(m, data, qs, qds - e));
    };
    const auto along = [&](double s) { return lagrangian(m, data, q + s * e, qd); };
    tau(i) = derivative(momentum, 1e-3) - derivative(along, 1e-3);
  }
  return tau;
}

TEST(Rnea, EulerLagrangeOnRandomTrees) {
  std::mt19937 rng(21);
  for (int trial = 0; trial < 60; ++trial) {
    const Model m = randomTree(rng, 1 + trial % 9);
    DynamicsData data(m);
    const Eigen::VectorXd q = randomState(rng, m, 3.0), qd = randomState(rng, m, 1.5),
                          qdd = randomState(rng, m, 2.0);
    const Eigen::VectorXd tau = rnea(m, data, q, qd, qdd);
    const Eigen::VectorXd oracle = eulerLagrange(m, q, qd, qdd);
    EXPECT_EIGEN_NEAR(tau, oracle, 1e-8 * std::max(1.0, oracle.lpNorm<Eigen::Infinity>()))
        << "trial " << trial;
  }
}

// The seed's two-link planar manipulator: links of lengths a1, a2 turning about e3, with masses
// m1, m2, centres of mass at l1, l2 along each link and moments of inertia I1, I2 about them
// (about e3); gravity -g e2.
struct TwoLink {
  double a1 = 1.0, m1 = 2.0, m2 = 1.5, l1 = 0.45, l2 = 0.35, I1 = 0.2, I2 = 0.08, g = 9.81;

  Model model() const {
    Model m;
    m.coordinates.resize(2);
    m.coordinates[0].name = "theta1";
    m.coordinates[1].name = "theta2";
    Node link1, link2;
    link1.joint = link2.joint = AxisJoint::Revolute;
    link1.coordinate = 0;
    link2.coordinate = 1;
    link2.parent = 0;
    link2.r_placement = Eigen::Vector3d(a1, 0, 0);
    link1.inertia =
        SpatialInertia(m1, Eigen::Vector3d(l1, 0, 0), Eigen::Vector3d(0.01, I1, I1).asDiagonal());
    link2.inertia =
        SpatialInertia(m2, Eigen::Vector3d(l2, 0, 0), Eigen::Vector3d(0.01, I2, I2).asDiagonal());
    m.nodes = {link1, link2};
    m.gravity = Eigen::Vector3d(0, -g, 0);
    return m;
  }

  // Lagrange's equations in closed form: M(theta) theta'' + C(theta, theta') theta' + G = tau.
  Eigen::Vector2d torques(const Eigen::Vector2d& th, const Eigen::Vector2d& thd,
                          const Eigen::Vector2d& thdd) const {
    const double c1 = std::cos(th(0)), c2 = std::cos(th(1)), s2 = std::sin(th(1));
    const double c12 = std::cos(th(0) + th(1));
    const double M11 = m1 * l1 * l1 + I1 + m2 * (a1 * a1 + l2 * l2 + 2.0 * a1 * l2 * c2) + I2;
    const double M12 = m2 * (l2 * l2 + a1 * l2 * c2) + I2;
    const double M22 = m2 * l2 * l2 + I2;
    const double hh = m2 * a1 * l2 * s2;
    const double C1 = -hh * (2.0 * thd(0) * thd(1) + thd(1) * thd(1));
    const double C2 = hh * thd(0) * thd(0);
    const double G1 = (m1 * l1 + m2 * a1) * g * c1 + m2 * l2 * g * c12;
    const double G2 = m2 * l2 * g * c12;
    return {M11 * thdd(0) + M12 * thdd(1) + C1 + G1, M12 * thdd(0) + M22 * thdd(1) + C2 + G2};
  }
};

TEST(Rnea, TwoLinkManipulatorInClosedForm) {
  const TwoLink arm;
  const Model m = arm.model();
  DynamicsData data(m);
  std::mt19937 rng(2);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Vector2d th = testing::randomVector(rng, 3.0).head<2>();
    const Eigen::Vector2d thd = testing::randomVector(rng, 2.0).head<2>();
    const Eigen::Vector2d thdd = testing::randomVector(rng, 4.0).head<2>();
    EXPECT_EIGEN_NEAR(rnea(m, data, th, thd, thdd), arm.torques(th, thd, thdd), 1e-12);
  }
}

TEST(Rnea, OneLinkHoldsItsWeight) {
  // The seed's one-link manipulator held at theta1 against gravity: tau = m g l cos(theta1).
  Model m;
  m.coordinates.resize(1);
  Node link;
  link.joint = AxisJoint::Revolute;
  link.coordinate = 0;
  link.inertia = SpatialInertia(3.0, Eigen::Vector3d(0.5, 0, 0), Eigen::Matrix3d::Identity());
  m.nodes.push_back(link);
  m.gravity = Eigen::Vector3d(0, -9.81, 0);
  DynamicsData data(m);
  for (double th : {-2.0, -0.4, 0.0, 0.7, 1.9}) {
    EXPECT_NEAR(gravityForces(m, data, Eigen::VectorXd::Constant(1, th))(0),
                3.0 * 9.81 * 0.5 * std::cos(th), 1e-13);
  }
}

TEST(Rnea, GroundForceIsNewtonsLawForTheWholeTree) {
  std::mt19937 rng(31);
  for (int trial = 0; trial < 100; ++trial) {
    const Model m = testing::withoutGroundedMass(randomTree(rng, 1 + trial % 12));
    DynamicsData ddata(m);
    const Eigen::VectorXd q = randomState(rng, m, 3.0), qd = randomState(rng, m, 2.0),
                          qdd = randomState(rng, m, 3.0);
    rnea(m, ddata, q, qd, qdd);
    Eigen::Vector3d ground = Eigen::Vector3d::Zero();  // force of I on the roots, in I
    for (std::size_t i = 0; i < ddata.bodies.size(); ++i)
      if (ddata.bodies[i].parent < 0) ground += ddata.X[i].toParent(ddata.f[i]).linear();
    Data data(m);
    for (std::size_t k = 0; k < m.coordinates.size(); ++k)
      data.q[k] = {q(Eigen::Index(k)), qd(Eigen::Index(k)), qdd(Eigen::Index(k))};
    forwardKinematics(m, data);
    const CentreOfMass com = centreOfMass(m, data);
    const Eigen::Vector3d expected = com.mass * (com.I_a_C - m.gravity);
    EXPECT_EIGEN_NEAR(ground, expected, 1e-11 * std::max(1.0, expected.norm()))
        << "trial " << trial;
  }
}

}  // namespace
}  // namespace kinviz
