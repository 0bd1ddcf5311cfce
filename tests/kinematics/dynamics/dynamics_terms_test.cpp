// The equations of motion split into M qdd, C(q, qd) qd, G(q) and D qd: against Lagrange's
// equations of the seed's two-link planar manipulator in closed form, term by term, and
// tau = M qdd + C qd + G + D qd for random trees.
#include "kinematics/dynamics/dynamics_terms.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "kinematics/multibody/forward_kinematics.hpp"
#include "tests/eigen_near.hpp"
#include "tests/kinematics/random_tree.hpp"

namespace kinviz {
namespace {

TEST(DynamicsTerms, TwoLinkManipulatorTermByTerm) {
  const double a1 = 1.0, m1 = 2.0, m2 = 1.5, l1 = 0.45, l2 = 0.35, I1 = 0.2, I2 = 0.08, g = 9.81;
  Model m;
  m.coordinates.resize(2);
  m.coordinates[0].name = "theta1";
  m.coordinates[1].name = "theta2";
  m.coordinates[1].damping = 0.3;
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
  m.frames.push_back({"I", "I", -1, -1, JointType::Fixed});
  m.gravity = Eigen::Vector3d(0, -g, 0);
  DynamicsData dd(m);
  Data data(m);
  std::mt19937 rng(3);
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::Vector3d th = testing::randomVector(rng, 3.0),
                          thd = testing::randomVector(rng, 2.0),
                          thdd = testing::randomVector(rng, 4.0);
    for (int k = 0; k < 2; ++k) data.q[std::size_t(k)] = {th(k), thd(k), thdd(k)};
    forwardKinematics(m, data);
    const DynamicsTerms t = dynamicsTerms(m, data, dd);
    const double c1 = std::cos(th(0)), c2 = std::cos(th(1)), s2 = std::sin(th(1));
    const double c12 = std::cos(th(0) + th(1));
    Eigen::Matrix2d M;
    M(0, 0) = m1 * l1 * l1 + I1 + m2 * (a1 * a1 + l2 * l2 + 2.0 * a1 * l2 * c2) + I2;
    M(0, 1) = M(1, 0) = m2 * (l2 * l2 + a1 * l2 * c2) + I2;
    M(1, 1) = m2 * l2 * l2 + I2;
    const double h = m2 * a1 * l2 * s2;
    const Eigen::Vector2d C(-h * (2.0 * thd(0) * thd(1) + thd(1) * thd(1)), h * thd(0) * thd(0));
    const Eigen::Vector2d G((m1 * l1 + m2 * a1) * g * c1 + m2 * l2 * g * c12, m2 * l2 * g * c12);
    EXPECT_EIGEN_NEAR(t.M, Eigen::MatrixXd(M), 1e-12);
    EXPECT_EIGEN_NEAR(t.M_qdd, Eigen::VectorXd(M * thdd.head<2>()), 1e-12);
    EXPECT_EIGEN_NEAR(t.C_qd, Eigen::VectorXd(C), 1e-12);
    EXPECT_EIGEN_NEAR(t.G, Eigen::VectorXd(G), 1e-12);
    EXPECT_EIGEN_NEAR(t.D_qd, Eigen::VectorXd(Eigen::Vector2d(0.0, 0.3 * thd(1))), 1e-15);
    EXPECT_EIGEN_NEAR(t.tau, Eigen::VectorXd(M * thdd.head<2>() + C + G + t.D_qd), 1e-12);
  }
}

TEST(DynamicsTerms, TermsSumToTauOnRandomTrees) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 30; ++trial) {
    const Model m = testing::randomTree(rng, 7);
    DynamicsData dd(m);
    Data data(m);
    const Eigen::VectorXd q = testing::randomState(rng, m, 2.0), qd = testing::randomState(rng, m),
                          qdd = testing::randomState(rng, m, 3.0);
    for (std::size_t k = 0; k < m.coordinates.size(); ++k)
      data.q[k] = {q(Eigen::Index(k)), qd(Eigen::Index(k)), qdd(Eigen::Index(k))};
    forwardKinematics(m, data);
    const DynamicsTerms t = dynamicsTerms(m, data, dd);
    const double scale = 1.0 + t.tau.cwiseAbs().maxCoeff();
    EXPECT_EIGEN_NEAR(t.M_qdd + t.C_qd + t.G + t.D_qd, t.tau, 1e-12 * scale);
    // C(q, 0) 0 = 0: the velocity terms vanish at rest.
    for (Jet& j : data.q) j.d = 0.0;
    EXPECT_EIGEN_NEAR(dynamicsTerms(m, data, dd).C_qd, Eigen::VectorXd::Zero(qd.size()), 1e-12);
  }
}

}  // namespace
}  // namespace kinviz
