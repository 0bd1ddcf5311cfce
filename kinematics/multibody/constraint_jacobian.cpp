#include "kinematics/multibody/constraint_jacobian.hpp"

#include "kinematics/multibody/jacobians.hpp"

namespace kinviz {

Eigen::MatrixXd constraintJacobian(const Model& model, const Data& data) {
  Eigen::MatrixXd J(model.loopEquationCount(), Eigen::Index(model.coordinates.size()));
  Eigen::Index row = 0;
  for (const LoopConstraint& loop : model.loops) {
    const Eigen::Matrix3Xd Ja = pointJacobian(model, data, loop.frame_a, loop.a);
    const Eigen::Matrix3Xd Jb = pointJacobian(model, data, loop.frame_b, loop.b);
    for (const int c : loop.components) J.row(row++) = Ja.row(c) - Jb.row(c);
  }
  return J;
}

}  // namespace kinviz
