#pragma once
// The joint-space mass matrix M(q) by the composite-rigid-body algorithm: the inertia of each
// node's subtree, I^c_i = I_i + sum over children j of X_j^T I^c_j X_j, then
//   M_ij = S_i^T (X^T ... I^c_j S_j)   for node i on the path from node j to the root.
// M is symmetric positive semi-definite; T = 1/2 qd^T M qd.

#include <Eigen/Core>

#include "kinematics/dynamics/dynamics_data.hpp"
#include "kinematics/multibody/model.hpp"

namespace kinviz {

/// M(q) into data.M (also returned), both triangles; rows and columns like model.coordinates.
const Eigen::MatrixXd& crba(const Model& model, DynamicsData& data, const Eigen::VectorXd& q);

}  // namespace kinviz
