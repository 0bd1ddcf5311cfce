#pragma once
// Forward dynamics by Featherstone's articulated-body algorithm: the accelerations
//   qdd = M(q)^-1 (tau - h(q, qd))
// of a tree of rigid bodies under the joint forces tau and the model's gravity, in O(nodes),
// without forming M. Joint damping is not included (pass tau - damping * qd).

#include <Eigen/Core>

#include "kinematics/dynamics/dynamics_data.hpp"
#include "kinematics/multibody/model.hpp"

namespace kinviz {

/// qdd(q, qd, tau) into data.qdd (also returned); vectors indexed like model.coordinates. A
/// coordinate that moves no node gets qdd = 0. Throws std::domain_error when a joint moves no
/// mass (M singular).
const Eigen::VectorXd& aba(const Model& model, DynamicsData& data, const Eigen::VectorXd& q,
                           const Eigen::VectorXd& qd, const Eigen::VectorXd& tau);

}  // namespace kinviz
