// Forward kinematics from coordinates set by hand: velocities from the Jacobian, accelerations
// against central differences of velocities.
#include "kinematics/multibody/forward_kinematics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "kinematics/multibody/evaluate.hpp"
#include "kinematics/scene/scene.hpp"
#include "tests/eigen_near.hpp"
#include "tests/kinematics/kinematic_chains.hpp"

namespace kinviz {
namespace {

using namespace test_chains;

// With q(t) = q0 + qd0 t + qdd0 t^2 / 2 set by hand, velocities are the Jacobian times qd, and
// accelerations the central differences of velocities.
TEST(ForwardKinematics, VelocitiesAndAccelerationsFromSetCoordinates) {
  std::mt19937 rng(11);
  for (const Scene& s : jacobianScenes()) {
    SCOPED_TRACE(s.name);
    const Model& m = s.model;
    const Eigen::Index n = Eigen::Index(m.coordinates.size());
    Data data(m), plus(m), minus(m);
    for (int sample = 0; sample < 20; ++sample) {
      const Eigen::VectorXd q = randomVector(rng, n, -3.0, 3.0);
      const Eigen::VectorXd qd = randomVector(rng, n, -2.0, 2.0);
      const Eigen::VectorXd qdd = randomVector(rng, n, -2.0, 2.0);
      const double h = 1e-5;
      setQ(data, q, qd, qdd);
      setQ(plus, q + h * qd + 0.5 * h * h * qdd, qd + h * qdd, qdd);
      setQ(minus, q - h * qd + 0.5 * h * h * qdd, qd - h * qdd, qdd);
      forwardKinematics(m, data);
      forwardKinematics(m, plus);
      forwardKinematics(m, minus);
      for (std::size_t f = 1; f < m.frames.size(); ++f) {
        const int fi = int(f);
        const NodeState st = frameState(m, data, fi);
        const auto J = frameJacobian(m, data, fi);
        EXPECT_EIGEN_NEAR(Eigen::Vector3d(J.topRows<3>() * qd), st.I_omega_IN, 1e-12);
        EXPECT_EIGEN_NEAR(Eigen::Vector3d(J.bottomRows<3>() * qd), st.I_v_N, 1e-12);
        const NodeState a = frameState(m, plus, fi), b = frameState(m, minus, fi);
        EXPECT_EIGEN_NEAR(st.I_alpha_IN, Eigen::Vector3d((a.I_omega_IN - b.I_omega_IN) / (2 * h)),
                          1e-6)
            << m.frames[f].name;
        EXPECT_EIGEN_NEAR(st.I_a_N, Eigen::Vector3d((a.I_v_N - b.I_v_N) / (2 * h)), 1e-6)
            << m.frames[f].name;
        const Eigen::Vector3d F_r_FP(-0.25, 0.4, 0.1);
        const PointState p = pointState(m, data, fi, F_r_FP);
        EXPECT_EIGEN_NEAR(p.I_a_P,
                          Eigen::Vector3d((pointState(m, plus, fi, F_r_FP).I_v_P -
                                           pointState(m, minus, fi, F_r_FP).I_v_P) /
                                          (2 * h)),
                          1e-6)
            << m.frames[f].name;
      }
    }
  }
}

}  // namespace
}  // namespace kinviz
