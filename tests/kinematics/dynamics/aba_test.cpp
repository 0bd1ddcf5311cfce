// Articulated-body forward dynamics against the mass matrix and the bias forces (CRBA + RNEA):
// qdd = M^-1 (tau - h) on random trees, and the round trip rnea(aba(tau)) = tau.
#include "kinematics/dynamics/aba.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <random>
#include <stdexcept>

#include "kinematics/dynamics/crba.hpp"
#include "kinematics/dynamics/rnea.hpp"
#include "tests/eigen_near.hpp"
#include "tests/kinematics/random_tree.hpp"

namespace kinviz {
namespace {

using testing::randomState;
using testing::randomTree;

TEST(Aba, MatchesMassMatrixAndBiasOnRandomTrees) {
  std::mt19937 rng(12);
  for (int trial = 0; trial < 300; ++trial) {
    const Model m = randomTree(rng, 1 + trial % 14);
    DynamicsData data(m);
    const Eigen::VectorXd q = randomState(rng, m, 3.0), qd = randomState(rng, m, 2.0),
                          tau = randomState(rng, m, 5.0);
    const Eigen::VectorXd qdd = aba(m, data, q, qd, tau);
    const Eigen::MatrixXd M = crba(m, data, q);
    const Eigen::VectorXd h = biasForces(m, data, q, qd);
    const Eigen::VectorXd expected = M.llt().solve(tau - h);
    const double scale = std::max(1.0, expected.lpNorm<Eigen::Infinity>());
    ASSERT_EIGEN_NEAR(qdd, expected, 1e-12 * scale) << "trial " << trial;
  }
}

TEST(Aba, InvertsRnea) {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 200; ++trial) {
    const Model m = randomTree(rng, 1 + trial % 12);
    DynamicsData data(m);
    const Eigen::VectorXd q = randomState(rng, m, 3.0), qd = randomState(rng, m, 2.0),
                          qdd = randomState(rng, m, 4.0);
    const Eigen::VectorXd tau = rnea(m, data, q, qd, qdd);
    const Eigen::VectorXd back = aba(m, data, q, qd, tau);
    EXPECT_EIGEN_NEAR(back, qdd, 1e-11 * std::max(1.0, qdd.lpNorm<Eigen::Infinity>()))
        << "trial " << trial;
  }
}

TEST(Aba, FreeFallWithoutJointForces) {
  // One body on a prismatic joint along gravity falls with g.
  Model m;
  m.coordinates.resize(1);
  Node n;
  n.joint = AxisJoint::Prismatic;
  n.axis = Eigen::Vector3d::UnitZ();
  n.coordinate = 0;
  n.inertia = SpatialInertia(2.0, Eigen::Vector3d(0.3, 0, 0), Eigen::Matrix3d::Identity());
  m.nodes.push_back(n);
  DynamicsData data(m);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(1);
  EXPECT_NEAR(aba(m, data, zero, zero, zero)(0), -9.81, 1e-15);
}

TEST(Aba, JointThatMovesNoMassIsAnError) {
  Model m;
  m.coordinates.resize(1);
  m.coordinates[0].name = "q";
  Node n;
  n.joint = AxisJoint::Revolute;
  n.coordinate = 0;
  m.nodes.push_back(n);
  DynamicsData data(m);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(1);
  EXPECT_THROW(aba(m, data, zero, zero, zero), std::domain_error);
}

}  // namespace
}  // namespace kinviz
