#include "render/backends/vector/vector_drawing.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace kinviz::render::vector_drawing {

// ---------------------------------------------------------------------------------------------
// Polylines: butt caps, miter joins cut at 2.5 half widths, dashes along the whole length, and
// the fade (alpha from 0 at the first point to the colour's at the last) in steps of 1/64.
// ---------------------------------------------------------------------------------------------

void drawPolyline(cairo_t* cr, const ScreenPolyline& line) {
  if (!(line.half_width > 0.0f)) return;
  cairo_set_line_width(cr, 2.0 * line.half_width);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_MITER);
  cairo_set_miter_limit(cr, 2.5);
  const double dash = line.dash_px;
  // Strokes points [first, last] of a run, dashes counted from `start` along the line.
  const auto stroke = [&](const std::vector<Eigen::Vector2f>& px, std::size_t first,
                          std::size_t last, float start, float alpha) {
    if (last <= first) return;
    if (!line.dash_pattern.empty()) {
      const std::vector<double> pattern(line.dash_pattern.begin(), line.dash_pattern.end());
      cairo_set_dash(cr, pattern.data(), int(pattern.size()), start);
    } else if (dash > 0) {
      const double pattern[2] = {dash, dash};
      cairo_set_dash(cr, pattern, 2, start);
    } else {
      cairo_set_dash(cr, nullptr, 0, 0);
    }
    cairo_new_path(cr);
    cairo_move_to(cr, px[first].x(), px[first].y());
    for (std::size_t i = first + 1; i <= last; ++i) cairo_line_to(cr, px[i].x(), px[i].y());
    Color c = line.color;
    c.a = alpha;
    setSource(cr, c);
    cairo_stroke(cr);
  };
  const float total = line.length;
  for (const ScreenPolyline::Run& run : line.runs) {
    const std::size_t n = run.px.size();
    if (n < 2) continue;
    if (!line.fade || !(total > 0)) {
      stroke(run.px, 0, n - 1, run.along[0], line.color.a);
      continue;
    }
    // The fade in pieces of about equal alpha (64 steps); each shares its end with the next.
    const auto level = [&](std::size_t i) {
      const float mid = 0.5f * (run.along[i] + run.along[i + 1]);
      return std::min(63, int(std::floor(64.0f * mid / total)));
    };
    std::size_t first = 0;
    int current = level(0);
    for (std::size_t i = 1; i + 1 < n; ++i) {
      const int l = level(i);
      if (l == current) continue;
      stroke(run.px, first, i, run.along[first], line.color.a * (float(current) + 0.5f) / 64.0f);
      first = i;
      current = l;
    }
    stroke(run.px, first, n - 1, run.along[first], line.color.a * (float(current) + 0.5f) / 64.0f);
  }
  cairo_set_dash(cr, nullptr, 0, 0);
}

void drawLeader(cairo_t* cr, const LeaderLine& leader) {
  cairo_set_dash(cr, nullptr, 0, 0);
  cairo_set_line_width(cr, 2.0 * leader.half_width);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
  cairo_new_path(cr);
  cairo_move_to(cr, leader.from.x(), leader.from.y());
  cairo_line_to(cr, leader.to.x(), leader.to.y());
  setSource(cr, leader.color);
  cairo_stroke(cr);
}

}  // namespace kinviz::render::vector_drawing
