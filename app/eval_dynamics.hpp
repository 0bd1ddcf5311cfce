#pragma once
// The dynamics `kinviz eval` reports with the motion of a scene that has inertia and no loops:
// tau = M qdd + h + D qd (the joint forces the scripted motion needs, damping included), the
// mass matrix M, the bias forces h and the mechanical energy.

#include <Eigen/Core>
#include <optional>

#include "kinematics/data.hpp"
#include "kinematics/dynamics_data.hpp"
#include "kinematics/energy.hpp"

namespace kinviz {

struct DynamicsAtT {
  Eigen::VectorXd tau, bias;
  Eigen::MatrixXd M;
  Energy energy;
};

/// Whether the scene's eval output has a dynamics block.
bool hasEvalDynamics(const Model& m);

/// The dynamics at the evaluated state `data`, or nullopt without inertia or with loops.
/// `scratch`: working memory reused between instants (DynamicsData of the same model).
std::optional<DynamicsAtT> dynamicsAt(const Model& m, const Data& data, DynamicsData& scratch);
std::optional<DynamicsAtT> dynamicsAt(const Model& m, const Data& data);

}  // namespace kinviz
