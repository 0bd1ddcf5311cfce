#pragma once
// The loop-closure constraint Jacobian: the rows of every loop's equations (p_a - p_b in the
// listed components of I) differentiated with respect to every joint coordinate, from the poses
// of an evaluated Data (exact: the point Jacobians of jacobians.hpp).

#include <Eigen/Core>

#include "kinematics/multibody/data.hpp"
#include "kinematics/multibody/model.hpp"

namespace kinviz {

/// d(loop residual)/dq: model.loopEquationCount() rows, one column per coordinate. The velocity
/// residual of the loops is this matrix times qdot.
Eigen::MatrixXd constraintJacobian(const Model& model, const Data& data);

}  // namespace kinviz
