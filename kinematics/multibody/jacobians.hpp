#pragma once
// Geometric Jacobians of frames and points with respect to the joint coordinates, from the
// poses of an evaluated Data (forward kinematics must have run).

#include <Eigen/Core>

#include "kinematics/multibody/data.hpp"
#include "kinematics/multibody/model.hpp"

namespace kinviz {

/// Geometric Jacobian of the point F_r_FP of frame F with respect to the coordinates:
/// I_v_P = J * qdot (3 x coordinates).
Eigen::Matrix3Xd pointJacobian(const Model& model, const Data& data, int frame,
                               const Eigen::Vector3d& F_r_FP);

/// Geometric Jacobian of frame F: rows 0-2 angular (I_omega_IF), rows 3-5 linear (I_v of F's
/// origin), 6 x coordinates.
Eigen::Matrix<double, 6, Eigen::Dynamic> frameJacobian(const Model& model, const Data& data,
                                                       int frame);

}  // namespace kinviz
