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
// evaluated before: frame ranges render byte-identical frames. Forwards, the grid states are
// kept every kSimulationCheckpointSteps steps, and an evaluation resumes from the latest kept
// or cached state before t.

#include "kinematics/multibody/data.hpp"
#include "kinematics/multibody/model.hpp"

namespace kinviz {

/// Most integration steps one evaluation of simulated coordinates may take from the start time
/// (200 s at the default 1 ms step); beyond it evaluation throws EvaluationError
/// (docs/limits.md).
inline constexpr long kMaxSimulationSteps = 200'000;

/// Every this many grid steps the integrated state is kept (Data::SimulationCache::checkpoints),
/// so an evaluation at an earlier time than the last integrates at most this many steps from a
/// kept state (trace refinement goes over the span in several passes; a viewer scrubs back).
/// The state at a grid step is the same whichever state before it the integration resumes
/// from: the grid and the steps are the same.
inline constexpr long kSimulationCheckpointSteps = 32;

/// True if some coordinate is Simulated.
bool hasSimulation(const Model& model);

/// Sets the Simulated coordinates of data.q (value, rate, acceleration) at time t; every other
/// coordinate must already be at t. Advances data.simulation.
void simulateCoordinates(const Model& model, Data& data, double t);

}  // namespace kinviz
