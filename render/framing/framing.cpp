#include "render/framing/framing.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace kinviz::render {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();

// The view basis of Camera::view(): right, up on screen and forward (towards the scene).
struct Basis {
  Eigen::Vector3d right, up, forward;
};

Basis basis(const FramingView& view) {
  Basis b;
  b.forward = -view.towards_eye.cast<double>().normalized();
  b.right = b.forward.cross(view.up.cast<double>()).normalized();
  b.up = b.right.cross(b.forward);
  return b;
}

// One item in view coordinates relative to a point: a along right, b along screen y (down),
// w along forward; its pixel box.
struct ViewItem {
  double a, b, w;
  Box2 px;
};

std::vector<ViewItem> viewItems(const std::vector<FramingItem>& items, const Basis& basis,
                                const Eigen::Vector3d& origin) {
  std::vector<ViewItem> out;
  out.reserve(items.size());
  for (const FramingItem& it : items) {
    if (!it.world.allFinite() || !std::isfinite(it.px.x0) || !std::isfinite(it.px.x1) ||
        !std::isfinite(it.px.y0) || !std::isfinite(it.px.y1))
      continue;
    const Eigen::Vector3d r = it.world.cast<double>() - origin;
    out.push_back({r.dot(basis.right), -r.dot(basis.up), r.dot(basis.forward), it.px});
  }
  return out;
}

// The pixel range along one image axis of the items at s pixels per world unit, relative to
// the projection of the origin: [min(s c + lo), max(s c + hi)].
struct Range {
  double lo = kInf, hi = -kInf;
  double size() const { return hi - lo; }
  double mid() const { return 0.5 * (lo + hi); }
};

Range rangeX(const std::vector<ViewItem>& items, double s) {
  Range r;
  for (const ViewItem& it : items) {
    r.lo = std::min(r.lo, s * it.a + it.px.x0);
    r.hi = std::max(r.hi, s * it.a + it.px.x1);
  }
  return r;
}

Range rangeY(const std::vector<ViewItem>& items, double s) {
  Range r;
  for (const ViewItem& it : items) {
    r.lo = std::min(r.lo, s * it.b + it.px.y0);
    r.hi = std::max(r.hi, s * it.b + it.px.y1);
  }
  return r;
}

// Orthographic scale (pixels per world unit) with a free target: the largest s <= s_cap with
// both ranges inside the budgets. excess(s) is convex in s, so the feasible s form an interval
// and its upper end is found by bisection from a feasible point.
double orthographicScaleFree(const std::vector<ViewItem>& items, double budget_x, double budget_y,
                             double s_cap) {
  const auto excess = [&](double s) {
    return std::max(rangeX(items, s).size() - budget_x, rangeY(items, s).size() - budget_y);
  };
  if (excess(s_cap) <= 0) return s_cap;
  if (excess(0.0) > 0) {
    // The pixel boxes alone do not fit: the world extent gets half the image.
    Range wx, wy;
    for (const ViewItem& it : items) {
      wx.lo = std::min(wx.lo, it.a), wx.hi = std::max(wx.hi, it.a);
      wy.lo = std::min(wy.lo, it.b), wy.hi = std::max(wy.hi, it.b);
    }
    const double s = 0.5 * std::min(budget_x / std::max(wx.size(), 1e-12),
                                    budget_y / std::max(wy.size(), 1e-12));
    return std::min(s, s_cap);
  }
  double lo = 0.0, hi = s_cap;
  for (int k = 0; k < 64; ++k) {
    const double mid = 0.5 * (lo + hi);
    (excess(mid) <= 0 ? lo : hi) = mid;
  }
  return lo;
}

// Orthographic scale around a fixed target (items relative to it): every item's constraint
// s c + hi <= half_budget and s c + lo >= -half_budget bounds s from above in closed form.
double orthographicScaleFixed(const std::vector<ViewItem>& items, const Range& x, const Range& y,
                              double s_cap) {
  double s = s_cap;
  // s c + hi <= r.hi and s c + lo >= r.lo.
  const auto bound = [&](double c, double lo, double hi, const Range& r) {
    if (c > 0 && r.hi - hi > 0) s = std::min(s, (r.hi - hi) / c);
    if (c < 0 && lo - r.lo > 0) s = std::min(s, (lo - r.lo) / -c);
  };
  for (const ViewItem& it : items) {
    bound(it.a, it.px.x0, it.px.x1, x);
    bound(it.b, it.px.y0, it.px.y1, y);
  }
  return s;
}

// Perspective: the smallest eye distance d from the target (items relative to it) at which
// every item fits; f pixels per unit of lateral offset over depth. Depth of an item: d + w.
double perspectiveDistance(const std::vector<ViewItem>& items, double f, const Range& x,
                           const Range& y, double d_min) {
  double d = d_min;
  const auto bound = [&](double c, double w, double lo, double hi, const Range& r) {
    // f c / (d + w) + hi <= r.hi and f c / (d + w) + lo >= r.lo (r contains 0).
    if (c > 0 && r.hi - hi > 0) d = std::max(d, f * c / (r.hi - hi) - w);
    if (c < 0 && lo - r.lo > 0) d = std::max(d, f * -c / (lo - r.lo) - w);
  };
  for (const ViewItem& it : items) {
    bound(it.a, it.w, it.px.x0, it.px.x1, x);
    bound(it.b, it.w, it.px.y0, it.px.y1, y);
  }
  return d;
}

// Near and far planes around the items' depths (from the eye).
void depthPlanes(Camera& c, const std::vector<FramingItem>& items) {
  const Eigen::Vector3f forward = (c.target - c.eye).normalized();
  float near_z = std::numeric_limits<float>::infinity(), far_z = 0.0f, radius = 0.0f;
  for (const FramingItem& it : items) {
    if (!it.world.allFinite()) continue;
    const float z = (it.world - c.eye).dot(forward);
    near_z = std::min(near_z, z);
    far_z = std::max(far_z, z);
    radius = std::max(radius, (it.world - c.target).norm());
  }
  if (!std::isfinite(near_z)) near_z = far_z = (c.target - c.eye).norm();
  // Room beyond the items for what is drawn around them (the ground grid).
  c.near_plane = std::max(0.01f, std::min(0.5f * near_z, near_z - radius - 1.0f));
  c.far_plane = far_z + radius + 1.0f;
}

}  // namespace

Camera frameItems(const std::vector<FramingItem>& items, const FramingView& view) {
  const Basis b = basis(view);
  const double W = double(view.width), H = double(view.height);
  const double margin = std::clamp(double(view.margin_px), 0.0, 0.45 * std::min(W, H));
  // Where the content may go, relative to the image centre (at least a tenth of the image).
  const auto room = [&](double size, float lo, float hi) {
    Range r{margin + std::max(0.0, double(lo)) - 0.5 * size,
            0.5 * size - margin - std::max(0.0, double(hi))};
    if (r.size() < 0.1 * size) r = {-0.05 * size + r.mid(), 0.05 * size + r.mid()};
    return r;
  };
  const Range room_x = room(W, view.reserve_left, view.reserve_right);
  const Range room_y = room(H, view.reserve_top, view.reserve_bottom);
  const double min_half = std::max(double(view.min_half_height), 1e-9);

  Camera c;
  c.projection = view.projection;
  c.fovy_deg = view.fovy_deg;
  c.up = b.up.cast<float>();

  // Depth of the target: the middle of the items' depths (or the fixed target).
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  if (view.target) target = view.target->cast<double>();
  std::vector<ViewItem> rel = viewItems(items, b, target);
  if (!view.target && !rel.empty()) {
    Range w;
    for (const ViewItem& it : rel) w.lo = std::min(w.lo, it.w), w.hi = std::max(w.hi, it.w);
    target += w.mid() * b.forward;
    rel = viewItems(items, b, target);
  }

  if (view.projection == Projection::Orthographic) {
    const double s_cap = H / (2.0 * min_half);
    double s = s_cap;
    if (!rel.empty()) {
      s = view.target ? orthographicScaleFixed(rel, room_x, room_y, s_cap)
                      : orthographicScaleFree(rel, room_x.size(), room_y.size(), s_cap);
      if (!(s > 0)) s = s_cap;
      if (!view.target) {
        // Centre the content in its room: its pixel range's middle goes to the room's.
        target += (rangeX(rel, s).mid() - room_x.mid()) / s * b.right -
                  (rangeY(rel, s).mid() - room_y.mid()) / s * b.up;
      }
    }
    c.half_height = float(H / (2.0 * s));
    double radius = 0.0;
    for (const FramingItem& it : items)
      if (it.world.allFinite())
        radius = std::max(radius, (it.world.cast<double>() - target).norm());
    c.target = target.cast<float>();
    c.eye = (target - (4.0 * radius + 1.0) * b.forward).cast<float>();
    depthPlanes(c, items);
    return c;
  }

  const double tan_half = std::tan(0.5 * double(view.fovy_deg) * kPi / 180.0);
  const double f = H / (2.0 * tan_half);
  const auto distance = [&](const std::vector<ViewItem>& r) {
    double d_min = min_half / tan_half;
    double radius = 0.0;
    for (const ViewItem& it : r) radius = std::max(radius, std::hypot(it.a, it.b, it.w));
    // Every item in front of the eye, by a little.
    for (const ViewItem& it : r) d_min = std::max(d_min, -it.w + 0.05 * std::max(radius, 0.1));
    return perspectiveDistance(r, f, room_x, room_y, d_min);
  };
  double d = distance(rel);
  if (!view.target && !rel.empty()) {
    // Centre the content in a few steps: move the target by the pixel offset of the content's
    // middle at the target's depth, then solve the distance again.
    for (int k = 0; k < 6; ++k) {
      Range x, y;
      for (const ViewItem& it : rel) {
        const double z = d + it.w;
        x.lo = std::min(x.lo, f * it.a / z + it.px.x0),
        x.hi = std::max(x.hi, f * it.a / z + it.px.x1);
        y.lo = std::min(y.lo, f * it.b / z + it.px.y0),
        y.hi = std::max(y.hi, f * it.b / z + it.px.y1);
      }
      target += ((x.mid() - room_x.mid()) * b.right - (y.mid() - room_y.mid()) * b.up) * (d / f);
      rel = viewItems(items, b, target);
      d = distance(rel);
    }
  }
  c.target = target.cast<float>();
  c.eye = (target - d * b.forward).cast<float>();
  c.half_height = float(d * tan_half);
  depthPlanes(c, items);
  return c;
}

}  // namespace kinviz::render
