#include "render/view/motion_traces.hpp"

namespace kinviz::render {

std::vector<TraceState> tracedStates(const kinviz::Scene& scene, const Data& data) {
  std::vector<TraceState> states;
  states.reserve(scene.show.traces.size());
  for (const int p : scene.show.traces) {
    const PointState s = pointState(scene.model, data, p);
    states.push_back({s.I_r_OP, s.I_v_P, s.I_a_P});
  }
  return states;
}

void storeRefinedTraces(const kinviz::Scene& scene, TraceSampling sampling, MotionSamples& ms) {
  if (!scene.show.traces.empty()) {
    Data data(scene.model);
    refineTraces(sampling, kTraceRelativeTolerance * ms.characteristic, [&](double t) {
      evaluate(scene.model, data, t);
      return tracedStates(scene, data);
    });
  }
  const std::size_t count = scene.show.traces.size();
  ms.trace_times = sampling.times;
  ms.traces.assign(count, {});
  ms.trace_velocities.assign(count, {});
  for (std::size_t i = 0; i < count; ++i) {
    ms.traces[i].reserve(sampling.times.size());
    ms.trace_velocities[i].reserve(sampling.times.size());
    for (const auto& states : sampling.states) {
      ms.traces[i].push_back(states[i].r.cast<float>());
      ms.trace_velocities[i].push_back(states[i].v.cast<float>());
    }
  }
}

}  // namespace kinviz::render
