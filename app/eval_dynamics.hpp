#pragma once
// The dynamics `kinviz eval` reports with the motion of a scene that has inertia.
// Without loops: tau = M qdd + h + D qd (the joint forces the scripted motion needs, damping
// included), the mass matrix M and the bias forces h of every coordinate. With loops: the same
// quantities reduced to the independent coordinates (every one the loops do not solve) as in
// kinematics/loop_inverse_dynamics.hpp, tau_r = G^T (M qdd + h + D qd), M_r = G^T M G,
// h_r = G^T RNEA(q, qd, c), and each loop's reaction from the KKT multipliers. Both: the
// mechanical energy.

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "kinematics/data.hpp"
#include "kinematics/dynamics_data.hpp"
#include "kinematics/energy.hpp"

namespace kinviz {

/// A loop's reaction: the force on end a's body, at the point a (both in I).
struct LoopReactionAtT {
  Eigen::Vector3d I_r_a, I_F_a;
};

struct DynamicsAtT {
  std::vector<int> coordinates;  ///< what tau, bias and M are indexed by (model order)
  Eigen::VectorXd tau, bias;
  Eigen::MatrixXd M;
  Energy energy;
  std::vector<LoopReactionAtT> reactions;  ///< per model.loops (empty without loops)
};

/// Whether the scene's eval output has a dynamics block.
bool hasEvalDynamics(const Model& m);

/// The dynamics at the evaluated state `data`, or nullopt without inertia.
/// `scratch`: working memory reused between instants (DynamicsData of the same model).
std::optional<DynamicsAtT> dynamicsAt(const Model& m, const Data& data, DynamicsData& scratch);
std::optional<DynamicsAtT> dynamicsAt(const Model& m, const Data& data);

}  // namespace kinviz
