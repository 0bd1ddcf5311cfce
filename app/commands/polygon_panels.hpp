#pragma once
// A figure of a scene with graphical polygons (the scene's `graphical.polygons`): the mechanism
// on the left, its velocity polygon top right and its acceleration polygon bottom right, each a
// panel of one composition (render/compose/composition.hpp) at the figure's instant.

#include "kinematics/multibody/data.hpp"
#include "kinematics/scene/scene.hpp"
#include "render/compose/composition.hpp"
#include "render/view/view_options.hpp"

namespace kinviz {

/// Where the three pictures go in a width x height output (pixels, scale applied).
struct PolygonPanelsLayout {
  render::PanelRect mechanism, velocity, acceleration;
};
PolygonPanelsLayout polygonPanelsLayout(int width, int height);

/// The composition of the mechanism's finished or unfinished list (drawn for layout.mechanism)
/// and the two polygons of `data`, each in its panel; finished.
render::Composition polygonComposition(const Scene& scene, const Data& data,
                                       render::DrawList mechanism,
                                       const PolygonPanelsLayout& layout,
                                       const render::ViewOptions& view, int width, int height);

}  // namespace kinviz
