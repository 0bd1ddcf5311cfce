#pragma once
// The render tests' still figure of a scene as `kinviz figure` draws it: evaluated at a time
// (default its last figure time), framed for that pose, built and finished on the CPU.
#include <optional>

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

}  // namespace kinviz::render
