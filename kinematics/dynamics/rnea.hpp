#pragma once
// Inverse dynamics by the recursive Newton-Euler algorithm: the joint forces
//   tau = M(q) qdd + h(q, qd)
// that give the accelerations qdd at the state (q, qd) under the model's gravity, for a tree of
// rigid bodies (loop constraints and joint damping are not part of it). Newton's and Euler's
// laws per body, f_i = I_i a_i + v_i x* I_i v_i, in the body's own frame; O(nodes).

#include <Eigen/Core>

#include "kinematics/dynamics/dynamics_data.hpp"
#include "kinematics/multibody/model.hpp"

namespace kinviz {

/// tau(q, qd, qdd) into data.tau (also returned); vectors indexed like model.coordinates.
const Eigen::VectorXd& rnea(const Model& model, DynamicsData& data, const Eigen::VectorXd& q,
                            const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd);

/// h(q, qd) = tau(q, qd, 0): Coriolis, centrifugal and gravity forces, into data.tau.
const Eigen::VectorXd& biasForces(const Model& model, DynamicsData& data, const Eigen::VectorXd& q,
                                  const Eigen::VectorXd& qd);

/// g(q) = tau(q, 0, 0): the joint forces that hold the model still against gravity, into
/// data.tau.
const Eigen::VectorXd& gravityForces(const Model& model, DynamicsData& data,
                                     const Eigen::VectorXd& q);

}  // namespace kinviz
