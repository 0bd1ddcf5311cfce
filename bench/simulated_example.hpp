#pragma once
// The simulation benchmarks' common part (simulation_bench, loop_dynamics_bench): a built-in
// example loaded from assets/scenes/, and its run from a fresh Data (no cached state) to one
// second after its start, reported as integration steps per second.
#include <benchmark/benchmark.h>

#include <string>

#include "kinematics/multibody/evaluate.hpp"
#include "kinematics/scene/scene.hpp"

namespace kinviz::bench {

/// assets/scenes/NAME.yaml.
inline Scene exampleScene(const std::string& name) {
  return loadSceneFile(std::string(KINVIZ_SOURCE_DIR) + "/assets/scenes/" + name + ".yaml");
}

/// Each iteration evaluates `s` at start + 1 s from a fresh Data; items are the steps.
inline void simulateOneSecond(benchmark::State& st, const Scene& s) {
  const double t = s.model.start_time + 1.0;
  const long steps = long(1.0 / s.model.simulation_step + 0.5);
  for (auto _ : st) {
    Data data(s.model);
    evaluate(s.model, data, t);
    benchmark::DoNotOptimize(data.q.data());
  }
  st.SetItemsProcessed(st.iterations() * steps);
}

}  // namespace kinviz::bench
