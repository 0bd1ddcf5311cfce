#pragma once
// Coordinates driven by forward dynamics instead of a script (MotionKind::Simulated): from
// their values and rates at the start time they follow
//   M(q) qdd + h(q, qd) = tau(t) - D qd
// with the prescribed coordinates (constants, expressions, keyframes) moving their joints as
// scripted. When every coordinate is simulated the accelerations come from the articulated-body
// algorithm; otherwise from the mass matrix: M_ss qdd_s = tau_s - D qd_s - rnea(q, qd, qdd_p)_s
// (qdd_p the prescribed accelerations, zero for the simulated ones). The state is integrated
// with the model's integrator on the fixed grid t0 + k h and one partial step to t (backwards
// before t0), like the mobile bases, so the state at t does not depend on which times were
// evaluated before: frame ranges render byte-identical frames.

#include "kinematics/data.hpp"
#include "kinematics/model.hpp"

namespace kinviz {

/// True if some coordinate is Simulated.
bool hasSimulation(const Model& model);

/// Sets the Simulated coordinates of data.q (value, rate, acceleration) at time t; every other
/// coordinate must already be at t. Advances data.simulation.
void simulateCoordinates(const Model& model, Data& data, double t);

}  // namespace kinviz
