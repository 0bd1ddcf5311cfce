#pragma once
// The dynamics `kinviz eval` reports with the motion of a scene that has inertia: the state's
// dynamics (kinematics/dynamics/dynamics_state.hpp: tau, the bias forces h and the mass matrix M of
// every coordinate, or with loops reduced to the independent ones, and each loop's reaction), taken
// from the evaluation when it computed them (a scene that shows torques or reactions) and
// computed by the same function otherwise, plus the mechanical energy.

#include <optional>

#include "kinematics/algorithm/energy.hpp"
#include "kinematics/dynamics/dynamics_data.hpp"
#include "kinematics/multibody/data.hpp"

namespace kinviz {

struct DynamicsAtT : DynamicsState {
  Energy energy;
};

/// Whether the scene's eval output has a dynamics block.
bool hasEvalDynamics(const Model& m);

/// The dynamics at the evaluated state `data`, or nullopt without inertia.
/// `scratch`: working memory reused between instants (DynamicsData of the same model).
std::optional<DynamicsAtT> dynamicsAt(const Model& m, const Data& data, DynamicsData& scratch);
std::optional<DynamicsAtT> dynamicsAt(const Model& m, const Data& data);

}  // namespace kinviz
