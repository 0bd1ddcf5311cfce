#pragma once
// A figure of a scene with Kennedy's construction and no polygons (the scene's
// `graphical.instant_centres`): the mechanism with its instant centres and Kennedy lines on the
// left, the circle diagram on the right, each a panel of one composition
// (render/compose/composition.hpp) at the figure's instant.

#include "kinematics/multibody/data.hpp"
#include "kinematics/scene/scene.hpp"
#include "render/compose/composition.hpp"
#include "render/view/view_options.hpp"

namespace kinviz {

/// Where the two pictures go in a width x height output (pixels, scale applied).
struct KennedyPanelsLayout {
  render::PanelRect mechanism, diagram;
};
KennedyPanelsLayout kennedyPanelsLayout(int width, int height);

/// The composition of the mechanism's finished list (drawn for layout.mechanism) and the
/// circle diagram of `data`'s construction, up to step `steps` (all when negative); finished.
render::Composition kennedyComposition(const Scene& scene, const Data& data,
                                       render::DrawList mechanism,
                                       const KennedyPanelsLayout& layout,
                                       const render::ViewOptions& view, int width, int height,
                                       int steps = -1);

}  // namespace kinviz
