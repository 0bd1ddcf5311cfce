// The curvature of a link's motion in a scene view (SceneView::addCurvature), for scenes with
// graphical.curvature (kinematics/graphical/curvature.hpp): the inflection circle (dashed, the
// points whose paths have an inflection) with the instant centre P and the inflection pole W
// opposite it, the second Bresse circle (dotted, zero tangential acceleration), the acceleration
// pole Q where the two circles meet again, and for each chosen point A the line P-A of
// Euler-Savary, its path's centre of curvature A0 and the osculating circle through A. Circles
// are cut to the region around the mechanism; nothing is drawn while the link does not turn.

#include <cmath>
#include <string>
#include <vector>

#include "kinematics/graphical/curvature.hpp"
#include "render/view/construction_line.hpp"
#include "render/view/scene_view.hpp"
#include "render/view/view_parts.hpp"

namespace kinviz::render {

namespace {

/// Samples of a drawn circle.
constexpr int kCircleSegments = 160;

/// The circle of centre `c` and radius `r` as polylines of `style` (a copy per piece): only
/// the arcs within `far` of `keep`, each split where it leaves that region.
void addCircle(DrawList& list, const Eigen::Vector3d& c, double r, const Eigen::Vector3d& keep,
               double far, float lift, const Polyline& style) {
  Polyline piece = style;
  const auto flush = [&] {
    if (piece.points.size() >= 2) list.polylines.push_back(piece);
    piece.points.clear();
  };
  for (int k = 0; k <= kCircleSegments; ++k) {
    const double phi = 2.0 * M_PI * double(k) / double(kCircleSegments);
    const Eigen::Vector3d p = c + r * Eigen::Vector3d(std::cos(phi), std::sin(phi), 0.0);
    if ((p - keep).norm() > far) {
      flush();
      continue;
    }
    piece.points.push_back(f3(p) + Eigen::Vector3f(0, 0, lift));
  }
  flush();
}

}  // namespace

void SceneView::addCurvature(DrawList& list, const Data& data) const {
  const GraphicalSpec& g = scene_.graphical;
  if (!g.hasCurvature() || !options_.layers.icr) return;
  const Model& m = scene_.model;
  const Palette& pal = palette(options_.theme);
  const BodyCurvature c = bodyCurvature(m, data, g.curvature_body, g.curvature_points);
  if (!c.turning) return;
  const double far = 3.0 * motion_.characteristic;
  const Eigen::Vector3d keep = motion_.bounds.center();
  const float lift = scene_.show.planar ? float(0.06 * motion_.characteristic) : 0.0f;
  const Eigen::Vector3f up(0, 0, lift);
  const float px = worldPerPixel() * options_.scale;
  const auto near = [&](const Eigen::Vector3d& p) { return (p - keep).norm() <= far; };
  const auto marker = [&](const Eigen::Vector3d& at, MarkerShape shape, const Color& color,
                          float size, const std::vector<TextSpan>& text) {
    if (!near(at)) return;
    Marker mk;
    mk.position = f3(at) + up;
    mk.color = color;
    mk.shape = shape;
    mk.size_px = size;
    list.markers.push_back(mk);
    list.texts.push_back(
        label(text, mk.position, Eigen::Vector2f(11, 20), color, pal, kSmallPx + 1, Align::Left));
    names(list, ItemKind::Marker, list.markers.size() - 1);
  };
  const auto plain = [](const std::string& s) {
    TextSpan t;
    t.text = s;
    t.italic = true;
    t.serif = true;
    return std::vector<TextSpan>{t};
  };

  // The two circles, under everything else.
  Polyline inflection;
  inflection.color = pal.acceleration;
  inflection.width_px = kConstructionWidthPx;
  inflection.dashed = true;
  inflection.dash_px = 7.0f;
  inflection.label_obstacle = true;
  addCircle(list, c.inflection_centre, 0.5 * c.inflection_diameter, keep, far, lift, inflection);
  if (c.has_bresse) {
    Polyline bresse = inflection;
    bresse.color = pal.relative_velocity;
    bresse.color.a = 0.7f;
    bresse.width_px = 1.4f;
    bresse.dashed = false;
    bresse.dash_pattern_px = {2.0f, 4.0f};
    addCircle(list, c.bresse_centre, 0.5 * c.bresse_diameter, keep, far, lift, bresse);
  }
  // Euler-Savary: the line from P through each point on to its centre of curvature, and the
  // osculating circle of the point's path.
  for (const PathCurvature& pc : c.points) {
    if (pc.at_pole) continue;
    const Eigen::Vector3d A = pointState(m, data, pc.point).I_r_OP;
    const Eigen::Vector3f a = f3(A) + up;
    const Eigen::Vector3f to = pc.straight ? f3(c.I_r_OP) + up : f3(pc.I_r_OC) + up;
    Polyline ray = icrConstructionLine(to, a, pal.icr, px);
    if (!pc.straight) {
      // Through P as well when P lies beyond the centre of curvature.
      const Eigen::Vector3f p = f3(c.I_r_OP) + up;
      if ((p - a).norm() > (to - a).norm()) ray = icrConstructionLine(p, a, pal.icr, px);
    }
    if (ray.points.size() == 2) list.polylines.push_back(std::move(ray));
    if (pc.straight) continue;
    Polyline osculating;
    osculating.color = pal.angular_velocity;
    osculating.width_px = 1.6f;
    osculating.label_obstacle = true;
    addCircle(list, pc.I_r_OC, pc.radius, keep, far, lift, osculating);
    const std::string name = pointName(m, pc.point);
    marker(pc.I_r_OC, MarkerShape::Dot, pal.angular_velocity, 8.0f, symbol(name, {"0"}, false));
  }
  marker(c.I_r_OP, MarkerShape::Icr, pal.icr, 13.0f, plain("P"));
  marker(c.inflection_centre * 2.0 - c.I_r_OP, MarkerShape::Dot, pal.acceleration, 8.0f,
         plain("W"));
  marker(c.I_r_OQ, MarkerShape::Cross, pal.acceleration, 13.0f, plain("Q"));
}

}  // namespace kinviz::render
