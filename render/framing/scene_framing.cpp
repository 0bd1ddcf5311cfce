// Auto-framing of a scene view (the SceneView members declared for it in scene_view.hpp): the
// view direction comes from the scene (the planar front view or the camera's orbit), the size
// and target from frameItems (framing.hpp) on everything the view draws (framing_items.hpp):
// over the whole motion for an animation (decided once, so the framing is steady over a
// render's frames), or on the one picture of a still figure (frameFor). The side of each torque
// arc is decided once here too, from the motion's samples (render/view/torque_arc_side.hpp). Hidden
// layers draw nothing and so take no room. Left out: the grid (a backdrop), the legend (placed in a
// corner by the picture itself), instantaneous centres and centrodes (they run off to infinity and
// are drawn where they fall in the picture). The legend then goes in a corner the content leaves
// free (a body's ICR near the mechanism is framed after all, with its label: its construction
// lines meet there); when none is, the fit is made again with a strip along one side kept free for
// it (the side that costs the least size), and that corner is the legend's, in stills too. --zoom
// and
// --pan then act on the fitted camera.
// A scene that fixes its camera's eye or half height keeps the sizing from its motion bounds.

#include <algorithm>
#include <cmath>
#include <optional>

#include "kinematics/algorithm/icr.hpp"
#include "render/finish/picture.hpp"
#include "render/framing/framing.hpp"
#include "render/framing/framing_focus.hpp"
#include "render/framing/framing_items.hpp"
#include "render/text/text_layout.hpp"
#include "render/view/dynamics_view.hpp"
#include "render/view/scene_view.hpp"

namespace kinviz::render {

namespace {

constexpr double kPi = 3.14159265358979323846;

Eigen::Vector3f f3(const Eigen::Vector3d& v) {
  return v.cast<float>();
}

// The legend's distance from the image's edges (legend_view.cpp), pixels at scale 1.
constexpr float legendPadPx = 16.0f;

// The size of the legend of `list`: the box of its screen-space lines (each starts with the
// legend's line sample).
Eigen::Vector2f legendSize(const DrawList& list, const FontSet& fonts) {
  Box2 box{INFINITY, INFINITY, -INFINITY, -INFINITY};
  for (const Text& t : list.texts) {
    if (!t.screen_space || t.spans.empty() || t.spans[0].text.rfind("\u2501", 0) != 0) continue;
    const TextLayout layout = layoutText(t.spans, t.size_px * list.scale, t.align, fonts);
    const Eigen::Vector2f o = t.anchor.head<2>() + t.offset_px * list.scale;
    box.x0 = std::min(box.x0, o.x() + layout.ink_x0),
    box.x1 = std::max(box.x1, o.x() + layout.ink_x1);
    box.y0 = std::min(box.y0, o.y() + layout.ink_y0),
    box.y1 = std::max(box.y1, o.y() + layout.ink_y1);
  }
  if (!(box.x0 < box.x1)) return {0, 0};
  return {box.x1 - box.x0, box.y1 - box.y0};
}

// The first corner of the picture of `camera` where a legend of `size` covers no item, in
// the order of SceneView::addLegend (bottom left, top left, top right, bottom right), or -1.
int freeCorner(const Camera& camera, const std::vector<FramingItem>& items,
               const Eigen::Vector2f& size, int width, int height, float scale) {
  const float pad = legendPadPx * scale, gap = 0.5f * pad;
  std::vector<Box2> boxes;
  boxes.reserve(items.size());
  for (const FramingItem& it : items) {
    const Eigen::Vector3f p = camera.project(it.world, width, height);
    boxes.push_back({p.x() + it.px.x0, p.y() + it.px.y0, p.x() + it.px.x1, p.y() + it.px.y1});
  }
  for (int c = 0; c < 4; ++c) {
    const bool left = c < 2, top = c == 1 || c == 2;
    const float x0 = left ? pad - gap : float(width) - pad - size.x() - gap;
    const float y0 = top ? pad - gap : float(height) - pad - size.y() - gap;
    const float x1 = x0 + size.x() + 2 * gap, y1 = y0 + size.y() + 2 * gap;
    const bool covered = std::any_of(boxes.begin(), boxes.end(), [&](const Box2& b) {
      return b.x0 < x1 && b.x1 > x0 && b.y0 < y1 && b.y1 > y0;
    });
    if (!covered) return c;
  }
  return -1;
}

// Adds to `items` the ICRs of the scene's `show.icr` bodies at `instants` that lie near the
// mechanism (motion bounds `b`), each with the box of its marker and label at print scale k.
void addNearIcrs(const kinviz::Scene& scene, const Eigen::AlignedBox3d& b, float k,
                 const std::vector<const Data*>& instants, std::vector<FramingItem>& items,
                 double reach_factor = 0.05) {
  // A body's ICR within the mechanism's reach belongs to the figure (its construction lines
  // meet there): inside the motion's bounds (of every point and body, grown by a twentieth of
  // their diagonal). Others (an ICR running off to infinity) are drawn where they fall.
  if (b.isEmpty()) return;
  const double reach = reach_factor * b.diagonal().norm();
  // The marker and its "ICR" label (icr_view.cpp, addIcr): ring and strokes, the label below
  // right of it.
  const Box2 box{-12.0f * k, -12.0f * k, 60.0f * k, 32.0f * k};
  for (const Data* d : instants) {
    for (int f : scene.show.icr) {
      const Icr icr = planarIcr(frameState(scene.model, *d, f));
      if (icr.at_infinity || icr.at_rest) continue;
      if (b.exteriorDistance(icr.I_r_OC) > reach) continue;
      items.push_back({f3(icr.I_r_OC), box});
    }
  }
}

}  // namespace

void SceneView::frameCamera() {
  legend_framed_ = false;
  // The torque arcs keep one side of their joints over the whole motion, chosen once with the
  // camera (before the fit, so that it frames the arcs where they are drawn).
  std::vector<const Data*> instants;
  for (const Data& d : motion_.instants) instants.push_back(&d);
  const auto chooseTorqueGaps = [&] {
    torque_gaps_ = steadyTorqueGaps(scene_, instants, camera_, options_.height, options_.scale);
  };
  if (options_.camera) {
    camera_ = *options_.camera;
    chooseTorqueGaps();
    chooseLegendCorner();
    return;
  }
  const CameraSpec& spec = scene_.camera;
  const bool planar = scene_.show.planar;
  // Fitted to what is drawn unless the scene fixes the eye or the size.
  const bool fit = !spec.eye && !spec.half_height;
  const double zoom = fit ? 1.0 : options_.zoom;
  const Eigen::Vector2d pan = fit ? Eigen::Vector2d::Zero() : options_.pan;
  Camera c;
  const bool ortho = options_.projection ? *options_.projection == Projection::Orthographic
                                         : spec.orthographic.value_or(planar);
  c.projection = ortho ? Projection::Orthographic : Projection::Perspective;
  c.fovy_deg = float(spec.fovy_deg);
  const double aspect = double(options_.width) / double(options_.height);
  const double margin = std::clamp(spec.margin, 0.0, 0.45);
  Eigen::Vector3d target = spec.target.value_or(motion_.bounds.center());
  const Eigen::Vector3d half = 0.5 * motion_.bounds.diagonal();
  double radius = std::max(half.norm(), 0.25);

  Eigen::Vector3d dir, up;
  if (planar && options_.orbit_azimuth_deg == 0.0 && options_.orbit_elevation_deg == 0.0) {
    dir = Eigen::Vector3d::UnitZ();
    up = Eigen::Vector3d::UnitY();
  } else {
    const double az = (planar ? -90.0 : spec.azimuth_deg) + options_.orbit_azimuth_deg;
    const double el = std::clamp(
        (planar ? 90.0 : spec.elevation_deg) + options_.orbit_elevation_deg, -89.0, 89.0);
    const double a = az * kPi / 180.0, e = el * kPi / 180.0;
    dir = Eigen::Vector3d(std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e));
    up = Eigen::Vector3d::UnitZ();
    if (planar && std::abs(el) > 88.0) up = Eigen::Vector3d::UnitY();
  }
  if (spec.up) up = *spec.up;

  // From the motion's bounds: the camera of a scene that fixes eye or size, and the first
  // guess of the fit (its label offsets and arrow directions).
  double half_height;
  if (planar && ortho && !spec.eye) {
    // Fit the bounding rectangle of the xy plane.
    half_height = std::max(half.y(), half.x() / aspect);
  } else {
    // The bounding sphere is conservative for most poses: fill a little more of the view.
    half_height = ortho ? radius : 0.8 * radius;
  }
  half_height = std::max(half_height, 0.2) / (1.0 - 2.0 * margin) / zoom;
  if (spec.half_height) half_height = *spec.half_height / zoom;
  const double fov = spec.fovy_deg * kPi / 180.0;
  const double distance = ortho ? 4.0 * radius + 1.0 : half_height / std::tan(0.5 * fov);
  // Pan in view-plane units of the framed height.
  const Eigen::Vector3d right = up.cross(dir).normalized() * -1.0;
  const Eigen::Vector3d true_up = dir.cross(right).normalized() * -1.0;
  target += (pan.x() * right + pan.y() * true_up) * half_height;

  c.target = f3(target);
  c.eye = spec.eye ? f3(*spec.eye) : f3(target + distance * dir);
  c.up = f3(up);
  c.half_height = float(half_height);
  const double span = (c.eye.cast<double>() - target).norm();
  c.near_plane = float(std::max(0.01, span - 3.0 * radius - 1.0));
  c.far_plane = float(span + 3.0 * radius + 1.0);
  camera_ = c;
  chooseTorqueGaps();
  if (fit) fitCamera(instants, {}, false);
  if (!legend_framed_) chooseLegendCorner();
}

void SceneView::frameFor(const Data& now, const std::vector<const Data*>& ghosts) {
  if (options_.camera || scene_.camera.eye || scene_.camera.half_height) return;
  fitCamera({&now}, ghosts, true);
  if (!legend_framed_) chooseLegendCorner();
}

void SceneView::fitCamera(const std::vector<const Data*>& instants,
                          const std::vector<const Data*>& ghosts, bool still) {
  if (instants.empty()) return;
  FramingView fv;
  fv.projection = camera_.projection;
  fv.towards_eye = (camera_.eye - camera_.target).normalized();
  fv.up = camera_.up;
  fv.fovy_deg = camera_.fovy_deg;
  fv.width = options_.width;
  fv.height = options_.height;
  fv.margin_px = float(std::clamp(scene_.camera.margin, 0.0, 0.45) *
                       double(std::min(options_.width, options_.height)));
  if (scene_.camera.target) fv.target = f3(*scene_.camera.target);
  const Layers shown = options_.layers;
  options_.layers.icr = options_.layers.centrodes = false;
  if (!scene_.camera.fit_arrows) {
    // fit: mechanism. The arrows (and their labels) are drawn where they fall.
    options_.layers.velocity = options_.layers.acceleration = false;
    options_.layers.angular_velocity = options_.layers.dynamics = false;
  }
  // A still framed on one frame's part (camera focus, framing_focus.hpp) fits the picture of
  // that part only; the rest is drawn where it falls.
  std::optional<kinviz::Scene> focused;
  std::optional<SceneView> focus_view;
  if (still && scene_.camera.focus) {
    focused = focusedScene(scene_, *scene_.camera.focus);
    ViewOptions o = options_;
    o.camera = camera_;
    MotionSamples motion = motion_;  // without the context: the paths and centrodes
    motion.traces.clear();
    motion.centrodes.clear();
    focus_view.emplace(*focused, o, std::move(motion));
  }
  const kinviz::Scene& fitted_scene = focused ? *focused : scene_;
  // Two passes: the first from the guess, the second from the first fit (arrow directions and
  // label offsets on screen hardly depend on the framing; in an orthographic view not at all).
  Eigen::Vector2f legend(0, 0);  // the largest legend's size, pixels
  std::vector<FramingItem> items;
  for (int pass = 0; pass < 2; ++pass) {
    if (focus_view) focus_view->camera_ = camera_;
    const SceneView& fitted = focus_view ? *focus_view : *this;
    std::vector<DrawList> lists;
    lists.reserve(instants.size());
    bool any_text = false;
    for (const Data* d : instants) {
      lists.push_back(fitted.buildImpl(*d, ghosts, true, still));
      for (const Text& t : lists.back().texts) any_text |= !t.spans.empty();
    }
    FramingCollector collector(any_text ? &defaultFonts() : nullptr);
    for (const DrawList& l : lists) collector.add(l);
    items = collector.items();
    if (shown.icr && focused) {
      // The focused part's own ICR is the figure's point: framed within twice the part's size.
      Eigen::AlignedBox3d part;
      for (const FramingItem& it : items) part.extend(it.world.cast<double>());
      addNearIcrs(fitted_scene, part, options_.scale, instants, items, 2.0);
    } else if (shown.icr) {
      addNearIcrs(fitted_scene, motion_.bounds, options_.scale, instants, items);
    }
    camera_ = frameItems(items, fv);
  }
  // A focused still's legend goes in a corner free of the context too (the path, the inertial
  // triad) if there is one; else in one free of the focused part.
  std::vector<FramingItem> context;
  if (focused && shown.legend) {
    FramingCollector collector(&defaultFonts());
    for (const Data* d : instants) collector.add(buildImpl(*d, ghosts, true, still));
    context = collector.items();
  }
  options_.layers = shown;
  // The legend as drawn (its entries for instantaneous centres and centrodes too).
  if (shown.legend) {
    for (const Data* d : instants)
      legend = legend.cwiseMax(legendSize(buildImpl(*d, ghosts, true, still), defaultFonts()));
  }
  // The legend goes in a corner the content leaves free; if none is, the content makes room
  // for it by the strip along one side that costs the least size.
  legend_framed_ = false;
  if (legend.x() > 0) {
    const auto corner = [&](const Camera& c) {
      return freeCorner(c, items, legend, options_.width, options_.height, options_.scale);
    };
    int free = -1;
    if (!context.empty())
      free = freeCorner(camera_, context, legend, options_.width, options_.height, options_.scale);
    if (free < 0) free = corner(camera_);
    if (free < 0) {
      const float gap = legendPadPx * options_.scale;
      const float beside = legend.x() + 1.5f * gap - fv.margin_px;
      const float above = legend.y() + 1.5f * gap - fv.margin_px;
      float best_size = INFINITY;
      for (int side = 0; side < 4; ++side) {
        FramingView v = fv;
        float& reserve = side == 0   ? v.reserve_left
                         : side == 1 ? v.reserve_right
                         : side == 2 ? v.reserve_top
                                     : v.reserve_bottom;
        reserve = side < 2 ? beside : above;
        const Camera c = frameItems(items, v);
        const int f = corner(c);
        if (f >= 0 && c.half_height < best_size) camera_ = c, best_size = c.half_height, free = f;
      }
    }
    if (free >= 0) legend_corner_ = free, legend_framed_ = true;
  }

  // --zoom and --pan act on the fitted camera.
  Camera& c = camera_;
  const Eigen::Vector3f back = c.eye - c.target;
  const float zoom = float(options_.zoom);
  c.half_height /= zoom;
  if (c.projection == Projection::Perspective) {
    const float shift = back.norm() * (1.0f - 1.0f / zoom);
    c.eye = c.target + back / zoom;
    c.near_plane = std::max(0.01f, c.near_plane - shift);
    c.far_plane = std::max(c.near_plane + 1.0f, c.far_plane - shift);
  }
  const Eigen::Vector3f dir = back.normalized();
  const Eigen::Vector3f right = -c.up.cross(dir).normalized();
  const Eigen::Vector3f true_up = -dir.cross(right).normalized();
  const Eigen::Vector3f move =
      (float(options_.pan.x()) * right + float(options_.pan.y()) * true_up) * c.half_height;
  c.target += move;
  c.eye += move;
}

}  // namespace kinviz::render
