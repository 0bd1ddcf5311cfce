// The legend of a scene view: one line per kind of quantity the picture draws, in its colour,
// in a corner of the picture: for an animation the corner chosen once for the whole motion
// (SceneView::chooseLegendCorner, from the motion samples), for a still figure the corner that
// covers the least of this picture (SceneView::addLegend).

#include "render/view/scene_view.hpp"

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "render/text/label_markup.hpp"
#include "render/view/dynamics_view.hpp"
#include "render/view/element_style.hpp"
#include "render/view/view_parts.hpp"

namespace kinviz::render {

namespace {

// A legend's lines and its distance from the picture's edges, pixels at scale 1.
constexpr float kLegendLinePx = 22.0f;
constexpr float kLegendPadPx = 16.0f;

// Where a legend goes: the height of its lines and the size of its box (output pixels), and
// the box's top left in each corner of the picture (bottom left, top left, top right, bottom
// right).
struct LegendBox {
  float line_px;
  float width, height;
  Eigen::Vector2f corners[4];
};

// The box of a legend of `lines` lines whose longest has `longest` characters (its line sample
// included), in a picture of width x height output pixels at print scale k.
LegendBox legendBox(std::size_t longest, std::size_t lines, float k, int width, int height) {
  const float line_px = kLegendLinePx * k, pad = kLegendPadPx * k;
  const float box_w = float(longest) * kSmallPx * 0.47f * k, box_h = line_px * float(lines);
  const float W = float(width), H = float(height);
  return {line_px,
          box_w,
          box_h,
          {{pad, H - pad - box_h},
           {pad, pad},
           {W - pad - box_w, pad},
           {W - pad - box_w, H - pad - box_h}}};
}

}  // namespace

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
  if (ly.icr && scene_.graphical.hasCurvature()) {
    entries.push_back("inflection circle (dashed)");
    entries.push_back("second Bresse circle (dotted)");
    entries.push_back("osculating circle");
  }
  legend_corner_ = 0;
  if (entries.empty()) return;
  std::size_t longest = 0;
  for (const auto& e : entries) longest = std::max(longest, e.size() + 3);
  const int w = options_.width, h = options_.height;
  const LegendBox box = legendBox(longest, entries.size(), options_.scale, w, h);
  const float box_w = box.width, box_h = box.height;
  const Eigen::Vector2f* corners = box.corners;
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
  // The curvature of a link's motion (curvature_view.cpp), in the colours drawn there.
  if (ly.icr && scene_.graphical.hasCurvature()) {
    if (drawnLine(pal.acceleration))
      entries.push_back({"inflection circle (dashed)", pal.acceleration});
    if (drawnLine(pal.relative_velocity))
      entries.push_back({"second Bresse circle (dotted)", pal.relative_velocity});
    if (drawnLine(pal.angular_velocity))
      entries.push_back({"osculating circle", pal.angular_velocity});
  }
  if (ly.dynamics) addDynamicsLegend(list, options_.theme == Theme::Dark, entries);
  if (entries.empty()) return;
  // Screen-space anchors are in output pixels; sizes and offsets scale with the print scale.
  std::size_t longest = 0;
  // Characters, not bytes: the estimate of the legend's width puts it in a right-hand corner.
  const auto chars = [](const std::string& u) {
    return std::size_t(
        std::count_if(u.begin(), u.end(), [](char c) { return (c & 0xC0) != 0x80; }));
  };
  for (const auto& e : entries) longest = std::max(longest, chars(e.first) + 3);
  const LegendBox box = legendBox(longest, entries.size(), options_.scale, list.width, list.height);
  const float line_px = box.line_px, box_w = box.width, box_h = box.height;
  const Eigen::Vector2f* corners = box.corners;
  // An animation's corner was chosen once for the whole motion (chooseLegendCorner); a still
  // figure's is the corner that covers the least of this picture.
  int best = legend_corner_;
  if (still && !legend_framed_) {
    // The picture's places projected once (Camera::project's product, its matrices made once:
    // a trace may hold a million points), then counted in each corner.
    const Eigen::Matrix4f projection_view =
        camera_.projectionMatrix(float(list.width) / float(list.height)) * camera_.view();
    std::vector<Eigen::Vector2f> seen;
    const auto hit = [&](const Eigen::Vector3f& w) {
      const Eigen::Vector4f clip = projection_view * w.homogeneous();
      const Eigen::Vector3f ndc = clip.head<3>() / clip.w();
      seen.emplace_back((ndc.x() * 0.5f + 0.5f) * float(list.width),
                        (0.5f - ndc.y() * 0.5f) * float(list.height));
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
    int best_count = -1;
    for (int c = 0; c < 4; ++c) {
      const Eigen::Vector2f lo = corners[c], hi = corners[c] + Eigen::Vector2f(box_w, box_h);
      int count = 0;
      for (const Eigen::Vector2f& p : seen)
        count += p.x() >= lo.x() && p.x() <= hi.x() && p.y() >= lo.y() && p.y() <= hi.y();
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
