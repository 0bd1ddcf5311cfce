#pragma once
// The render tests' still figure of a scene as `kinviz figure` draws it: evaluated at a time
// (default its last figure time), framed for that pose, built and finished on the CPU; or with
// every figure time of the scene, the earlier ones as ghosts (a stroboscope).
#include <optional>
#include <vector>

#include "kinematics/multibody/evaluate.hpp"
#include "kinematics/scene/scene.hpp"
#include "render/finish/picture.hpp"
#include "render/view/scene_view.hpp"

namespace kinviz::render {

inline DrawList finishedStill(const Scene& scene, const ViewOptions& options,
                              std::optional<double> t = std::nullopt) {
  SceneView view(scene, options);
  Data now(scene.model);
  evaluate(scene.model, now, t ? *t : scene.figure_times.back());
  view.frameFor(now);
  DrawList list = view.buildFigure(now);
  finishPicture(list);
  return list;
}

/// The figure of `kinviz figure SCENE` (no --time): the scene's figure times (or its start), the
/// last one drawn, the earlier ones as ghosts.
inline DrawList finishedFigure(const Scene& scene, const ViewOptions& options) {
  std::vector<double> times = scene.figure_times;
  if (times.empty()) times = {scene.model.start_time};
  const double t = times.back();
  times.pop_back();
  Data now(scene.model);
  evaluate(scene.model, now, t);
  std::vector<Data> ghost_data(times.size(), Data(scene.model));
  std::vector<const Data*> ghosts;
  for (std::size_t g = 0; g < times.size(); ++g) {
    evaluate(scene.model, ghost_data[g], times[g]);
    ghosts.push_back(&ghost_data[g]);
  }
  SceneView view(scene, options);
  view.frameFor(now, ghosts);
  DrawList list = view.buildFigure(now, ghosts);
  finishPicture(list);
  return list;
}

}  // namespace kinviz::render
