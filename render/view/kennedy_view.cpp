// Kennedy's construction in a scene view (SceneView::addKennedy), for scenes with
// graphical.instant_centres: every instant centre found (kinematics/graphical/
// kennedy_construction.hpp) as a marker labelled I_ij with the links' labels (the ground is
// "1"), and for each secondary centre its two Kennedy lines, each through the two centres it was
// drawn from and on to the centre found. A line through a centre at infinity is the parallel to
// its direction; a centre at infinity is drawn as its direction: a double-headed arrow along it
// labelled I_ij ∞, beside the slider it comes from (or a finite centre of its Kennedy lines).
// Lines are cut to the region around the mechanism that the instant centres markers also keep
// to.

#include <algorithm>
#include <string>
#include <vector>

#include "kinematics/graphical/kennedy_construction.hpp"
#include "kinematics/graphical/link_joints.hpp"
#include "render/view/construction_line.hpp"
#include "render/view/scene_view.hpp"
#include "render/view/view_parts.hpp"

namespace kinviz::render {

namespace {

/// A line through `centres` (at least one finite), drawn over the extent of the finite ones
/// along it plus `past` at both ends; false when there is no such line.
bool kennedyLine(const std::vector<const KennedyCentre*>& centres, double past,
                 std::vector<Eigen::Vector3d>& ends) {
  const KennedyCentre* base = nullptr;
  Eigen::Vector3d dir = Eigen::Vector3d::Zero();
  for (const KennedyCentre* c : centres) {
    if (c->at_infinity) {
      dir = c->direction;
    } else if (!base) {
      base = c;
    } else if (dir.isZero()) {
      const Eigen::Vector3d d = c->I_r_OC - base->I_r_OC;
      if (d.norm() > 1e-12) dir = d.normalized();
    }
  }
  if (!base || dir.isZero()) return false;
  double lo = 0.0, hi = 0.0;
  for (const KennedyCentre* c : centres) {
    if (c->at_infinity) continue;
    const double s = (c->I_r_OC - base->I_r_OC).dot(dir);
    lo = std::min(lo, s);
    hi = std::max(hi, s);
  }
  ends = {base->I_r_OC + (lo - past) * dir, base->I_r_OC + (hi + past) * dir};
  return true;
}

}  // namespace

void SceneView::addKennedy(DrawList& list, const Data& data) const {
  const std::vector<int>& bodies = scene_.graphical.instant_centres;
  if (bodies.empty() || !options_.layers.icr) return;
  const Model& m = scene_.model;
  const Palette& pal = palette(options_.theme);
  const KennedyConstruction k = kennedyConstruction(m, data, bodies);
  const double far = 3.0 * motion_.characteristic;
  const Eigen::Vector3d centre = motion_.bounds.center();
  const float lift = scene_.show.planar ? float(0.06 * motion_.characteristic) : 0.0f;
  const Eigen::Vector3f up(0, 0, lift);
  const float px = worldPerPixel() * options_.scale;
  const auto near = [&](const KennedyCentre& c) {
    return !c.at_infinity && (c.I_r_OC - centre).norm() <= far;
  };
  const auto bodyLabel = [&](int i) { return bodyName(m, bodies[std::size_t(i)]); };
  // The lines first, under the markers: lighter for the line of three known centres.
  Color line = pal.icr;
  line.a = 0.55f;
  // Revealed step by step: the centres found up to the step, the lines of the step alone.
  const int steps = options_.kennedy_steps;
  const auto shown = [&](const KennedyCentre& c) {
    return c.source != KennedyCentre::Source::Kennedy || steps < 0 || c.step < steps;
  };
  for (const auto& [i, j] : k.order) {
    const KennedyCentre& c = k.centre(i, j);
    if (steps >= 0 && c.step != steps - 1) continue;
    for (const int via : {c.k, c.l}) {
      std::vector<Eigen::Vector3d> ends;
      if (!kennedyLine({&k.centre(i, via), &k.centre(via, j), &c}, 20.0 * double(px), ends))
        continue;
      // Cut to the region around the mechanism.
      for (Eigen::Vector3d& e : ends) {
        const Eigen::Vector3d d = e - centre;
        if (d.norm() > far) e = centre + d * (far / d.norm());
      }
      Polyline p;
      p.points = {f3(ends[0]) + up, f3(ends[1]) + up};
      p.color = line;
      p.width_px = 1.2f;
      p.dashed = true;
      p.dash_px = 6.0f;
      list.polylines.push_back(std::move(p));
    }
  }
  // Centres at infinity: their direction, where the centre comes from.
  const std::vector<LinkJoint> joints = linkJoints(m);
  for (int i = 0; i < int(bodies.size()); ++i)
    for (int j = i + 1; j < int(bodies.size()); ++j) {
      const KennedyCentre& c = k.centre(i, j);
      if (c.source == KennedyCentre::Source::Unknown || !c.at_infinity || !shown(c)) continue;
      Eigen::Vector3d at = centre;
      if (c.joint >= 0 && joints[std::size_t(c.joint)].frame >= 0) {
        at = frameState(m, data, joints[std::size_t(c.joint)].frame).I_r_ON;
      } else if (c.k >= 0) {
        for (const KennedyCentre* o : {&k.centre(i, c.k), &k.centre(c.k, j)})
          if (!o->at_infinity && o->source != KennedyCentre::Source::Unknown) at = o->I_r_OC;
      }
      // Beside the slider, on the side away from the mechanism's middle, clear of the block.
      Eigen::Vector3f dir = f3(c.direction);
      if (dir.dot(f3(at - centre)) < 0.0f) dir = -dir;
      Arrow a;
      a.tail = f3(at) + up + dir * (16.0f * px);
      a.head = f3(at) + up + dir * (76.0f * px);
      a.color = pal.icr;
      a.width_px = 1.8f;
      a.head_px = 10.0f;
      a.double_head = true;
      list.arrows.push_back(a);
      std::vector<TextSpan> text = symbol("I", {bodyLabel(i), bodyLabel(j)}, false);
      TextSpan inf;
      inf.text = " \u221e";
      inf.serif = true;
      text.push_back(inf);
      list.texts.push_back(
          label(text, a.head, Eigen::Vector2f(8, 14), pal.icr, pal, kSmallPx + 1, Align::Left));
      names(list, ItemKind::Arrow, list.arrows.size() - 1);
    }
  for (int i = 0; i < int(bodies.size()); ++i)
    for (int j = i + 1; j < int(bodies.size()); ++j) {
      const KennedyCentre& c = k.centre(i, j);
      if (c.source == KennedyCentre::Source::Unknown || !near(c) || !shown(c)) continue;
      Marker mk;
      mk.position = f3(c.I_r_OC) + up;
      mk.color = pal.icr;
      mk.shape =
          c.source == KennedyCentre::Source::Kennedy ? MarkerShape::Icr : MarkerShape::Circle;
      mk.size_px = 12.0f;
      list.markers.push_back(mk);
      list.texts.push_back(label(symbol("I", {bodyLabel(i), bodyLabel(j)}, false), mk.position,
                                 Eigen::Vector2f(11, 20), pal.icr, pal, kSmallPx + 1, Align::Left));
      names(list, ItemKind::Marker, list.markers.size() - 1);
    }
}

}  // namespace kinviz::render
