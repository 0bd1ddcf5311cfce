// Angle arcs (between two directions, or spanning a joint coordinate) and right-angle marks.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "render/view/annotations/annotation_parts.hpp"

namespace kinviz::render {

namespace {

constexpr float kArcRadiusPx = 40.0f;
constexpr float kRightAnglePx = 13.0f;
constexpr float kLabelGapPx = 15.0f;
constexpr float kArrowPx = 12.0f;

// The arc of `angle` (signed, about `normal`) from `start` at `centre`: the polyline, an
// arrowhead at its end (arrow), the `start` side as a dashed line (reference) and the label
// beyond the middle of the arc.
void drawArc(DrawList& list, const AnnotationContext& c, const Eigen::Vector3d& centre,
             const Eigen::Vector3d& start, const Eigen::Vector3d& normal, double angle,
             double radius, const Annotation& a) {
  std::vector<Eigen::Vector3d> pts = arcPoints(centre + c.lift, start, normal, angle, radius);
  if (pts.size() < 2) return;
  list.polylines.push_back(annotationLine(pts, c.pal.text, kAnnotationLinePx, true));
  const ItemRef arc{ItemKind::Polyline, int(list.polylines.size() - 1)};
  if (a.reference) {
    Polyline ref = annotationLine({centre + c.lift, centre + c.lift + 1.35 * radius * start},
                                  c.pal.text, 1.2f, true);
    ref.dashed = true;
    ref.dash_px = 5.0f;
    ref.color.a = 0.75f;
    list.polylines.push_back(ref);
  }
  if (a.arrow) {
    // The head's tail a head length back along the arc (at most half the arc).
    const double end_radius = (pts.back() - centre - c.lift).norm();
    const double back = std::min(0.5 * std::abs(angle), kArrowPx * c.px / end_radius);
    const double phi = angle - std::copysign(back, angle);
    const Eigen::Vector3d across = normal.cross(start);
    Arrow head;
    head.tail = (centre + c.lift + end_radius * (std::cos(phi) * start + std::sin(phi) * across))
                    .cast<float>();
    head.head = pts.back().cast<float>();
    head.color = c.pal.text;
    head.quantity = Quantity::Other;
    head.width_px = kAnnotationLinePx;
    head.head_px = kAnnotationHeadPx;
    list.arrows.push_back(head);
  }
  if (a.has_label && !a.label.empty()) {
    const double half = 0.5 * angle;
    const Eigen::Vector3d mid_dir = std::cos(half) * start + std::sin(half) * normal.cross(start);
    const double r = (pts[pts.size() / 2] - centre - c.lift).norm();
    Text t = annotationText(a.label, centre + c.lift + (r + kLabelGapPx * c.px) * mid_dir,
                            Eigen::Vector2f(0, 7), c, arc);
    for (TextSpan& span : t.spans) span.bold = false;  // an angle, not a vector
    list.texts.push_back(t);
  }
}

}  // namespace

void addAngle(DrawList& list, const AnnotationContext& c, const Annotation& a) {
  const Eigen::Vector3d centre = a.has_at ? c.place(a.at) : c.vertexOf(a.from_dir);
  Eigen::Vector3d u = c.direction(a.from_dir), w = c.direction(a.to_dir);
  if (!(u.norm() > 1e-12) || !(w.norm() > 1e-12)) return;  // a direction of zero length
  u.normalize();
  w.normalize();
  Eigen::Vector3d n = u.cross(w);
  const double angle = std::atan2(n.norm(), u.dot(w));
  if (!(angle > 1e-6)) return;  // parallel: no arc to draw
  if (n.norm() < 1e-9) {
    // Opposite directions: the half turn in the picture's plane.
    n = c.view - c.view.dot(u) * u;
    if (n.norm() < 1e-9) n = u.unitOrthogonal();
  }
  n.normalize();
  drawArc(list, c, centre, u, n, angle, a.size > 0 ? a.size : kArcRadiusPx * c.px, a);
}

void addJointAngle(DrawList& list, const AnnotationContext& c, const Annotation& a) {
  const Node& node = c.scene.model.nodes[std::size_t(a.node)];
  const NodeState& s = c.data.nodes[std::size_t(a.node)];
  const Eigen::Vector3d axis = node.axis.normalized();
  // The zero direction: the node's x axis (y for a joint about x), perpendicular to the axis.
  Eigen::Vector3d ref = Eigen::Vector3d::UnitX() - axis.x() * axis;
  if (ref.norm() < 0.3) ref = Eigen::Vector3d::UnitY() - axis.y() * axis;
  ref.normalize();
  const double q = c.data.q[std::size_t(a.coordinate)].v;
  if (!std::isfinite(q)) return;
  const Eigen::Vector3d normal = s.R_IN * axis;
  // The parent's axis: the child's turned back by q.
  const Eigen::Vector3d parent = s.R_IN * (Eigen::AngleAxisd(-q, axis) * ref);
  if (std::abs(q) < 1e-9) return;  // nothing spanned
  drawArc(list, c, s.I_r_ON, parent, normal, q, a.size > 0 ? a.size : kArcRadiusPx * c.px, a);
}

void addRightAngle(DrawList& list, const AnnotationContext& c, const Annotation& a) {
  const Eigen::Vector3d o = (a.has_at ? c.place(a.at) : c.vertexOf(a.from_dir)) + c.lift;
  Eigen::Vector3d u = c.direction(a.from_dir), w = c.direction(a.to_dir);
  if (!(u.norm() > 1e-12) || !(w.norm() > 1e-12)) return;
  u.normalize();
  w.normalize();
  if (u.cross(w).norm() < 1e-6) return;  // parallel: no corner
  // Along the true directions: a mark of directions that are not perpendicular shows it.
  const double side = a.size > 0 ? a.size : kRightAnglePx * c.px;
  list.polylines.push_back(annotationLine({o + side * u, o + side * (u + w), o + side * w},
                                          c.pal.text, kAnnotationLinePx, true));
}

}  // namespace kinviz::render
