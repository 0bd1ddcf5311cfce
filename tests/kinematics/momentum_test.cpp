// Momentum of the whole model: p = m v_C (centre_of_mass.hpp), and its rates against the force
// and moment of the ground on the tree from the Newton-Euler recursion.
#include "kinematics/momentum.hpp"

#include <gtest/gtest.h>

#include <random>

#include "kinematics/centre_of_mass.hpp"
#include "kinematics/rnea.hpp"
#include "tests/eigen_near.hpp"
#include "tests/kinematics/random_tree.hpp"

namespace kinviz {
namespace {

void setState(const Model& m, Data& data, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
              const Eigen::VectorXd& qdd) {
  for (std::size_t k = 0; k < m.coordinates.size(); ++k)
    data.q[k] = {q(Eigen::Index(k)), qd(Eigen::Index(k)), qdd(Eigen::Index(k))};
  forwardKinematics(m, data);
}

TEST(Momentum, LinearMomentumIsMassTimesCentreOfMassVelocity) {
  std::mt19937 rng(41);
  for (int trial = 0; trial < 50; ++trial) {
    const Model m = testing::randomTree(rng, 1 + trial % 10);
    Data data(m);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(Eigen::Index(m.coordinates.size()));
    setState(m, data, testing::randomState(rng, m, 3.0), testing::randomState(rng, m, 2.0), zero);
    const CentreOfMass com = centreOfMass(m, data);
    EXPECT_EIGEN_NEAR(momentum(m, data).I_p, com.mass * com.I_v_C, 1e-12);
  }
}

// dL_O/dt = moment about O of the ground's force on the roots + sum r_OC x m g. L_O(s) is
// differenced along q(s) = q + qd s + qdd s^2 / 2 (an oracle only).
TEST(Momentum, AngularMomentumRateIsTheExternalMoment) {
  std::mt19937 rng(43);
  for (int trial = 0; trial < 40; ++trial) {
    const Model m = testing::withoutGroundedMass(testing::randomTree(rng, 1 + trial % 10));
    DynamicsData ddata(m);
    const Eigen::VectorXd q = testing::randomState(rng, m, 3.0),
                          qd = testing::randomState(rng, m, 1.5),
                          qdd = testing::randomState(rng, m, 2.0);
    rnea(m, ddata, q, qd, qdd);
    Eigen::Vector3d moment = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < ddata.bodies.size(); ++i)
      if (ddata.bodies[i].parent < 0) moment += ddata.X[i].toParent(ddata.f[i]).angular();
    Data data(m);
    setState(m, data, q, qd, qdd);
    const CentreOfMass com = centreOfMass(m, data);
    moment += com.I_r_OC.cross(com.mass * m.gravity);
    const auto L = [&](double s) {
      setState(m, data, q + s * qd + 0.5 * s * s * qdd, qd + s * qdd, qdd);
      return momentum(m, data).I_L_O;
    };
    const double h = 1e-3;
    const Eigen::Vector3d rate = (8.0 * (L(h) - L(-h)) - (L(2 * h) - L(-2 * h))) / (12.0 * h);
    EXPECT_EIGEN_NEAR(rate, moment, 1e-7 * std::max(1.0, moment.norm())) << "trial " << trial;
  }
}

}  // namespace
}  // namespace kinviz
