// The composite-rigid-body mass matrix: every column equals RNEA(e_i) minus the bias, M is
// symmetric positive definite, and 1/2 qd^T M qd is the kinetic energy computed from the
// forward kinematics in I.
#include "kinematics/dynamics/crba.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <random>

#include "kinematics/algorithm/energy.hpp"
#include "kinematics/dynamics/rnea.hpp"
#include "kinematics/multibody/evaluate.hpp"
#include "tests/eigen_near.hpp"
#include "tests/kinematics/random_tree.hpp"

namespace kinviz {
namespace {

using testing::randomState;
using testing::randomTree;

TEST(Crba, ColumnsAreRneaOfUnitAccelerationsMinusBias) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 200; ++trial) {
    const Model m = randomTree(rng, 1 + trial % 13);
    DynamicsData data(m);
    const Eigen::VectorXd q = randomState(rng, m, 3.0), qd = randomState(rng, m, 2.0);
    const Eigen::MatrixXd M = crba(m, data, q);
    const Eigen::VectorXd h = biasForces(m, data, q, qd);
    for (Eigen::Index i = 0; i < M.cols(); ++i) {
      const Eigen::VectorXd e = Eigen::VectorXd::Unit(M.cols(), i);
      const Eigen::VectorXd column = rnea(m, data, q, qd, e) - h;
      ASSERT_EIGEN_NEAR(M.col(i), column, 1e-12 * std::max(1.0, M.lpNorm<Eigen::Infinity>()))
          << "trial " << trial << " column " << i;
    }
  }
}

TEST(Crba, SymmetricPositiveDefinite) {
  std::mt19937 rng(8);
  for (int trial = 0; trial < 100; ++trial) {
    const Model m = randomTree(rng, 1 + trial % 10);
    DynamicsData data(m);
    const Eigen::MatrixXd M = crba(m, data, randomState(rng, m, 3.0));
    EXPECT_EIGEN_NEAR(M, M.transpose(), 0.0);
    EXPECT_EQ(M.llt().info(), Eigen::Success) << "trial " << trial;
  }
}

TEST(Crba, KineticEnergyIsHalfQdMQd) {
  std::mt19937 rng(9);
  for (int trial = 0; trial < 100; ++trial) {
    const Model m = randomTree(rng, 1 + trial % 10);
    DynamicsData ddata(m);
    const Eigen::VectorXd q = randomState(rng, m, 3.0), qd = randomState(rng, m, 2.0);
    Data data(m);
    for (std::size_t k = 0; k < m.coordinates.size(); ++k)
      data.q[k] = {q(Eigen::Index(k)), qd(Eigen::Index(k)), 0.0};
    forwardKinematics(m, data);
    const double T = 0.5 * qd.dot(crba(m, ddata, q) * qd);
    EXPECT_NEAR(mechanicalEnergy(m, data).kinetic, T, 1e-12 * std::max(1.0, T));
  }
}

}  // namespace
}  // namespace kinviz
