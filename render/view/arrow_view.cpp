// The arrows of a scene view (SceneView::addArrows): velocities, velocity sums (v_Q = v_P +
// omega x r_PQ head to tail), accelerations, angular velocities (a curved arrow when along the
// line of sight) and the rotor thrusts of quadrotors, each labelled with its symbol.

#include "render/view/scene_view.hpp"

#include <cmath>
#include <string>
#include <vector>

#include "render/view/view_parts.hpp"

namespace kinviz::render {

namespace {

constexpr double kPi = 3.14159265358979323846;

}  // namespace

void SceneView::addArrows(DrawList& list, const Data& data) const {
  const Model& m = scene_.model;
  const DisplaySpec& show = scene_.show;
  const SceneLabels& labels = scene_.labels;
  const Palette& pal = palette(options_.theme);
  const float lift = show.planar ? float(0.05 * motion_.characteristic) : 0.0f;
  const auto arrow = [&](const Eigen::Vector3d& tail, const Eigen::Vector3d& vec,
                         const Color& color, Quantity q, const std::vector<TextSpan>& text,
                         bool double_head = false, bool label_at_middle = false) {
    // Shorter than a pixel (a point at rest, up to rounding): no arrow, so no orphan label.
    if (vec.norm() < 1e-9 || vec.norm() < double(worldPerPixel() * options_.scale)) return;
    Arrow a;
    a.tail = f3(tail);
    a.head = f3(tail + vec);
    a.tail.z() += lift;
    a.head.z() += lift;
    a.color = color;
    a.quantity = q;
    a.width_px = kArrowWidthPx;
    a.head_px = kArrowHeadPx;
    a.double_head = double_head;
    list.arrows.push_back(a);
    if (text.empty()) return;
    const Eigen::Vector3f p0 = camera_.project(a.tail, list.width, list.height);
    const Eigen::Vector3f p1 = camera_.project(a.head, list.width, list.height);
    Eigen::Vector2f d(p1.x() - p0.x(), p1.y() - p0.y());
    // A short arrow's label comes in towards the tail, so it does not jump across when the
    // arrow turns through zero length.
    const float reach = shortArrowReach(d.norm(), options_.scale);
    d = d.norm() > 1e-3f ? Eigen::Vector2f(d.normalized()) : Eigen::Vector2f(1, 0);
    if (label_at_middle) {
      // Beside the middle, on the arrow's right-hand side (screen space).
      const Eigen::Vector2f n(-d.y(), d.x());
      list.texts.push_back(label(text, 0.5f * (a.tail + a.head),
                                 n * (20.0f * reach) + Eigen::Vector2f(0, 7), color, pal));
    } else {
      list.texts.push_back(
          label(text, a.head, d * (16.0f * reach) + Eigen::Vector2f(0, 7), color, pal));
    }
    names(list, ItemKind::Arrow, list.arrows.size() - 1);
  };
  // Scales are world units per unit of the quantity, or pixels per unit (scale: {units: pixels}).
  const double unit = show.scale_in_pixels ? double(worldPerPixel()) : 1.0;
  const double vs = show.velocity_scale * options_.velocity_scale * unit;
  const double as = show.acceleration_scale * options_.acceleration_scale * unit;
  const double ws = show.angular_velocity_scale * options_.angular_velocity_scale * unit;
  if (options_.layers.velocity) {
    for (int p : show.velocity) {
      const PointState s = pointState(m, data, p);
      arrow(s.I_r_OP, s.I_v_P * vs, pal.velocity, Quantity::Velocity,
            itemLabel(labels.velocity, p, symbol("v", {pointName(m, p)})));
    }
    for (const VelocitySum& sum : show.velocity_sums) {
      // v_Q = v_P + omega x r_PQ, drawn head to tail at Q.
      const PointState Q = pointState(m, data, sum.point), P = pointState(m, data, sum.base);
      const NodeState body = frameState(m, data, sum.frame);
      const Eigen::Vector3d wxr = body.I_omega_IN.cross(Q.I_r_OP - P.I_r_OP);
      const std::size_t arrows_before = list.arrows.size();
      arrow(Q.I_r_OP, P.I_v_P * vs, pal.velocity, Quantity::Velocity, {});
      const bool copied = list.arrows.size() > arrows_before;
      // The relative part names its body's angular velocity: omega_B x r_PQ.
      std::vector<TextSpan> t = symbol("\u03c9", {frameName(m, sum.frame)}, true);
      t.push_back({" \u00d7 ", Script::Normal, false, false, true});
      const auto r = symbol("r", {pointName(m, sum.base), pointName(m, sum.point)});
      t.insert(t.end(), r.begin(), r.end());
      arrow(Q.I_r_OP + P.I_v_P * vs, wxr * vs, pal.relative_velocity, Quantity::Velocity,
            itemLabel(labels.sum_relative, sum.point, std::move(t)), false, true);
      // Label the copied v_P at its middle.
      const std::vector<TextSpan> base =
          itemLabel(labels.sum_base, sum.point, symbol("v", {pointName(m, sum.base)}));
      if (copied && !base.empty()) {
        const Eigen::Vector3f mid = f3(Q.I_r_OP + 0.5 * P.I_v_P * vs) + Eigen::Vector3f(0, 0, lift);
        list.texts.push_back(
            label(base, mid, Eigen::Vector2f(-14, -10), pal.velocity, pal, kLabelPx, Align::Right));
        names(list, ItemKind::Arrow, arrows_before);
      }
    }
  }
  if (options_.layers.acceleration) {
    for (int p : show.acceleration) {
      const PointState s = pointState(m, data, p);
      arrow(s.I_r_OP, s.I_a_P * as, pal.acceleration, Quantity::Acceleration,
            itemLabel(labels.acceleration, p, symbol("a", {pointName(m, p)})));
    }
  }
  if (options_.layers.angular_velocity) {
    const Eigen::Vector3d view = (camera_.eye - camera_.target).cast<double>().normalized();
    for (int f : show.angular_velocity) {
      const NodeState s = frameState(m, data, f);
      const auto text =
          itemLabel(labels.angular_velocity, f, symbol("\u03c9", {"I", frameName(m, f)}));
      if (std::abs(s.I_omega_IN.normalized().dot(view)) > 0.95 && s.I_omega_IN.norm() > 1e-9) {
        // Along the line of sight: a curved arrow around the origin, turning with omega.
        const double sign = s.I_omega_IN.dot(view) > 0 ? 1.0 : -1.0;
        const double r = 34.0 * worldPerPixel() * options_.scale;
        Polyline arc;
        arc.color = pal.angular_velocity;
        arc.width_px = kArrowWidthPx * 0.8f;
        const int n = 40;
        const Eigen::Vector3d ex = camera_.up.cast<double>().cross(view).normalized();
        const Eigen::Vector3d ey = view.cross(ex);
        for (int k = 0; k <= n; ++k) {
          const double a = -0.25 * kPi + sign * 1.4 * kPi * double(k) / n;
          arc.points.push_back(f3(s.I_r_ON + r * (std::cos(a) * ex + std::sin(a) * ey)) +
                               Eigen::Vector3f(0, 0, lift));
        }
        const Eigen::Vector3f end = arc.points.back(), before = arc.points[n - 3];
        list.polylines.push_back(arc);
        Arrow tip;
        tip.tail = before;
        tip.head = end + (end - before) * 0.8f;
        tip.color = pal.angular_velocity;
        tip.quantity = Quantity::AngularVelocity;
        tip.width_px = kArrowWidthPx * 0.8f;
        tip.head_px = 13.0f;
        list.arrows.push_back(tip);
        if (!text.empty()) {
          list.texts.push_back(
              label(text, f3(s.I_r_ON), Eigen::Vector2f(0, -48), pal.angular_velocity, pal));
          names(list, ItemKind::Polyline, list.polylines.size() - 1);
        }
        continue;
      }
      arrow(s.I_r_ON, s.I_omega_IN * ws, pal.angular_velocity, Quantity::AngularVelocity, text,
            true);
    }
  }
  // Rotor thrusts f_1 ... f_4 of the quadrotors (kinematics/quadrotor/quadrotor.hpp): along z_B at
  // the rotors (on x_B, y_B, -x_B, -y_B), 0.15 m per newton.
  const Color thrust = options_.theme == Theme::Dark ? rgb(0xf06292) : rgb(0xc2185b);
  for (std::size_t i = 0; i < m.quadrotors.size() && i < data.quadrotors.size(); ++i) {
    const QuadrotorSpec& q = m.quadrotors[i];
    const NodeState b = frameState(m, data, q.frame);
    const Eigen::Vector3d at[4] = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                                   -Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitY()};
    for (int k = 0; k < 4; ++k)
      arrow(b.I_r_ON + b.R_IN * (q.body.arm * at[k]),
            b.R_IN.col(2) * (0.15 * data.quadrotors[i].thrust(k)), thrust, Quantity::Other,
            symbol("f", {std::to_string(k + 1)}));
  }
}

}  // namespace kinviz::render
