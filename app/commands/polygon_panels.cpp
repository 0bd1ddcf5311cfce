#include "app/commands/polygon_panels.hpp"

#include <cmath>
#include <utility>

#include "kinematics/graphical/acceleration_polygon.hpp"
#include "kinematics/graphical/velocity_polygon.hpp"
#include "render/graphical/polygon_picture.hpp"
#include "render/view/palette.hpp"

namespace kinviz {

/// The mechanism's share of the width; the polygons share the rest, one above the other.
constexpr float kMechanismShare = 0.56f;

PolygonPanelsLayout polygonPanelsLayout(int width, int height) {
  PolygonPanelsLayout l;
  const int w = int(std::lround(float(width) * kMechanismShare));
  const int h = height / 2;
  l.mechanism = {0, 0, w, height};
  l.velocity = {w, 0, width - w, h};
  l.acceleration = {w, h, width - w, height - h};
  return l;
}

render::Composition polygonComposition(const Scene& scene, const Data& data,
                                       render::DrawList mechanism,
                                       const PolygonPanelsLayout& layout,
                                       const render::ViewOptions& view, int width, int height) {
  render::Composition c;
  c.width = width;
  c.height = height;
  c.scale = view.scale;
  c.background = render::palette(view.theme).background;
  c.transparent = view.transparent;
  const auto style = [&](const render::PanelRect& r) {
    render::PolygonPictureStyle s;
    s.width = r.w;
    s.height = r.h;
    s.scale = view.scale;
    s.theme = view.theme;
    s.transparent = view.transparent;
    return s;
  };
  const Model& m = scene.model;
  c.panels.push_back({layout.mechanism, std::move(mechanism)});
  c.panels.push_back(
      {layout.velocity,
       render::velocityPolygonPicture(scene, velocityPolygon(m, data, scene.graphical.polygons),
                                      style(layout.velocity))});
  c.panels.push_back(
      {layout.acceleration, render::accelerationPolygonPicture(
                                scene, accelerationPolygon(m, data, scene.graphical.polygons),
                                style(layout.acceleration))});
  c.overlay = render::overlayList(width, height, view.scale);
  // A thin rule between the mechanism and the polygons, and between the two polygons.
  render::CompositionOverlay o(c.overlay);
  render::Color rule = render::palette(view.theme).grid;
  const float x = float(layout.velocity.x), y = float(layout.acceleration.y);
  o.line({{x, 12.0f}, {x, float(height) - 12.0f}}, rule, 1.0f);
  o.line({{x + 12.0f, y}, {float(width) - 12.0f, y}}, rule, 1.0f);
  render::finishComposition(c);
  return c;
}

}  // namespace kinviz
