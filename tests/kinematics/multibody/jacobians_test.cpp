// Geometric Jacobians of frames and points against central differences of positions.
#include "kinematics/multibody/jacobians.hpp"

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

TEST(Jacobians, JacobiansMatchFiniteDifferencesOfPositions) {
  std::mt19937 rng(7);
  for (const Scene& s : jacobianScenes()) {
    SCOPED_TRACE(s.name);
    const Model& m = s.model;
    const Eigen::Index n = Eigen::Index(m.coordinates.size());
    Data data(m), plus(m), minus(m);
    for (int sample = 0; sample < 20; ++sample) {
      const Eigen::VectorXd q = randomVector(rng, n, -3.0, 3.0);
      const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
      setQ(data, q, zero, zero);
      forwardKinematics(m, data);
      for (std::size_t f = 1; f < m.frames.size(); ++f) {
        const Eigen::Vector3d F_r_FP(0.3, -0.2, 0.45);
        const auto J = frameJacobian(m, data, int(f));
        const Eigen::Matrix3Xd Jp = pointJacobian(m, data, int(f), F_r_FP);
        ASSERT_EQ(J.cols(), n);
        const double h = 1e-6;
        for (Eigen::Index k = 0; k < n; ++k) {
          Eigen::VectorXd qp = q, qm = q;
          qp(k) += h;
          qm(k) -= h;
          setQ(plus, qp, zero, zero);
          setQ(minus, qm, zero, zero);
          forwardKinematics(m, plus);
          forwardKinematics(m, minus);
          const NodeState a = frameState(m, plus, int(f)), b = frameState(m, minus, int(f));
          // Angular column: vee(dR/dq R^T) from central differences.
          const Eigen::Matrix3d W =
              (a.R_IN - b.R_IN) / (2 * h) * frameState(m, data, int(f)).R_IN.transpose();
          const Eigen::Vector3d w_fd(0.5 * (W(2, 1) - W(1, 2)), 0.5 * (W(0, 2) - W(2, 0)),
                                     0.5 * (W(1, 0) - W(0, 1)));
          EXPECT_EIGEN_NEAR(Eigen::Vector3d(J.col(k).head<3>()), w_fd, 1e-7)
              << "frame " << m.frames[f].name << " coordinate " << k;
          EXPECT_EIGEN_NEAR(Eigen::Vector3d(J.col(k).tail<3>()),
                            Eigen::Vector3d((a.I_r_ON - b.I_r_ON) / (2 * h)), 1e-7)
              << "frame " << m.frames[f].name << " coordinate " << k;
          const Eigen::Vector3d pp = pointState(m, plus, int(f), F_r_FP).I_r_OP;
          const Eigen::Vector3d pm = pointState(m, minus, int(f), F_r_FP).I_r_OP;
          EXPECT_EIGEN_NEAR(Eigen::Vector3d(Jp.col(k)), Eigen::Vector3d((pp - pm) / (2 * h)), 1e-7)
              << "frame " << m.frames[f].name << " coordinate " << k;
        }
      }
    }
  }
}

}  // namespace
}  // namespace kinviz
