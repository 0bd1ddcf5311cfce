#include "render/graphical/circle_diagram_picture.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "render/compose/composition.hpp"
#include "render/view/view_parts.hpp"

namespace kinviz::render {

namespace {

constexpr float kDiagramTitlePx = 18.0f;
constexpr float kLinkPx = 20.0f;
constexpr float kStepPx = 14.0f;

TextSpan span(const std::string& text, bool italic = false) {
  TextSpan t;
  t.text = text;
  t.italic = italic;
  t.serif = true;
  return t;
}

}  // namespace

DrawList circleDiagramPicture(const Scene& scene, const KennedyConstruction& k,
                              const PolygonPictureStyle& style, int steps) {
  const Model& m = scene.model;
  const Palette& pal = palette(style.theme);
  DrawList list = overlayList(style.width, style.height, style.scale);
  list.background = pal.background;
  list.transparent = style.transparent;
  const float s = style.scale;
  const int n = int(k.bodies.size());
  const int shown = steps < 0 ? int(k.order.size()) : std::min(steps, int(k.order.size()));
  // The circle below the title, with room for the links' numbers around it.
  const float top = 56.0f * s, margin = 44.0f * s;
  const float r = std::max(10.0f, 0.5f * std::min(float(style.width) - 2.0f * margin,
                                                  float(style.height) - top - 2.0f * margin));
  const Eigen::Vector2f c(0.5f * float(style.width), top + margin + r);
  // Link i at angle 90° - 360° i / n (clockwise from the top), in pixels.
  const auto at = [&](int i, float radius) {
    const double phi = M_PI / 2.0 - 2.0 * M_PI * double(i) / double(n);
    return Eigen::Vector2f(c.x() + radius * float(std::cos(phi)),
                           c.y() - radius * float(std::sin(phi)));
  };
  CompositionOverlay o(list);
  std::vector<Eigen::Vector2f> ring;
  for (int q = 0; q <= 120; ++q) {
    const double phi = 2.0 * M_PI * q / 120.0;
    ring.push_back({c.x() + r * float(std::cos(phi)), c.y() + r * float(std::sin(phi))});
  }
  Color faint = pal.grid;
  o.line(ring, faint, 1.2f, true);
  // The chords: primary centres solid, secondary ones in the order found, with their step.
  const auto known = [&](int i, int j) {
    const KennedyCentre& e = k.centre(i, j);
    if (e.source == KennedyCentre::Source::Unknown) return false;
    return e.source != KennedyCentre::Source::Kennedy || e.step < shown;
  };
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      const KennedyCentre& e = k.centre(i, j);
      if (!known(i, j)) continue;
      const bool secondary = e.source == KennedyCentre::Source::Kennedy;
      o.line({at(i, r), at(j, r)}, secondary ? pal.icr : pal.text, secondary ? 2.2f : 1.8f,
             e.at_infinity);
    }
  // The last step shown: the two triangles i-k-j and i-l-j that give it, lightly.
  if (steps >= 0 && shown > 0) {
    const auto [i, j] = k.order[std::size_t(shown - 1)];
    const KennedyCentre& e = k.centre(i, j);
    Color tri = pal.icr;
    tri.a = 0.35f;
    for (const int via : {e.k, e.l}) {
      o.line({at(i, r), at(via, r), at(j, r)}, tri, 5.0f);
    }
  }
  for (int q = 0; q < shown; ++q) {
    const auto [i, j] = k.order[std::size_t(q)];
    // The step's number beside the chord's middle, outwards from the centre of the circle.
    Eigen::Vector2f mid = 0.5f * (at(i, r) + at(j, r));
    Eigen::Vector2f out = mid - c;
    if (out.norm() < 1e-3f) {
      const Eigen::Vector2f d = at(j, r) - at(i, r);
      out = {-d.y(), d.x()};
    }
    mid += out.normalized() * 10.0f * s;
    o.text({span(std::to_string(q + 1))}, mid + Eigen::Vector2f(0, 5.0f * s), kStepPx,
           Align::Center, pal.icr);
  }
  for (int i = 0; i < n; ++i) {
    o.dot(at(i, r), pal.text, 9.0f);
    o.text({span(bodyName(m, k.bodies[std::size_t(i)]), true)},
           at(i, r + 20.0f * s) + Eigen::Vector2f(0, 7.0f * s), kLinkPx, Align::Center, pal.text);
  }
  o.text("circle diagram", {16.0f * s, 26.0f * s}, kDiagramTitlePx, Align::Left, pal.text);
  TextSpan note =
      span(shown == int(k.order.size())
               ? std::to_string(n * (n - 1) / 2 - int(k.order.size())) + " primary, " +
                     std::to_string(k.order.size()) + " found"
               : "step " + std::to_string(shown) + " of " + std::to_string(k.order.size()));
  note.serif = false;
  o.text({note}, {16.0f * s, 46.0f * s}, 14.0f, Align::Left, pal.text);
  return list;
}

}  // namespace kinviz::render
