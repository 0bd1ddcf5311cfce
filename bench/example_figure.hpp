#pragma once
// The picture benchmarks' common part (facet_merge_bench, label_surface_bench): a built-in
// example, loaded once per program, and its figure's draw list at its last figure time as
// `kinviz figure` builds it, before the picture is finished.
#include <map>
#include <string>

#include "bench/simulated_example.hpp"
#include "kinematics/multibody/evaluate.hpp"
#include "kinematics/scene/scene.hpp"
#include "render/view/scene_view.hpp"

namespace kinviz::bench {

/// assets/scenes/NAME.yaml, loaded on first use.
inline const Scene& loadedExample(const std::string& name) {
  static std::map<std::string, Scene> loaded;
  auto it = loaded.find(name);
  if (it == loaded.end()) it = loaded.emplace(name, exampleScene(name)).first;
  return it->second;
}

/// The figure of `s` at its last figure time, framed for it (render::finishPicture not run).
inline render::DrawList exampleFigure(const Scene& s, const render::ViewOptions& options) {
  Data now(s.model);
  evaluate(s.model, now, s.figure_times.back());
  render::SceneView view(s, options);
  view.frameFor(now);
  return view.buildFigure(now);
}

}  // namespace kinviz::bench
