// The textbook ground: a hatched ground line, a pin support (a pin on a triangle on hatched
// ground) and slider guides (two lines along a prismatic joint's axis), drawn under the bodies.
#include <algorithm>
#include <cmath>

#include "render/view/annotations/annotation_parts.hpp"

namespace kinviz::render {

namespace {

constexpr float kPinHeightPx = 22.0f;
constexpr float kPinRadiusPx = 5.5f;
constexpr float kGuideHalfWidthPx = 12.0f;

}  // namespace

void addGround(DrawList& list, const AnnotationContext& c, const Annotation& a) {
  const Eigen::Vector3d A = c.place(a.from), B = c.place(a.to);
  const Eigen::Vector3d u = B - A;
  Eigen::Vector3d n = c.view.cross(u);  // left of A -> B on the picture
  if (!(u.norm() > 1e-12) || n.norm() < 1e-9 * u.norm()) return;
  n.normalize();
  list.polylines.push_back(
      annotationLine({A + c.under, B + c.under}, c.pal.text, kGroundLinePx, false));
  addHatches(list, c, A, B, a.hatch_left ? n : Eigen::Vector3d(-n));
}

void addPin(DrawList& list, const AnnotationContext& c, const Annotation& a) {
  const Eigen::Vector3d P = c.place(a.at);
  const Eigen::Vector3d g = a.towards == Towards::Down   ? Eigen::Vector3d(-c.up)
                            : a.towards == Towards::Up   ? c.up
                            : a.towards == Towards::Left ? Eigen::Vector3d(-c.right)
                                                         : c.right;
  const Eigen::Vector3d e = g.cross(c.view).normalized();
  const double h = a.size > 0 ? a.size : kPinHeightPx * c.px;
  const Eigen::Vector3d B1 = P + h * g + 0.6 * h * e, B2 = P + h * g - 0.6 * h * e;
  // The sides start at the pin's ring.
  const double r = kPinRadiusPx * c.px;
  const Eigen::Vector3d S1 = P + r * (B1 - P).normalized(), S2 = P + r * (B2 - P).normalized();
  list.polylines.push_back(annotationLine({S1 + c.under, B1 + c.under, B2 + c.under, S2 + c.under},
                                          c.pal.text, kAnnotationLinePx, false));
  const Eigen::Vector3d G1 = P + h * g + 1.05 * h * e, G2 = P + h * g - 1.05 * h * e;
  list.polylines.push_back(
      annotationLine({G1 + c.under, G2 + c.under}, c.pal.text, kGroundLinePx, false));
  addHatches(list, c, G1, G2, g);
  // The pin, unless a joint's pin is drawn there already.
  const Eigen::Vector3f at = (P + 0.4 * c.lift).cast<float>();
  const bool pinned = std::any_of(list.markers.begin(), list.markers.end(), [&](const Marker& m) {
    return m.shape == MarkerShape::Circle &&
           (m.position.head<2>() - at.head<2>()).norm() < 1e-3f * float(c.px);
  });
  if (!pinned) {
    Marker pin;
    pin.position = at;
    pin.color = c.pal.pin;
    pin.shape = MarkerShape::Circle;
    pin.size_px = 11.0f;
    list.markers.push_back(pin);
  }
}

void addSliderGuide(DrawList& list, const AnnotationContext& c, const Annotation& a) {
  const Node& node = c.scene.model.nodes[std::size_t(a.node)];
  const NodeState& s = c.data.nodes[std::size_t(a.node)];
  const Eigen::Vector3d axis = (s.R_IN * node.axis).normalized();
  Eigen::Vector3d e = c.view.cross(axis);  // across the guide, on the picture
  if (e.norm() < 1e-6) return;             // sliding along the line of sight
  e.normalize();
  const double q = c.data.q[std::size_t(a.coordinate)].v;
  double lo = q, hi = q;
  if (std::size_t(a.coordinate) < c.motion.coordinate_ranges.size()) {
    lo = std::min(lo, c.motion.coordinate_ranges[std::size_t(a.coordinate)].first);
    hi = std::max(hi, c.motion.coordinate_ranges[std::size_t(a.coordinate)].second);
  }
  // The slider's extent across and along the guide: its boxes, else a default width.
  double across_lo = 0, across_hi = 0, along_lo = 0, along_hi = 0;
  bool box = false;
  for (const BodySpec& b : c.scene.bodies) {
    if (b.frame != a.frame || b.shape != BodyShape::Box) continue;
    const Eigen::Matrix3d R = s.R_IN * b.R;
    const Eigen::Vector3d centre = s.R_IN * b.offset;
    double half_e = 0, half_a = 0;
    for (int i = 0; i < 3; ++i) {
      half_e += 0.5 * b.size(i) * std::abs(R.col(i).dot(e));
      half_a += 0.5 * b.size(i) * std::abs(R.col(i).dot(axis));
    }
    const double ce = centre.dot(e), ca = centre.dot(axis);
    across_lo = box ? std::min(across_lo, ce - half_e) : ce - half_e;
    across_hi = box ? std::max(across_hi, ce + half_e) : ce + half_e;
    along_lo = box ? std::min(along_lo, ca - half_a) : ca - half_a;
    along_hi = box ? std::max(along_hi, ca + half_a) : ca + half_a;
    box = true;
  }
  const double line = (0.5 * kGroundLinePx + 0.5) * c.px;
  if (a.size > 0) {
    const double mid = 0.5 * (across_lo + across_hi);
    across_lo = mid - 0.5 * a.size;
    across_hi = mid + 0.5 * a.size;
  } else if (!box) {
    across_lo = -kGuideHalfWidthPx * c.px;
    across_hi = kGuideHalfWidthPx * c.px;
  } else {
    across_lo -= line;
    across_hi += line;
  }
  const double margin = std::max(0.1 * (hi - lo), 12.0 * c.px);
  const Eigen::Vector3d origin = s.I_r_ON - q * axis;  // where the coordinate is 0
  const Eigen::Vector3d start = origin + (lo + along_lo - margin) * axis,
                        end = origin + (hi + along_hi + margin) * axis;
  for (const double across : {across_hi, across_lo}) {
    const Eigen::Vector3d A = start + across * e, B = end + across * e;
    list.polylines.push_back(
        annotationLine({A + c.under, B + c.under}, c.pal.text, kGroundLinePx, false));
    if (a.hatched) addHatches(list, c, A, B, across == across_hi ? e : Eigen::Vector3d(-e));
  }
}

}  // namespace kinviz::render
