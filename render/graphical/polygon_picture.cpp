#include "render/graphical/polygon_picture.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "render/compose/composition.hpp"
#include "render/text/label_markup.hpp"

namespace kinviz::render {

namespace {

constexpr float kTitlePx = 18.0f;
constexpr float kVertexLabelPx = 18.0f;
constexpr float kNotePx = 14.0f;

/// One segment of the picture, in polygon units (m/s or m/s^2) from the pole.
struct Segment {
  Eigen::Vector3d from, to;
  Color color;
  bool arrow = true;
  bool dashed = false;
};

struct Vertex {
  Eigen::Vector3d tip;
  std::vector<TextSpan> label;
};

/// A key entry: a word in the colour of the segments it names.
struct KeyEntry {
  std::string word;
  Color color;
};

std::string lower(std::string s) {
  for (char& c : s)
    if (c >= 'A' && c <= 'Z') c = char(c - 'A' + 'a');
  return s;
}

/// The vertex label: the point's name in lowercase italic, a prime for accelerations, the link's
/// label as a subscript for the link's point under a sliding point (a_4), set as spans so that
/// no letter is taken for a quantity's bold symbol.
std::vector<TextSpan> vertexLabel(const Model& m, const PolygonVertex& v, bool prime) {
  const Point& p = m.points[std::size_t(v.point)];
  std::vector<TextSpan> spans;
  TextSpan name;
  name.text = lower(p.label.empty() ? p.name : p.label) + (prime ? "\u2032" : "");
  name.italic = true;
  name.serif = true;
  spans.push_back(name);
  if (v.coincident_link >= 0) {
    const Frame& f = m.frames[std::size_t(v.coincident_link)];
    TextSpan sub;
    sub.text = f.label.empty() ? f.name : f.label;
    sub.script = Script::Subscript;
    sub.serif = true;
    spans.push_back(sub);
  }
  return spans;
}

std::string valueText(double v, const char* unit) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g \"%s\"", v, unit);
  return buf;
}

DrawList picture(std::vector<Vertex> vertices, const std::vector<Segment>& segments,
                 const std::string& title, const std::string& pole, const char* unit,
                 const std::vector<KeyEntry>& key, const PolygonPictureStyle& style) {
  const Palette& pal = palette(style.theme);
  DrawList list = overlayList(style.width, style.height, style.scale);
  list.background = pal.background;
  list.transparent = style.transparent;
  const float s = style.scale;
  // Fit the pole and every tip inside the panel, below the title and above the scale bar.
  Eigen::Vector2d lo(0, 0), hi(0, 0);
  for (const Vertex& v : vertices) {
    lo = lo.cwiseMin(v.tip.head<2>());
    hi = hi.cwiseMax(v.tip.head<2>());
  }
  const float margin = 48.0f * s, top = 56.0f * s, bottom = 44.0f * s;
  const double w = std::max(1.0, double(style.width) - 2.0 * margin);
  const double h = std::max(1.0, double(style.height) - top - bottom - margin);
  const double span_x = std::max(hi.x() - lo.x(), 1e-12), span_y = std::max(hi.y() - lo.y(), 1e-12);
  const double k = std::min(w / span_x, h / span_y);  // pixels per unit
  const Eigen::Vector2d mid = 0.5 * (lo + hi);
  const Eigen::Vector2d centre(0.5 * double(style.width), top + 0.5 * margin + 0.5 * h + 0.0);
  // World of the overlay camera: (x, height - y) for pixel (x, y).
  const auto world = [&](const Eigen::Vector3d& u) {
    const double px = centre.x() + k * (u.x() - mid.x());
    const double py = centre.y() - k * (u.y() - mid.y());
    return Eigen::Vector3f(float(px), float(double(style.height) - py), 0.0f);
  };
  for (const Segment& g : segments) {
    if ((g.to - g.from).norm() * k < 0.5) continue;  // nothing to see
    if (g.arrow) {
      Arrow a;
      a.tail = world(g.from);
      a.head = world(g.to);
      a.color = g.color;
      a.width_px = 2.2f;
      a.head_px = 11.0f;
      list.arrows.push_back(a);
    } else {
      Polyline p;
      p.points = {world(g.from), world(g.to)};
      p.color = g.color;
      p.width_px = 2.0f;
      p.dashed = g.dashed;
      list.polylines.push_back(std::move(p));
    }
  }
  // The pole, and the vertices at one place (the fixed points at the pole: "o, c") under one
  // label, names joined by commas.
  TextSpan pole_span;
  pole_span.text = pole;
  pole_span.italic = true;
  pole_span.serif = true;
  vertices.insert(vertices.begin(), Vertex{Eigen::Vector3d::Zero(), {pole_span}});
  std::vector<bool> done(vertices.size(), false);
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    if (done[i]) continue;
    Marker mk;
    mk.position = world(vertices[i].tip);
    mk.color = pal.text;
    mk.shape = MarkerShape::Dot;
    mk.size_px = i == 0 ? 8.0f : 6.0f;
    list.markers.push_back(mk);
    std::vector<TextSpan> spans = vertices[i].label;
    std::vector<std::string> seen{spans.front().text};
    for (std::size_t j = i + 1; j < vertices.size(); ++j) {
      if (done[j] || (world(vertices[j].tip) - mk.position).norm() > 1.0f) continue;
      done[j] = true;
      const std::string& first = vertices[j].label.front().text;
      if (vertices[j].label.size() == 1 && std::find(seen.begin(), seen.end(), first) != seen.end())
        continue;  // the point O at the pole o
      seen.push_back(first);
      TextSpan comma;
      comma.text = ", ";
      comma.serif = true;
      spans.push_back(comma);
      spans.insert(spans.end(), vertices[j].label.begin(), vertices[j].label.end());
    }
    Text t;
    t.spans = std::move(spans);
    t.anchor = mk.position;
    t.offset_px = {8.0f, -8.0f};
    t.size_px = kVertexLabelPx;
    t.color = pal.text;
    t.halo_color = pal.halo;
    t.names = {ItemKind::Marker, int(list.markers.size()) - 1};
    list.texts.push_back(t);
  }
  // The title, top left, and the scale bar with its value, bottom left.
  CompositionOverlay overlay(list);
  overlay.text(title, {16.0f * s, 26.0f * s}, kTitlePx, Align::Left, pal.text);
  // The key under the title: what each colour stands for.
  float x = 16.0f * s;
  for (const KeyEntry& e : key) {
    TextSpan word;
    word.text = e.word;
    overlay.text({word}, {x, 46.0f * s}, kNotePx, Align::Left, e.color);
    x += (7.6f * float(e.word.size()) + 16.0f) * s;
  }
  const double bar = niceScaleLength(0.3 * double(style.width) / k);
  const float y = float(style.height) - 22.0f * s, x0 = 16.0f * s;
  const float x1 = x0 + float(bar * k);
  overlay.line({{x0, y}, {x1, y}}, pal.text, 2.0f);
  overlay.line({{x0, y - 5.0f * s}, {x0, y + 5.0f * s}}, pal.text, 2.0f);
  overlay.line({{x1, y - 5.0f * s}, {x1, y + 5.0f * s}}, pal.text, 2.0f);
  overlay.text(valueText(bar, unit), {x1 + 8.0f * s, y + 5.0f * s}, kNotePx, Align::Left, pal.text);
  return list;
}

Color withAlpha(Color c, float a) {
  c.a = a;
  return c;
}

}  // namespace

double niceScaleLength(double most) {
  if (!(most > 0.0) || !std::isfinite(most)) return 1.0;
  const double p = std::pow(10.0, std::floor(std::log10(most)));
  for (const double f : {5.0, 2.0, 1.0})
    if (f * p <= most) return f * p;
  return p;
}

DrawList velocityPolygonPicture(const Scene& scene, const VelocityPolygon& polygon,
                                const PolygonPictureStyle& style) {
  const Model& m = scene.model;
  const Palette& pal = palette(style.theme);
  std::vector<Vertex> vertices;
  std::vector<Segment> segments;
  for (const PolygonVertex& v : polygon.vertices) {
    vertices.push_back({v.tip, vertexLabel(m, v, false)});
    // The absolute velocities from the pole; the link's point under a sliding point dashed.
    segments.push_back(
        {Eigen::Vector3d::Zero(), v.tip, pal.velocity, v.coincident_link < 0, false});
  }
  for (const VelocityEdge& e : polygon.edges) {
    const Eigen::Vector3d& a = polygon.vertices[std::size_t(e.from)].tip;
    const bool sliding = e.kind == VelocityEdge::Kind::Sliding;
    segments.push_back(
        {a, a + e.value, sliding ? pal.relative_velocity : pal.text, sliding, false});
  }
  std::vector<KeyEntry> key{{"absolute", pal.velocity}, {"relative", pal.text}};
  const bool any_sliding =
      std::any_of(polygon.edges.begin(), polygon.edges.end(),
                  [](const VelocityEdge& e) { return e.kind == VelocityEdge::Kind::Sliding; });
  if (any_sliding) key.push_back({"sliding", pal.relative_velocity});
  return picture(vertices, segments, "velocity polygon", "o", "m/s", key, style);
}

DrawList accelerationPolygonPicture(const Scene& scene, const AccelerationPolygon& polygon,
                                    const PolygonPictureStyle& style) {
  const Model& m = scene.model;
  const Palette& pal = palette(style.theme);
  std::vector<Vertex> vertices;
  std::vector<Segment> segments;
  for (const PolygonVertex& v : polygon.vertices) {
    vertices.push_back({v.tip, vertexLabel(m, v, true)});
    segments.push_back(
        {Eigen::Vector3d::Zero(), v.tip, pal.acceleration, v.coincident_link < 0, false});
  }
  for (const AccelerationEdge& e : polygon.edges) {
    const Eigen::Vector3d& a = polygon.vertices[std::size_t(e.from)].tip;
    const bool sliding = e.kind == VelocityEdge::Kind::Sliding;
    // Normal then tangential (or Coriolis then sliding), head to tail from a' to b'.
    segments.push_back(
        {a, a + e.first, sliding ? pal.angular_velocity : withAlpha(pal.text, 0.8f), true, false});
    segments.push_back({a + e.first, a + e.first + e.second,
                        sliding ? pal.relative_velocity : pal.icr, true, false});
  }
  std::vector<KeyEntry> key{{"absolute", pal.acceleration},
                            {"normal", withAlpha(pal.text, 0.8f)},
                            {"tangential", pal.icr}};
  const bool any_sliding =
      std::any_of(polygon.edges.begin(), polygon.edges.end(),
                  [](const AccelerationEdge& e) { return e.kind == VelocityEdge::Kind::Sliding; });
  if (any_sliding) {
    key.push_back({"Coriolis", pal.angular_velocity});
    key.push_back({"sliding", pal.relative_velocity});
  }
  return picture(vertices, segments, "acceleration polygon", "o\u2032", "m/s²", key, style);
}

}  // namespace kinviz::render
