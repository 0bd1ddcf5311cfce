#pragma once
// The traces of the motion samples: the traced points' exact states at the even sample times,
// refined where the drawn curve would leave the path (trace_refinement.hpp), into
// MotionSamples::trace_times, traces and trace_velocities. Part of the evaluation step.

#include <vector>

#include "kinematics/scene/scene.hpp"
#include "render/view/motion_samples.hpp"
#include "render/view/trace_refinement.hpp"

namespace kinviz::render {

/// The states of the scene's traced points (show.traces) in an evaluated Data.
std::vector<TraceState> tracedStates(const kinviz::Scene& scene, const Data& data);

/// Refines `sampling` (the traced states at the even sample times) by evaluating the scene
/// where needed, within kTraceRelativeTolerance of ms.characteristic, and stores it in ms.
void storeRefinedTraces(const kinviz::Scene& scene, TraceSampling sampling, MotionSamples& ms);

}  // namespace kinviz::render
