#include "render/scene_view.hpp"

#include <algorithm>
#include <cmath>

#include "kinematics/icr.hpp"
#include "render/annotation_view.hpp"
#include "render/construction_line.hpp"
#include "render/dynamics_view.hpp"
#include "render/element_style.hpp"
#include "render/frame_axis_letters.hpp"
#include "render/ghost_contrast.hpp"
#include "render/label_markup.hpp"
#include "render/motion_traces.hpp"
#include "render/trace_curve.hpp"

namespace kinviz::render {

namespace {

constexpr double kPi = 3.14159265358979323846;

Color rgb(int hex, float a = 1.0f) {
  return {float((hex >> 16) & 0xff) / 255.f, float((hex >> 8) & 0xff) / 255.f,
          float(hex & 0xff) / 255.f, a};
}

Eigen::Vector3f f3(const Eigen::Vector3d& v) {
  return v.cast<float>();
}

// Text sizes and line widths in pixels at scale 1.
constexpr float kLabelPx = 21.0f;
constexpr float kSmallPx = 16.0f;
constexpr float kArrowWidthPx = 3.4f;
constexpr float kArrowHeadPx = 15.0f;
constexpr float kAxisWidthPx = 2.6f;
constexpr float kAxisHeadPx = 11.0f;

// A "nice" grid step (1, 2 or 5 times a power of ten) near `raw`.
double niceStep(double raw) {
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  const double m = raw / p;
  return (m < 1.5 ? 1.0 : m < 3.5 ? 2.0 : m < 7.5 ? 5.0 : 10.0) * p;
}

// Drops a label that says what an earlier one at the same place says: a point E at the
// origin of frame E is named once, by the frame.
void removeRepeatedLabels(std::vector<Text>& texts) {
  const auto same = [](const Text& a, const Text& b) {
    if (a.screen_space || b.screen_space || a.spans.size() != b.spans.size()) return false;
    if (!((a.anchor - b.anchor).norm() <= 1e-5f * std::max(1.0f, a.anchor.norm()))) return false;
    for (std::size_t i = 0; i < a.spans.size(); ++i) {
      const TextSpan &p = a.spans[i], &q = b.spans[i];
      if (p.text != q.text || p.script != q.script || p.bold != q.bold || p.italic != q.italic)
        return false;
    }
    return true;
  };
  std::vector<Text> kept;
  kept.reserve(texts.size());
  for (Text& t : texts) {
    if (std::none_of(kept.begin(), kept.end(), [&](const Text& k) { return same(k, t); }))
      kept.push_back(std::move(t));
  }
  texts = std::move(kept);
}

Text label(const std::vector<TextSpan>& spans, const Eigen::Vector3f& anchor,
           const Eigen::Vector2f& offset, const Color& color, const Palette& pal,
           float size = kLabelPx, Align align = Align::Center) {
  Text t;
  t.spans = spans;
  t.anchor = anchor;
  t.offset_px = offset;
  t.color = color;
  t.halo_color = pal.halo;
  t.size_px = size;
  t.align = align;
  return t;
}

std::vector<TextSpan> symbol(const std::string& name, const std::string& sub, bool bold = true) {
  return mathSymbol(name, sub, bold);
}

// How far out an arrow's label sits, as a fraction of its full offset: 1 for arrows longer
// than 24 px (at scale 1), less for shorter ones, 0 for none, so that the label moves
// continuously when the arrow turns through zero length.
float shortArrowReach(float length_px, float scale) {
  return std::clamp(length_px / (24.0f * scale), 0.0f, 1.0f);
}

// The item the last label added names.
void names(DrawList& list, ItemKind kind, std::size_t index) {
  list.texts.back().names = {kind, int(index)};
}

}  // namespace

const std::vector<LayerInfo>& layerTable() {
  static const std::vector<LayerInfo> table = {
      {"bodies", &Layers::bodies, "bodies", "the shaded solids"},
      {"frames", &Layers::frames, "frames", "frame triads and their names"},
      {"labels", &Layers::labels, "labels", "every label on a point, frame or arrow"},
      {"points", &Layers::points, "points", "the scene's points and their names"},
      {"vectors", &Layers::vectors, "vectors", "the scene's position vectors"},
      {"velocity", &Layers::velocity, "velocity", "velocity arrows and velocity sums"},
      {"acceleration", &Layers::acceleration, "accel.", "acceleration arrows"},
      {"angular_velocity", &Layers::angular_velocity, "angular vel.", "angular velocity arrows"},
      {"traces", &Layers::traces, "traces", "the points' trajectories"},
      {"icr", &Layers::icr, "ICR", "instantaneous centres of rotation"},
      {"centrodes", &Layers::centrodes, "centrodes", "fixed and moving centrodes"},
      {"grid", &Layers::grid, "grid", "the ground grid"},
      {"legend", &Layers::legend, "legend", "the legend of colours"},
      {"annotations", &Layers::annotations, "annotations",
       "angle arcs, dimensions, supports, free text, title and caption"},
      {"dynamics", &Layers::dynamics, "dynamics", "joint torques, gravity forces, centre of mass"}};
  return table;
}

const Palette& palette(Theme theme) {
  static const Palette light = [] {
    Palette p;
    p.background = rgb(0xffffff);
    p.grid = rgb(0xe6e8ec);
    p.grid_axis = rgb(0xb9bec7);
    p.text = rgb(0x1c1e22);
    p.halo = rgb(0xffffff, 0.9f);
    p.position = rgb(0x2b2d31);
    p.velocity = rgb(0xe07b00);
    p.acceleration = rgb(0x8e44ad);
    p.angular_velocity = rgb(0x0f8b7d);
    p.relative_velocity = rgb(0x2f7fd1);
    p.trace = rgb(0x6c7a89);
    p.icr = rgb(0xc62828);
    p.fixed_centrode = rgb(0x2e7d32);
    p.moving_centrode = rgb(0x3949ab);
    p.point = rgb(0x1c1e22);
    p.pin = rgb(0x1c1e22);
    p.axis_x = rgb(0xd62d20);
    p.axis_y = rgb(0x2e9e44);
    p.axis_z = rgb(0x2a5bd7);
    return p;
  }();
  static const Palette dark = [] {
    Palette p;
    p.background = rgb(0x1d1f24);
    p.grid = rgb(0x2c2f36);
    p.grid_axis = rgb(0x4a4f59);
    p.text = rgb(0xeceff4);
    p.halo = rgb(0x1d1f24, 0.9f);
    p.position = rgb(0xe5e7eb);
    p.velocity = rgb(0xffa726);
    p.acceleration = rgb(0xce93d8);
    p.angular_velocity = rgb(0x4dd0c1);
    p.relative_velocity = rgb(0x64b5f6);
    p.trace = rgb(0x9aa5b1);
    p.icr = rgb(0xff6b6b);
    p.fixed_centrode = rgb(0x81c784);
    p.moving_centrode = rgb(0x8c9eff);
    p.point = rgb(0xeceff4);
    p.pin = rgb(0xeceff4);
    p.axis_x = rgb(0xff5a4e);
    p.axis_y = rgb(0x5fd17a);
    p.axis_z = rgb(0x6f9bff);
    return p;
  }();
  return theme == Theme::Light ? light : dark;
}

MotionSamples sampleMotion(const kinviz::Scene& scene, const ViewOptions& options) {
  MotionSamples ms;
  const Model& m = scene.model;
  Data data(m);
  const DisplaySpec& show = scene.show;
  const int n = std::max(2, options.trace_samples);
  for (int k = 0; k < n; ++k)
    ms.times.push_back(m.start_time + (m.end_time - m.start_time) * double(k) / double(n - 1));
  TraceSampling trace_sampling;  // refined after the bounds (motion_traces.cpp)
  std::vector<std::vector<Eigen::Vector3d>> centrode_fixed(show.centrodes.size()),
      centrode_moving(show.centrodes.size());
  std::vector<std::vector<bool>> centrode_valid(show.centrodes.size());

  ms.bounds.setEmpty();
  for (std::size_t k = 0; k < ms.times.size(); ++k) {
    evaluate(m, data, ms.times[k]);
    ms.coordinate_ranges.resize(data.q.size());
    for (std::size_t i = 0; i < data.q.size(); ++i) {
      auto& [lo, hi] = ms.coordinate_ranges[i];
      lo = k == 0 ? data.q[i].v : std::min(lo, data.q[i].v);
      hi = k == 0 ? data.q[i].v : std::max(hi, data.q[i].v);
    }
    trace_sampling.times.push_back(ms.times[k]);
    trace_sampling.states.push_back(tracedStates(scene, data));
    for (std::size_t i = 0; i < show.centrodes.size(); ++i) {
      const auto [frame, rel] = show.centrodes[i];
      const NodeState ref = frameState(m, data, rel), body = frameState(m, data, frame);
      const Icr icr = relativeIcr(ref, body);
      centrode_valid[i].push_back(!icr.at_infinity && !icr.at_rest);
      centrode_fixed[i].push_back(ref.R_IN.transpose() * (icr.I_r_OC - ref.I_r_ON));
      centrode_moving[i].push_back(body.R_IN.transpose() * (icr.I_r_OC - body.I_r_ON));
    }
    if (k % 8 == 0 || k + 1 == ms.times.size()) ms.instants.push_back(data);
    if (k % 4 != 0 && k + 1 != ms.times.size()) continue;  // bounds: every 4th sample
    for (std::size_t f = 0; f < m.frames.size(); ++f) {
      if (f == 0 && !show.frames.empty() && show.frames[0] != 0) continue;
      ms.bounds.extend(frameState(m, data, int(f)).I_r_ON);
      ms.places.push_back(f3(frameState(m, data, int(f)).I_r_ON));
    }
    for (std::size_t p = 0; p < m.points.size(); ++p) {
      ms.bounds.extend(pointState(m, data, int(p)).I_r_OP);
      ms.places.push_back(f3(pointState(m, data, int(p)).I_r_OP));
    }
    for (const BodySpec& b : scene.bodies) {
      const NodeState s = frameState(m, data, b.frame);
      if (b.shape == BodyShape::Link) {
        const Eigen::Vector3d from = s.I_r_ON + s.R_IN * (b.offset + b.R * b.from);
        const Eigen::Vector3d to = s.I_r_ON + s.R_IN * (b.offset + b.R * b.to);
        ms.bounds.extend(from);
        ms.bounds.extend(to);
        for (int u = 0; u <= 4; ++u) ms.body_places.push_back(f3(from + (to - from) * (u / 4.0)));
      } else {
        const double r =
            b.shape == BodyShape::Box ? 0.5 * b.size.norm() : std::max(b.size.x(), b.size.z());
        const Eigen::Vector3d c = s.I_r_ON + s.R_IN * b.offset;
        ms.body_places.push_back(f3(c));
        ms.bounds.extend(c + Eigen::Vector3d::Constant(r));
        ms.bounds.extend(c - Eigen::Vector3d::Constant(r));
      }
    }
  }
  if (ms.bounds.isEmpty()) ms.bounds.extend(Eigen::Vector3d::Zero());
  ms.characteristic = std::max(ms.bounds.diagonal().norm(), 0.5);
  storeRefinedTraces(scene, std::move(trace_sampling), ms);
  // Velocity arrow heads belong in the picture too (so nothing is clipped).
  for (std::size_t k = 0; k < ms.times.size() && !show.scale_in_pixels; k += 8) {
    evaluate(m, data, ms.times[k]);
    for (int p : show.velocity) {
      const PointState s = pointState(m, data, p);
      ms.bounds.extend(s.I_r_OP + s.I_v_P * show.velocity_scale * options.velocity_scale);
      ms.places.push_back(
          f3(s.I_r_OP + 0.5 * s.I_v_P * show.velocity_scale * options.velocity_scale));
      ms.places.push_back(f3(s.I_r_OP + s.I_v_P * show.velocity_scale * options.velocity_scale));
    }
  }

  // Centrodes: break where the ICR is at infinity or jumps far outside the mechanism.
  const double far = 4.0 * ms.characteristic;
  const Eigen::Vector3d centre = ms.bounds.center();
  ms.centrodes.resize(show.centrodes.size());
  for (std::size_t i = 0; i < show.centrodes.size(); ++i) {
    std::vector<Eigen::Vector3f> fixed_piece;
    std::vector<Eigen::Vector3d> moving_piece;
    for (std::size_t k = 0; k < ms.times.size(); ++k) {
      const bool ok = centrode_valid[i][k] && (centrode_fixed[i][k] - centre).norm() < far;
      if (ok) {
        fixed_piece.push_back(f3(centrode_fixed[i][k]));
        moving_piece.push_back(centrode_moving[i][k]);
      }
      if ((!ok || k + 1 == ms.times.size()) && fixed_piece.size() > 1) {
        ms.centrodes[i].fixed.push_back(fixed_piece);
        ms.centrodes[i].moving.push_back(moving_piece);
      }
      if (!ok) {
        fixed_piece.clear();
        moving_piece.clear();
      }
    }
  }
  return ms;
}

SceneView::SceneView(const kinviz::Scene& scene, const ViewOptions& options)
    : SceneView(scene, options, sampleMotion(scene, options)) {}

SceneView::SceneView(const kinviz::Scene& scene, const ViewOptions& options, MotionSamples motion)
    : scene_(scene), options_(options), motion_(std::move(motion)) {
  frameCamera();
}

void SceneView::setOptions(const ViewOptions& options) {
  options_ = options;
  frameCamera();
}

float SceneView::worldPerPixel() const {
  return camera_.worldPerPixel(camera_.target, options_.height);
}

DrawList SceneView::build(const Data& now, const std::vector<const Data*>& ghosts) const {
  return buildImpl(now, ghosts, !ghosts.empty(), false);
}

DrawList SceneView::buildFigure(const Data& now, const std::vector<const Data*>& ghosts) const {
  return buildImpl(now, ghosts, true, true);
}

DrawList SceneView::buildImpl(const Data& now, const std::vector<const Data*>& ghosts,
                              bool whole_span, bool still) const {
  const Palette& pal = palette(options_.theme);
  DrawList list;
  list.width = options_.width;
  list.height = options_.height;
  list.scale = options_.scale;
  list.camera = camera_;
  list.background = pal.background;
  list.transparent = options_.transparent;
  if (options_.layers.grid && scene_.show.grid) addGrid(list);
  const std::size_t grid_lines = list.polylines.size();
  if (options_.layers.bodies) {
    for (std::size_t g = 0; g < ghosts.size(); ++g) {
      const std::size_t before = list.meshes.size();
      addBodies(list, *ghosts[g], 0.12f + 0.33f * float(g + 1) / float(ghosts.size() + 1));
      if (scene_.styles.ghost.time_labels)
        addGhostTimeLabel(list, before, ghosts[g]->time, pal.text, pal.halo);
    }
  }
  const std::size_t meshes_before_now = list.meshes.size();
  if (options_.layers.bodies) addBodies(list, now, 1.0f);
  if (options_.layers.bodies && !ghosts.empty() && scene_.styles.ghost.time_labels)
    addGhostTimeLabel(list, meshes_before_now, now.time, pal.text, pal.halo);
  if (options_.layers.traces) addTraces(list, now, whole_span);
  if (options_.layers.frames) addFrames(list, now);
  addPointsAndVectors(list, now);
  addArrows(list, now);
  if (options_.layers.dynamics)
    addDynamics(list, scene_, now, options_.theme == Theme::Dark,
                scene_.show.planar ? float(0.05 * motion_.characteristic) : 0.0f, torque_gaps_);
  addIcr(list, now);
  if (options_.layers.annotations) addAnnotations(list, scene_, now, motion_, pal);
  removeRepeatedLabels(list.texts);
  if (options_.layers.legend) addLegend(list, grid_lines, still);
  if (!options_.layers.labels)
    list.texts.erase(std::remove_if(list.texts.begin(), list.texts.end(),
                                    [](const Text& x) { return !x.screen_space; }),
                     list.texts.end());
  return list;
}

void SceneView::addBodies(DrawList& list, const Data& data, float alpha) const {
  const Model& m = scene_.model;
  const bool planar = scene_.show.planar;
  for (std::size_t i = 0; i < scene_.bodies.size(); ++i) {
    const BodySpec& b = scene_.bodies[i];
    const NodeState s = frameState(m, data, b.frame);
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = s.R_IN * b.R;
    pose.translation() = s.I_r_ON + s.R_IN * b.offset;
    Mesh mesh;
    mesh.color = {b.color[0], b.color[1], b.color[2], b.color[3] * alpha};
    styleMesh(mesh, styleOf(scene_.styles.bodies, int(i)), scene_.styles.ghost);
    if (b.shape == BodyShape::Link) {
      const Eigen::Vector3d from = pose * b.from, to = pose * b.to;
      const Eigen::Vector3d d = to - from;
      const double len = d.norm();
      if (len < 1e-12) continue;
      Eigen::Isometry3d lp = Eigen::Isometry3d::Identity();
      lp.linear() =
          Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), d / len).toRotationMatrix();
      lp.translation() = 0.5 * (from + to);
      mesh.shape = Shape::Capsule;
      mesh.size = Eigen::Vector3f(float(b.width / 2), float(b.width / 2), float(len));
      pose = lp;
    } else if (b.shape == BodyShape::Box) {
      mesh.shape = Shape::Box;
      mesh.size = b.size.cast<float>();
    } else {
      mesh.shape = b.shape == BodyShape::Cylinder  ? Shape::Cylinder
                   : b.shape == BodyShape::Sphere  ? Shape::Sphere
                   : b.shape == BodyShape::Capsule ? Shape::Capsule
                                                   : Shape::Cone;
      mesh.size = b.size.cast<float>();
    }
    // Planar figures: later bodies lie a little above earlier ones (no z-fighting).
    if (planar) pose.translation().z() += 1e-3 * motion_.characteristic * double(i);
    mesh.pose = pose.cast<float>();
    mesh.color.a = ghostMeshOpacity(list, mesh);  // as legible a ghost on every theme
    list.meshes.push_back(mesh);
  }
  // Revolute joints of planar mechanisms get a pin.
  if (planar && alpha >= 1.0f) {
    const Palette& pal = palette(options_.theme);
    for (std::size_t f = 1; f < m.frames.size(); ++f) {
      if (m.frames[f].joint_type != JointType::Revolute) continue;
      Marker pin;
      pin.position = f3(frameState(m, data, int(f)).I_r_ON);
      pin.position.z() += float(0.02 * motion_.characteristic);
      pin.color = pal.pin;
      pin.shape = MarkerShape::Circle;
      pin.size_px = 11.0f;
      list.markers.push_back(pin);
    }
  }
}

void SceneView::addFrames(DrawList& list, const Data& data) const {
  const Model& m = scene_.model;
  const Palette& pal = palette(options_.theme);
  const Eigen::Vector3f view = (camera_.eye - camera_.target).normalized();
  const double L = scene_.show.frame_size;
  std::vector<Eigen::Vector3f> origins;
  for (int f : scene_.show.frames) {
    const NodeState s = frameState(m, data, f);
    const Eigen::Vector3f o = f3(s.I_r_ON);
    // Frames sharing an origin (Euler sequences) are told apart by their axis labels alone.
    bool shared_origin = false;
    for (const auto& p : origins)
      shared_origin |= (p - o).norm() < 1e-6f * float(motion_.characteristic);
    origins.push_back(o);
    // A triad small on screen is named, not lettered (frame_axis_letters.hpp).
    const bool lettered = letteredAxes(
        float(L) / (worldPerPixel() * options_.scale),
        shared_origin && originSharedThroughout(m, motion_.instants, scene_.show.frames,
                                                origins.size() - 1, 1e-6 * motion_.characteristic));
    const std::string& name = m.frames[f].label.empty() ? m.frames[f].name : m.frames[f].label;
    const ElementStyle fs =
        frameStyle(styleOf(scene_.styles.frames, f), scene_.styles.ghost, pal.trace);
    Color axis_colors[3] = {pal.axis_x, pal.axis_y, pal.axis_z};
    for (Color& c : axis_colors) {
      c = styledColor(fs.single_colour_triad ? pal.text : c, &fs);
      c.a = ghostOpacity(c, c.a, pal.background);  // as legible a ghost on every theme
    }
    ElementStyle axis_shape = fs;  // the colours above carry colour and opacity already
    axis_shape.color.reset();
    axis_shape.opacity.reset();
    ItemRef frame_item;  // what the frame's name labels: its first axis (or axis symbol)
    const char* letters[3] = {"x", "y", "z"};
    for (int a = 0; a < 3; ++a) {
      const Eigen::Vector3f dir = f3(s.R_IN.col(a));
      if (std::abs(dir.dot(view)) > 0.985f) {
        // Axis along the line of sight: the "out of the page" (or "into") symbol.
        Marker ring;
        ring.position = o;
        ring.color = axis_colors[a];
        ring.shape = dir.dot(view) > 0 ? MarkerShape::Circle : MarkerShape::Cross;
        ring.size_px = 13.0f;
        list.markers.push_back(ring);
        if (frame_item.kind == ItemKind::None)
          frame_item = {ItemKind::Marker, int(list.markers.size() - 1)};
        if (dir.dot(view) > 0) {
          Marker dot = ring;
          dot.shape = MarkerShape::Dot;
          dot.size_px = 4.0f;
          list.markers.push_back(dot);
        }
        continue;
      }
      Arrow arrow;
      arrow.tail = o;
      arrow.head = o + float(L) * dir;
      arrow.color = axis_colors[a];
      arrow.quantity = Quantity::FrameAxis;
      arrow.width_px = kAxisWidthPx;
      arrow.head_px = kAxisHeadPx;
      const std::size_t axis =
          addStyledArrow(list, arrow, &axis_shape, worldPerPixel() * options_.scale);
      if (frame_item.kind == ItemKind::None) frame_item = {ItemKind::Arrow, int(axis)};
      if (!lettered) continue;
      auto spans = parseLabel(name);
      for (auto& sp : spans) {
        if (sp.script == Script::Normal) sp.script = Script::Subscript;
        sp.bold = false;
      }
      std::vector<TextSpan> axis_label(1);
      axis_label[0].text = letters[a];
      axis_label[0].italic = true;
      axis_label[0].serif = true;
      axis_label.insert(axis_label.end(), spans.begin(), spans.end());
      // Place the letter beyond the tip, along the axis on screen.
      const Eigen::Vector3f p0 = camera_.project(o, list.width, list.height);
      const Eigen::Vector3f p1 = camera_.project(arrow.head, list.width, list.height);
      Eigen::Vector2f d(p1.x() - p0.x(), p1.y() - p0.y());
      d = d.norm() > 1e-3f ? Eigen::Vector2f(d.normalized()) : Eigen::Vector2f(1, 0);
      list.texts.push_back(label(axis_label, arrow.head, d * 14.0f + Eigen::Vector2f(0, 6),
                                 axis_colors[a], pal, kSmallPx));
      names(list, ItemKind::Arrow, axis);
    }
    if (!shared_origin) {
      // The name in the frame's colour when it has one, faded with it.
      list.texts.push_back(label(parseLabel(name), o, Eigen::Vector2f(-16, 22),
                                 styledColor(fs.color ? axis_colors[0] : pal.text, nullptr), pal,
                                 kLabelPx, Align::Right));
      if (!fs.color) {
        Color& c = list.texts.back().color;
        c.a = ghostOpacity(c, c.a * fs.opacity.value_or(1.0f), pal.background);
      }
      list.texts.back().names = frame_item;
    }
  }
}

void SceneView::addPointsAndVectors(DrawList& list, const Data& data) const {
  const Model& m = scene_.model;
  const Palette& pal = palette(options_.theme);
  if (options_.layers.points) {
    for (int p : scene_.show.points) {
      Marker mk;
      mk.position = f3(pointState(m, data, p).I_r_OP);
      mk.color = pal.point;
      mk.shape = MarkerShape::Dot;
      mk.size_px = 9.0f;
      styleMarker(mk, styleOf(scene_.styles.points, p));
      list.markers.push_back(mk);
      const std::string& name = m.points[p].label.empty() ? m.points[p].name : m.points[p].label;
      list.texts.push_back(label(parseLabel(name), mk.position, Eigen::Vector2f(12, -12), pal.text,
                                 pal, kLabelPx, Align::Left));
      names(list, ItemKind::Marker, list.markers.size() - 1);
    }
  }
  if (!options_.layers.vectors || !scene_.show.vectors) return;
  for (const VectorSpec& v : m.vectors) {
    Arrow a;
    a.tail = f3(pointState(m, data, v.from).I_r_OP);
    a.head = f3(pointState(m, data, v.to).I_r_OP);
    if ((a.head - a.tail).norm() < 1e-9f) continue;
    a.color = pal.position;
    a.quantity = Quantity::Position;
    a.width_px = 2.6f;
    a.head_px = 13.0f;
    const ElementStyle* vstyle = styleOf(scene_.styles.vectors, int(&v - m.vectors.data()));
    const std::size_t vector_arrow =
        addStyledArrow(list, a, vstyle, worldPerPixel() * options_.scale);
    a.color = list.arrows[vector_arrow].color;
    // Label beside the middle of the arrow, on its left (screen space).
    const Eigen::Vector3f p0 = camera_.project(a.tail, list.width, list.height);
    const Eigen::Vector3f p1 = camera_.project(a.head, list.width, list.height);
    Eigen::Vector2f d(p1.x() - p0.x(), p1.y() - p0.y());
    const Eigen::Vector2f n =
        d.norm() > 1e-3f ? Eigen::Vector2f(d.y(), -d.x()).normalized() : Eigen::Vector2f(0, -1);
    const float reach = shortArrowReach(d.norm(), options_.scale);
    list.texts.push_back(label(parseLabel(v.label), 0.5f * (a.tail + a.head),
                               n * (18.0f * reach) + Eigen::Vector2f(0, 7), a.color, pal));
    names(list, ItemKind::Arrow, vector_arrow);
  }
}

void SceneView::addArrows(DrawList& list, const Data& data) const {
  const Model& m = scene_.model;
  const DisplaySpec& show = scene_.show;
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
  const auto pointName = [&](int p) {
    return m.points[p].label.empty() ? m.points[p].name : m.points[p].label;
  };
  const auto frameName = [&](int f) {
    return m.frames[f].label.empty() ? m.frames[f].name : m.frames[f].label;
  };
  if (options_.layers.velocity) {
    for (int p : show.velocity) {
      const PointState s = pointState(m, data, p);
      arrow(s.I_r_OP, s.I_v_P * vs, pal.velocity, Quantity::Velocity, symbol("v", pointName(p)));
    }
    for (const VelocitySum& sum : show.velocity_sums) {
      // v_Q = v_P + omega x r_PQ, drawn head to tail at Q.
      const PointState Q = pointState(m, data, sum.point), P = pointState(m, data, sum.base);
      const NodeState body = frameState(m, data, sum.frame);
      const Eigen::Vector3d wxr = body.I_omega_IN.cross(Q.I_r_OP - P.I_r_OP);
      const std::size_t arrows_before = list.arrows.size();
      arrow(Q.I_r_OP, P.I_v_P * vs, pal.velocity, Quantity::Velocity, {});
      const bool copied = list.arrows.size() > arrows_before;
      std::vector<TextSpan> t = symbol("\u03c9", "", true);
      t.push_back({" \u00d7 ", Script::Normal, false, false, true});
      const auto r = symbol("r", pointName(sum.base) + pointName(sum.point));
      t.insert(t.end(), r.begin(), r.end());
      arrow(Q.I_r_OP + P.I_v_P * vs, wxr * vs, pal.relative_velocity, Quantity::Velocity, t, false,
            true);
      // Label the copied v_P at its middle.
      if (copied) {
        const Eigen::Vector3f mid = f3(Q.I_r_OP + 0.5 * P.I_v_P * vs) + Eigen::Vector3f(0, 0, lift);
        list.texts.push_back(label(symbol("v", pointName(sum.base)), mid, Eigen::Vector2f(-14, -10),
                                   pal.velocity, pal, kLabelPx, Align::Right));
        names(list, ItemKind::Arrow, arrows_before);
      }
    }
  }
  if (options_.layers.acceleration) {
    for (int p : show.acceleration) {
      const PointState s = pointState(m, data, p);
      arrow(s.I_r_OP, s.I_a_P * as, pal.acceleration, Quantity::Acceleration,
            symbol("a", pointName(p)));
    }
  }
  if (options_.layers.angular_velocity) {
    const Eigen::Vector3d view = (camera_.eye - camera_.target).cast<double>().normalized();
    for (int f : show.angular_velocity) {
      const NodeState s = frameState(m, data, f);
      const auto text = symbol("\u03c9", "I" + frameName(f));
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
        list.texts.push_back(
            label(text, f3(s.I_r_ON), Eigen::Vector2f(0, -48), pal.angular_velocity, pal));
        names(list, ItemKind::Polyline, list.polylines.size() - 1);
        continue;
      }
      arrow(s.I_r_ON, s.I_omega_IN * ws, pal.angular_velocity, Quantity::AngularVelocity, text,
            true);
    }
  }
  // Rotor thrusts f_1 ... f_4 of the quadrotors (kinematics/quadrotor.hpp): along z_B at the
  // rotors (on x_B, y_B, -x_B, -y_B), 0.15 m per newton.
  const Color thrust = options_.theme == Theme::Dark ? rgb(0xf06292) : rgb(0xc2185b);
  for (std::size_t i = 0; i < m.quadrotors.size() && i < data.quadrotors.size(); ++i) {
    const QuadrotorSpec& q = m.quadrotors[i];
    const NodeState b = frameState(m, data, q.frame);
    const Eigen::Vector3d at[4] = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                                   -Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitY()};
    for (int k = 0; k < 4; ++k)
      arrow(b.I_r_ON + b.R_IN * (q.body.arm * at[k]),
            b.R_IN.col(2) * (0.15 * data.quadrotors[i].thrust(k)), thrust, Quantity::Other,
            symbol("f", std::to_string(k + 1)));
  }
}

void SceneView::addTraces(DrawList& list, const Data& data, bool whole_span) const {
  const double t = data.time;
  const Palette& pal = palette(options_.theme);
  for (const auto& trace : motion_.traces) {
    const std::size_t index = std::size_t(&trace - motion_.traces.data());
    const ElementStyle* style = index < scene_.show.traces.size()
                                    ? styleOf(scene_.styles.traces, scene_.show.traces[index])
                                    : nullptr;
    // A tail: the last tail_s seconds up to now, fading out, in stills too.
    const bool tail = style && style->tail_s;
    const bool whole = whole_span && !tail;
    Polyline line;
    line.color = pal.trace;
    line.width_px = 2.2f;
    line.fade = !whole;
    // Cubic Hermite pieces between the exact samples (trace_curve.hpp), ending exactly at the
    // point's current state.
    std::optional<TraceKnot> end;
    if (!whole && index < scene_.show.traces.size()) {
      const PointState s = pointState(scene_.model, data, scene_.show.traces[index]);
      end = TraceKnot{t, f3(s.I_r_OP), f3(s.I_v_P)};
    }
    line.points = traceCurve(motion_.trace_times, trace, motion_.trace_velocities[index],
                             tail ? t - double(*style->tail_s) : -HUGE_VAL, whole ? HUGE_VAL : t,
                             kTraceChordTolerancePx * worldPerPixel(), end);
    if (!scene_.show.traces.empty())
      stylePolyline(line, styleOf(scene_.styles.traces,
                                  scene_.show.traces[std::size_t(&trace - motion_.traces.data())]));
    // A point at rest traces nothing (no line of zero length, no legend entry for it).
    const float pixel = worldPerPixel() * options_.scale;
    const bool moves = std::any_of(line.points.begin(), line.points.end(), [&](const auto& p) {
      return (p - line.points.front()).norm() > pixel;
    });
    if (line.points.size() > 1 && moves) list.polylines.push_back(line);
  }
}

void SceneView::addIcr(DrawList& list, const Data& data) const {
  const Model& m = scene_.model;
  const DisplaySpec& show = scene_.show;
  const Palette& pal = palette(options_.theme);
  const double far = 4.0 * motion_.characteristic;
  const Eigen::Vector3d centre = motion_.bounds.center();
  const float lift = show.planar ? float(0.06 * motion_.characteristic) : 0.0f;
  const auto frameName = [&](int f) {
    return m.frames[f].label.empty() ? m.frames[f].name : m.frames[f].label;
  };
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
      list.texts.push_back(label(symbol("ICR", show.icr.size() > 1 ? frameName(f) : "", false),
                                 mk.position, Eigen::Vector2f(14, 24), pal.icr, pal, kLabelPx,
                                 Align::Left));
      names(list, ItemKind::Marker, list.markers.size() - 1);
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
    const auto bodyLabel = [&](int f) { return f == 0 ? std::string("1") : frameName(f); };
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
        list.texts.push_back(label(symbol("I", bodyLabel(bodies[i]) + bodyLabel(bodies[j]), false),
                                   mk.position, Eigen::Vector2f(12, 22), pal.icr, pal, kSmallPx + 2,
                                   Align::Left));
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

void SceneView::addGrid(DrawList& list) const {
  const Palette& pal = palette(options_.theme);
  const bool planar = scene_.show.planar;
  Eigen::Vector2d lo, hi;
  double z = 0.0;
  if (planar && camera_.projection == Projection::Orthographic) {
    const double hh = camera_.half_height, hw = hh * double(list.width) / double(list.height);
    lo = Eigen::Vector2d(camera_.target.x() - hw, camera_.target.y() - hh);
    hi = Eigen::Vector2d(camera_.target.x() + hw, camera_.target.y() + hh);
    z = motion_.bounds.min().z() - 0.05 * motion_.characteristic;
  } else {
    const Eigen::Vector3d c = motion_.bounds.center();
    const double r =
        0.65 * motion_.bounds.diagonal().head<2>().maxCoeff() + 0.25 * motion_.characteristic;
    // Under the whole motion, so no body dips through the ground grid.
    z = std::min(0.0, motion_.bounds.min().z()) - 0.01 * motion_.characteristic;
    lo = Eigen::Vector2d(c.x() - r, c.y() - r);
    hi = Eigen::Vector2d(c.x() + r, c.y() + r);
  }
  const double step = niceStep((hi - lo).maxCoeff() / 14.0);
  const auto line = [&](Eigen::Vector3d a, Eigen::Vector3d b, bool axis) {
    Polyline l;
    l.points = {f3(a), f3(b)};
    l.color = axis ? pal.grid_axis : pal.grid;
    l.width_px = axis ? 1.6f : 1.0f;
    l.backdrop = true;
    list.polylines.push_back(l);
  };
  for (double x = std::ceil(lo.x() / step) * step; x <= hi.x(); x += step)
    line({x, lo.y(), z}, {x, hi.y(), z}, std::abs(x) < step * 1e-6);
  for (double y = std::ceil(lo.y() / step) * step; y <= hi.y(); y += step)
    line({lo.x(), y, z}, {hi.x(), y, z}, std::abs(y) < step * 1e-6);
}

void SceneView::chooseLegendCorner() {
  // The largest legend the scene can show: every entry its layers allow.
  const DisplaySpec& show = scene_.show;
  const Layers& ly = options_.layers;
  const Model& m = scene_.model;
  std::vector<std::string> entries;
  if (ly.vectors && show.vectors && !m.vectors.empty()) entries.push_back("position vector");
  if (ly.velocity && (!show.velocity.empty() || !show.velocity_sums.empty()))
    entries.push_back("velocity");
  if (ly.velocity && !show.velocity_sums.empty()) entries.push_back("w x r (relative part)");
  if (ly.acceleration && !show.acceleration.empty()) entries.push_back("acceleration");
  if (ly.angular_velocity && !show.angular_velocity.empty()) entries.push_back("angular velocity");
  if (ly.traces && !show.traces.empty()) entries.push_back("trajectory");
  if (ly.icr && (!show.icr.empty() || show.instant_centres.size() > 1))
    entries.push_back("instantaneous centre of rotation");
  if (ly.centrodes && !show.centrodes.empty()) {
    entries.push_back("fixed centrode");
    entries.push_back("moving centrode (dashed)");
  }
  legend_corner_ = 0;
  if (entries.empty()) return;
  const float k = options_.scale;
  const float line_px = 22.0f * k, pad = 16.0f * k;
  std::size_t longest = 0;
  for (const auto& e : entries) longest = std::max(longest, e.size() + 3);
  const float box_w = float(longest) * kSmallPx * 0.47f * k,
              box_h = line_px * float(entries.size());
  const int w = options_.width, h = options_.height;
  const float W = float(w), H = float(h);
  const Eigen::Vector2f corners[4] = {{pad, H - pad - box_h},
                                      {pad, pad},
                                      {W - pad - box_w, pad},
                                      {W - pad - box_w, H - pad - box_h}};
  // Everything the motion shows at some time, projected once, weighted: the mechanism (its
  // bodies, points, frames and arrows) most, lines that cross the picture (traces, centrodes,
  // the grid's axes) less.
  std::vector<std::pair<Eigen::Vector2f, float>> px;
  const auto add = [&](const Eigen::Vector3f& world, float weight) {
    const Eigen::Vector3f p = camera_.project(world, w, h);
    if (p.allFinite()) px.push_back({p.head<2>(), weight});
  };
  for (const auto& p : motion_.places) add(p, 4.0f);
  for (const auto& p : motion_.body_places) add(p, 4.0f);
  for (const auto& trace : motion_.traces)
    for (std::size_t i = 0; i < trace.size(); i += 2) add(trace[i], 1.0f);
  for (const auto& c : motion_.centrodes)
    for (const auto& piece : c.fixed)
      for (std::size_t i = 0; i < piece.size(); i += 2) add(piece[i], 0.25f);
  // The grid's axis lines (x = 0 and y = 0) show through a legend's lines of text.
  if (options_.layers.grid && scene_.show.grid) {
    const double r = 4.0 * motion_.characteristic;
    for (int i = -40; i <= 40; ++i) {
      add(Eigen::Vector3f(float(r * i / 40.0), 0.0f, 0.0f), 1.0f);
      add(Eigen::Vector3f(0.0f, float(r * i / 40.0), 0.0f), 1.0f);
    }
  }
  float best_count = -1;
  for (int c = 0; c < 4; ++c) {
    const Eigen::Vector2f lo = corners[c], hi = corners[c] + Eigen::Vector2f(box_w, box_h);
    float count = 0;
    for (const auto& [p, weight] : px)
      if (p.x() >= lo.x() && p.x() <= hi.x() && p.y() >= lo.y() && p.y() <= hi.y()) count += weight;
    if (best_count < 0 || count < best_count) {
      legend_corner_ = c;
      best_count = count;
    }
  }
}

void SceneView::addLegend(DrawList& list, std::size_t grid_lines, bool still) const {
  const Palette& pal = palette(options_.theme);
  const DisplaySpec& show = scene_.show;
  const Layers& ly = options_.layers;
  // Only what the picture actually draws gets an entry.
  const auto drawn = [&](Quantity q, const Color& c) {
    return std::any_of(list.arrows.begin(), list.arrows.end(), [&](const Arrow& a) {
      return a.quantity == q && a.color.r == c.r && a.color.g == c.g && a.color.b == c.b;
    });
  };
  const auto drawnLine = [&](const Color& c) {
    return std::any_of(list.polylines.begin() + long(grid_lines), list.polylines.end(),
                       [&](const Polyline& l) { return l.color.r == c.r && l.color.g == c.g; });
  };
  std::vector<std::pair<std::string, Color>> entries;
  if (drawn(Quantity::Position, pal.position)) entries.push_back({"position vector", pal.position});
  if (drawn(Quantity::Velocity, pal.velocity)) entries.push_back({"velocity", pal.velocity});
  if (drawn(Quantity::Velocity, pal.relative_velocity))
    entries.push_back({"\u03c9 \u00d7 r (relative part)", pal.relative_velocity});
  if (drawn(Quantity::Acceleration, pal.acceleration))
    entries.push_back({"acceleration", pal.acceleration});
  if (drawn(Quantity::AngularVelocity, pal.angular_velocity))
    entries.push_back({"angular velocity", pal.angular_velocity});
  // In the first trace's colour (styles may set it); none when no point moves over the whole
  // motion (a hover: nothing is traced), the same in every frame.
  const float pixel = worldPerPixel() * options_.scale;
  const bool traced = std::any_of(motion_.traces.begin(), motion_.traces.end(), [&](const auto& t) {
    return std::any_of(t.begin(), t.end(),
                       [&](const auto& p) { return (p - t.front()).norm() > pixel; });
  });
  if (ly.traces && !show.traces.empty() && traced)
    entries.push_back(
        {"trajectory", styledColor(pal.trace, styleOf(scene_.styles.traces, show.traces.front()))});
  if (std::any_of(list.markers.begin(), list.markers.end(),
                  [](const Marker& m) { return m.shape == MarkerShape::Icr; }))
    entries.push_back({"instantaneous centre of rotation", pal.icr});
  if (ly.centrodes && !show.centrodes.empty() && drawnLine(pal.moving_centrode)) {
    entries.push_back({"fixed centrode", pal.fixed_centrode});
    entries.push_back({"moving centrode (dashed)", pal.moving_centrode});
  }
  if (ly.dynamics) addDynamicsLegend(list, options_.theme == Theme::Dark, entries);
  if (entries.empty()) return;
  // Screen-space anchors are in output pixels; sizes and offsets scale with the print scale.
  const float k = options_.scale;
  const float line_px = 22.0f * k, pad = 16.0f * k;
  std::size_t longest = 0;
  // Characters, not bytes: the estimate of the legend's width puts it in a right-hand corner.
  const auto chars = [](const std::string& u) {
    return std::size_t(
        std::count_if(u.begin(), u.end(), [](char c) { return (c & 0xC0) != 0x80; }));
  };
  for (const auto& e : entries) longest = std::max(longest, chars(e.first) + 3);
  const float box_w = float(longest) * kSmallPx * 0.47f * k,
              box_h = line_px * float(entries.size());
  // An animation's corner was chosen once for the whole motion (chooseLegendCorner); a still
  // figure's is the corner that covers the least of this picture.
  const float W = float(list.width), H = float(list.height);
  const Eigen::Vector2f corners[4] = {{pad, H - pad - box_h},
                                      {pad, pad},
                                      {W - pad - box_w, pad},
                                      {W - pad - box_w, H - pad - box_h}};
  int best = legend_corner_;
  if (still && !legend_framed_) {
    int best_count = -1;
    for (int c = 0; c < 4; ++c) {
      const Eigen::Vector2f lo = corners[c], hi = corners[c] + Eigen::Vector2f(box_w, box_h);
      int count = 0;
      const auto hit = [&](const Eigen::Vector3f& w) {
        const Eigen::Vector3f p = camera_.project(w, list.width, list.height);
        count += p.x() >= lo.x() && p.x() <= hi.x() && p.y() >= lo.y() && p.y() <= hi.y();
      };
      for (const Mesh& mesh : list.meshes) hit(mesh.pose.translation());
      for (const Arrow& a : list.arrows) {
        for (float u = 0; u <= 1.0f; u += 0.25f) hit(a.tail + u * (a.head - a.tail));
      }
      for (const Marker& mk : list.markers) hit(mk.position);
      for (const Text& t : list.texts)
        if (!t.screen_space) hit(t.anchor);
      for (std::size_t i = grid_lines; i < list.polylines.size(); ++i) {
        const auto& pts = list.polylines[i].points;
        for (std::size_t j = 0; j + 1 < pts.size(); ++j)
          for (float u = 0; u < 1.0f; u += 0.25f) hit(pts[j] + u * (pts[j + 1] - pts[j]));
      }
      if (best_count < 0 || count < best_count) {
        best = c;
        best_count = count;
      }
    }
  }
  float y = corners[best].y() + line_px * 0.75f;
  for (const auto& [text, color] : entries) {
    Text t;
    t.spans = {{"\u2501\u2501 ", Script::Normal, true, false}};
    for (TextSpan& span : legendText(text)) t.spans.push_back(std::move(span));
    t.screen_space = true;
    t.anchor = Eigen::Vector3f(corners[best].x(), y, 0);
    t.size_px = kSmallPx;
    t.color = color;
    t.halo_color = pal.halo;
    t.align = Align::Left;
    list.texts.push_back(t);
    y += line_px;
  }
}

}  // namespace kinviz::render
