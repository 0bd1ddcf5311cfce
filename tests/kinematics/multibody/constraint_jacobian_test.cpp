// The loop constraint Jacobian against central differences of the loop residual, and the
// velocity constraint J qdot = 0 of an evaluated closed loop.
#include "kinematics/multibody/constraint_jacobian.hpp"

#include <gtest/gtest.h>

#include <string>

#include "kinematics/multibody/evaluate.hpp"
#include "kinematics/scene/scene.hpp"

namespace kinviz {
namespace {

Scene load(const std::string& name) {
  return loadSceneFile(std::string(KINVIZ_SOURCE_DIR) + "/assets/scenes/" + name + ".yaml");
}

Eigen::VectorXd residual(const Model& m, const Data& d) {
  Eigen::VectorXd g(m.loopEquationCount());
  Eigen::Index row = 0;
  for (const LoopConstraint& l : m.loops) {
    const Eigen::Vector3d e =
        pointState(m, d, l.frame_a, l.a).I_r_OP - pointState(m, d, l.frame_b, l.b).I_r_OP;
    for (const int c : l.components) g(row++) = e(c);
  }
  return g;
}

TEST(ConstraintJacobian, MatchesFiniteDifferencesAndAnnihilatesTheRates) {
  for (const char* name : {"four_bar", "slider_crank"}) {
    SCOPED_TRACE(name);
    const Scene s = load(name);
    const Model& m = s.model;
    Data d(m);
    evaluate(m, d, 0.8);
    const Eigen::MatrixXd J = constraintJacobian(m, d);
    ASSERT_EQ(J.rows(), m.loopEquationCount());
    ASSERT_EQ(J.cols(), Eigen::Index(m.coordinates.size()));
    Eigen::VectorXd qd(J.cols());
    for (Eigen::Index c = 0; c < J.cols(); ++c) qd(c) = d.q[std::size_t(c)].d;
    EXPECT_LT((J * qd).lpNorm<Eigen::Infinity>(), 1e-12);
    const double h = 1e-6;
    for (Eigen::Index c = 0; c < J.cols(); ++c) {
      Data p = d, q = d;
      p.q[std::size_t(c)].v += h;
      q.q[std::size_t(c)].v -= h;
      forwardKinematics(m, p);
      forwardKinematics(m, q);
      const Eigen::VectorXd fd = (residual(m, p) - residual(m, q)) / (2 * h);
      EXPECT_LT((J.col(c) - fd).lpNorm<Eigen::Infinity>(), 1e-8)
          << m.coordinates[std::size_t(c)].name;
    }
  }
}

}  // namespace
}  // namespace kinviz
