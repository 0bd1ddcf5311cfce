#include "render/backends/vector/vector_drawing.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "render/solids/solid_facet_merge.hpp"
#include "render/solids/solid_polygons.hpp"

namespace kinviz::render::vector_drawing {

// ---------------------------------------------------------------------------------------------
// Solids and the depth-tested lines among them
// ---------------------------------------------------------------------------------------------

namespace {

// A convex polygon grown by `delta` pixels across its inner edges (edges on the outline stay:
// the silhouette keeps its exact place). Repeated corners are dropped first.
std::vector<Eigen::Vector2f> grown(const std::vector<Eigen::Vector2f>& points,
                                   const std::vector<char>& inner, float delta) {
  std::vector<Eigen::Vector2f> p;
  std::vector<char> flag;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const bool in = i < inner.size() && inner[i];
    if (!p.empty() && (points[i] - p.back()).squaredNorm() <= 1e-8f) {
      flag.back() = in;  // the zero-length edge goes; the next one leaves from here
      continue;
    }
    p.push_back(points[i]);
    flag.push_back(in);
  }
  while (p.size() > 1 && (p.front() - p.back()).squaredNorm() <= 1e-8f) {
    p.pop_back();
    flag.pop_back();
  }
  const std::size_t n = p.size();
  if (n < 3) return p;
  float area = 0;  // orientation: the outward normal of an edge is on the side away from it
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2f& a = p[i];
    const Eigen::Vector2f& b = p[(i + 1) % n];
    area += a.x() * b.y() - b.x() * a.y();
  }
  const float sign = area >= 0 ? 1.0f : -1.0f;
  std::vector<Eigen::Vector2f> normals(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2f e = (p[(i + 1) % n] - p[i]).normalized();
    normals[i] = sign * Eigen::Vector2f(e.y(), -e.x());
  }
  std::vector<Eigen::Vector2f> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    // The corner moves so that the edge before it moves out by d1 and the edge after it by d2.
    const std::size_t h = (i + n - 1) % n;
    const Eigen::Vector2f& n1 = normals[h];
    const Eigen::Vector2f& n2 = normals[i];
    const float d1 = flag[h] ? delta : 0.0f, d2 = flag[i] ? delta : 0.0f;
    const float det = n1.x() * n2.y() - n1.y() * n2.x();
    Eigen::Vector2f offset;
    if (std::abs(det) > 1e-3f) {
      offset = {(d1 * n2.y() - d2 * n1.y()) / det, (n1.x() * d2 - n2.x() * d1) / det};
    } else {
      offset = n2 * std::max(d1, d2);  // (nearly) straight on
    }
    const float len = offset.norm();
    if (len > 4.0f * delta) offset *= 4.0f * delta / len;
    out[i] = p[i] + offset;
  }
  return out;
}

// Fills the current path with `pattern` coloured by `stops`, and releases the pattern.
void fillGradient(cairo_t* cr, cairo_pattern_t* pattern, const std::vector<GradientStop>& stops) {
  for (const GradientStop& s : stops) {
    const Color& c = s.color;
    cairo_pattern_add_color_stop_rgba(pattern, s.offset, c.r, c.g, c.b, c.a);
  }
  cairo_set_source(cr, pattern);
  cairo_fill(cr);
  cairo_pattern_destroy(pattern);
}

// Fills the current path with a radial gradient (sphere_gradient.hpp): in pattern
// coordinates from its focus (radius 0) to its circle, placed by its pixels <- pattern map.
void fillRadial(cairo_t* cr, const RadialGradient& g) {
  cairo_pattern_t* pattern = cairo_pattern_create_radial(g.focus.x(), g.focus.y(), 0.0,
                                                         g.centre.x(), g.centre.y(), g.radius);
  const Eigen::Matrix2f inv = g.linear.inverse();
  const Eigen::Vector2f shift = -(inv * g.offset);
  cairo_matrix_t m;  // user (pixels) -> pattern
  cairo_matrix_init(&m, inv(0, 0), inv(1, 0), inv(0, 1), inv(1, 1), shift.x(), shift.y());
  cairo_pattern_set_matrix(pattern, &m);
  cairo_pattern_set_extend(pattern, CAIRO_EXTEND_PAD);
  fillGradient(cr, pattern, g.stops);
}

// Fills one face. An opaque face is grown by a third of a pixel across its inner edges, under
// the faces drawn after it, which closes the anti-aliasing seams between neighbouring faces.
void fillPolygon(cairo_t* cr, const ShadedPolygon& poly) {
  const bool opaque = poly.color.a >= 1.0f;
  const std::vector<Eigen::Vector2f> points =
      opaque ? grown(poly.points, poly.inner_edge, 0.33f) : poly.points;
  if (points.size() < 3) return;
  cairo_new_path(cr);
  cairo_move_to(cr, points[0].x(), points[0].y());
  for (std::size_t i = 1; i < points.size(); ++i) cairo_line_to(cr, points[i].x(), points[i].y());
  cairo_close_path(cr);
  if (poly.radial) {
    fillRadial(cr, *poly.radial);
  } else if (poly.gradient) {
    cairo_pattern_t* gradient =
        cairo_pattern_create_linear(poly.from.x(), poly.from.y(), poly.to.x(), poly.to.y());
    const Color& a = poly.from_color;
    const Color& b = poly.to_color;
    if (poly.stops.empty()) {
      cairo_pattern_add_color_stop_rgba(gradient, 0, a.r, a.g, a.b, a.a);
      cairo_pattern_add_color_stop_rgba(gradient, 1, b.r, b.g, b.b, b.a);
    }
    fillGradient(cr, gradient, poly.stops);
  } else {
    setSource(cr, poly.color);
    cairo_fill(cr);
  }
}

}  // namespace

// The faces of the solids (in their back-to-front order) and the depth-tested polylines (grid,
// traces) among them: a polyline goes before the first face nearer to the eye than its middle
// point, so a grid behind the bodies stays under them, a trace in a body's plane passes under
// the body's front and an ICR ray lifted towards the eye goes over it.
void drawSolidsAndLines(cairo_t* cr, const DrawList& list) {
  const std::vector<ShadedPolygon> polygons =
      mergeSolidFacets(shadedSolids(list, SphereFill::Radial));
  const Eigen::Matrix4f view = list.camera.view();
  std::vector<std::pair<std::size_t, std::size_t>> lines;  // (before polygon, polyline)
  for (std::size_t i = 0; i < list.finished.polylines.size() && i < list.polylines.size(); ++i) {
    const Polyline& line = list.polylines[i];
    if (list.finished.polylines[i].on_top || line.points.empty()) continue;
    Eigen::Vector3f centre = Eigen::Vector3f::Zero();
    for (const Eigen::Vector3f& p : line.points) centre += p;
    const float depth = -(view * (centre / float(line.points.size())).homogeneous()).z();
    std::size_t before = 0;
    while (before < polygons.size() && !(polygons[before].depth < depth)) ++before;
    lines.emplace_back(before, i);
  }
  std::stable_sort(lines.begin(), lines.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::size_t next = 0;
  for (std::size_t k = 0; k <= polygons.size(); ++k) {
    for (; next < lines.size() && lines[next].first == k; ++next) {
      drawPolyline(cr, list.finished.polylines[lines[next].second]);
    }
    if (k < polygons.size()) fillPolygon(cr, polygons[k]);
  }
}

}  // namespace kinviz::render::vector_drawing
