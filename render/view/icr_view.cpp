// The instantaneous centres of a scene view (SceneView::addIcr): each shown body's ICR (I with
// the subscripts of ground 1 and the body, as an instant centre is named) with
// its construction lines to the velocities of its points, the instant centres of every pair of
// the listed bodies (Kennedy), and the fixed and moving centrodes from the motion samples.

#include "render/view/scene_view.hpp"

#include <string>
#include <vector>

#include "kinematics/algorithm/icr.hpp"
#include "render/view/construction_line.hpp"
#include "render/view/view_parts.hpp"

namespace kinviz::render {

void SceneView::addIcr(DrawList& list, const Data& data) const {
  const Model& m = scene_.model;
  const DisplaySpec& show = scene_.show;
  const Palette& pal = palette(options_.theme);
  const double far = 4.0 * motion_.characteristic;
  const Eigen::Vector3d centre = motion_.bounds.center();
  const float lift = show.planar ? float(0.06 * motion_.characteristic) : 0.0f;
  // A marker outside the picture would leave only its label, pushed to the edge.
  const auto onScreen = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector3f px = camera_.project(f3(p), list.width, list.height);
    return px.x() >= 0 && px.y() >= 0 && px.x() <= float(list.width) &&
           px.y() <= float(list.height);
  };
  if (options_.layers.icr) {
    for (int f : show.icr) {
      const NodeState s = frameState(m, data, f);
      const Icr icr = planarIcr(s);
      if (icr.at_infinity || icr.at_rest || (icr.I_r_OC - centre).norm() > far ||
          !onScreen(icr.I_r_OC))
        continue;
      Marker mk;
      mk.position = f3(icr.I_r_OC) + Eigen::Vector3f(0, 0, lift);
      mk.color = pal.icr;
      mk.shape = MarkerShape::Icr;
      mk.size_px = 16.0f;
      list.markers.push_back(mk);
      const std::vector<TextSpan> text =
          itemLabel(scene_.labels.icr, f, symbol("I", {bodyName(m, 0), bodyName(m, f)}, false));
      if (!text.empty()) {
        list.texts.push_back(
            label(text, mk.position, Eigen::Vector2f(14, 24), pal.icr, pal, kLabelPx, Align::Left));
        names(list, ItemKind::Marker, list.markers.size() - 1);
      }
      // The construction: each velocity is perpendicular to the line from the ICR.
      const float px = worldPerPixel() * options_.scale;
      for (int p : show.velocity) {
        if (m.points[p].frame != f) continue;
        const Eigen::Vector3f at = f3(pointState(m, data, p).I_r_OP) + Eigen::Vector3f(0, 0, lift);
        Polyline ray = icrConstructionLine(mk.position, at, pal.icr, px);
        if (ray.points.size() == 2) list.polylines.push_back(std::move(ray));
      }
    }
    // Instant centres of every pair of the listed bodies (Kennedy), I counts as body "1".
    const std::vector<int>& bodies = show.instant_centres;
    for (std::size_t i = 0; i < bodies.size(); ++i) {
      for (std::size_t j = i + 1; j < bodies.size(); ++j) {
        const Icr icr = relativeIcr(frameState(m, data, bodies[i]), frameState(m, data, bodies[j]));
        if (icr.at_infinity || icr.at_rest || (icr.I_r_OC - centre).norm() > far ||
            !onScreen(icr.I_r_OC))
          continue;
        Marker mk;
        mk.position = f3(icr.I_r_OC) + Eigen::Vector3f(0, 0, lift);
        mk.color = pal.icr;
        mk.shape = MarkerShape::Icr;
        mk.size_px = 13.0f;
        list.markers.push_back(mk);
        list.texts.push_back(
            label(symbol("I", {bodyName(m, bodies[i]), bodyName(m, bodies[j])}, false), mk.position,
                  Eigen::Vector2f(12, 22), pal.icr, pal, kSmallPx + 2, Align::Left));
        names(list, ItemKind::Marker, list.markers.size() - 1);
      }
    }
  }
  if (options_.layers.centrodes) {
    for (std::size_t i = 0; i < show.centrodes.size(); ++i) {
      const auto [frame, rel] = show.centrodes[i];
      const NodeState ref = frameState(m, data, rel), body = frameState(m, data, frame);
      for (const auto& piece : motion_.centrodes[i].fixed) {
        Polyline line;
        line.color = pal.fixed_centrode;
        line.width_px = 2.0f;
        line.on_top = true;  // visible over the bodies (a wheel's rim hides its moving centrode)
        for (const auto& p : piece)
          line.points.push_back(f3(ref.I_r_ON + ref.R_IN * p.cast<double>()));
        list.polylines.push_back(line);
      }
      for (const auto& piece : motion_.centrodes[i].moving) {
        Polyline line;
        line.color = pal.moving_centrode;
        line.width_px = 2.0f;
        line.dashed = true;
        line.on_top = true;
        for (const auto& p : piece) line.points.push_back(f3(body.I_r_ON + body.R_IN * p));
        list.polylines.push_back(line);
      }
    }
  }
}

}  // namespace kinviz::render
