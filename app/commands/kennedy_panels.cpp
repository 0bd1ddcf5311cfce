#include "app/commands/kennedy_panels.hpp"

#include <cmath>
#include <utility>

#include "kinematics/graphical/kennedy_construction.hpp"
#include "render/graphical/circle_diagram_picture.hpp"
#include "render/view/palette.hpp"

namespace kinviz {

/// The mechanism's share of the width; the circle diagram has the rest.
constexpr float kMechanismShare = 0.64f;

KennedyPanelsLayout kennedyPanelsLayout(int width, int height) {
  KennedyPanelsLayout l;
  const int w = int(std::lround(float(width) * kMechanismShare));
  l.mechanism = {0, 0, w, height};
  l.diagram = {w, 0, width - w, height};
  return l;
}

render::Composition kennedyComposition(const Scene& scene, const Data& data,
                                       render::DrawList mechanism,
                                       const KennedyPanelsLayout& layout,
                                       const render::ViewOptions& view, int width, int height,
                                       int steps) {
  render::Composition c;
  c.width = width;
  c.height = height;
  c.scale = view.scale;
  c.background = render::palette(view.theme).background;
  c.transparent = view.transparent;
  render::PolygonPictureStyle style;
  style.width = layout.diagram.w;
  style.height = layout.diagram.h;
  style.scale = view.scale;
  style.theme = view.theme;
  style.transparent = view.transparent;
  c.panels.push_back({layout.mechanism, std::move(mechanism)});
  c.panels.push_back(
      {layout.diagram,
       render::circleDiagramPicture(
           scene, kennedyConstruction(scene.model, data, scene.graphical.instant_centres), style,
           steps)});
  c.overlay = render::overlayList(width, height, view.scale);
  render::CompositionOverlay o(c.overlay);
  const float x = float(layout.diagram.x);
  o.line({{x, 12.0f}, {x, float(height) - 12.0f}}, render::palette(view.theme).grid, 1.0f);
  render::finishComposition(c);
  return c;
}

}  // namespace kinviz
