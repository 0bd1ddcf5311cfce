#pragma once
// The dynamics at an evaluated state (q, qd, qdd of every coordinate, the loops closed), the
// last part of the evaluation at t when the scene shows joint torques or loop reactions
// (Model::evaluate_dynamics), and what `kinviz eval` reports. Computed here once per instant;
// the pictures (render/dynamics_view, render/constraint_reactions_view) and eval only read it.
//
// Without loops: tau = RNEA(q, qd, qdd) + D qd (the joint forces the motion needs, damping
// included), the bias forces h = RNEA(q, qd, 0) and the mass matrix M (CRBA) of every
// coordinate. With loops: the same reduced to the independent coordinates (every one the loops
// do not solve), tau_r = G^T (RNEA(q, qd, qdd) + D qd), h_r = G^T RNEA(q, qd, c), M_r = G^T M G,
// and each loop's reaction from the KKT multipliers
// (kinematics/dynamics/loop_inverse_dynamics.hpp).

#include "kinematics/dynamics/dynamics_data.hpp"
#include "kinematics/multibody/data.hpp"
#include "kinematics/multibody/model.hpp"

namespace kinviz {

/// The dynamics at the evaluated state `data` of a model with inertia. `scratch`: working
/// memory of the same model.
DynamicsState dynamicsState(const Model& model, const Data& data, DynamicsData& scratch);

/// data.dynamics = dynamicsState(...) when model.evaluate_dynamics and the model has inertia;
/// otherwise marks it not evaluated. Called by evaluate() after the forward kinematics.
void evaluateDynamics(const Model& model, Data& data);

}  // namespace kinviz
