#include "render/backends/vector/vector_drawing.hpp"

#include <cairo.h>

#include <cmath>

namespace kinviz::render::vector_drawing {

// ---------------------------------------------------------------------------------------------
// Arrows and markers: the shapes of the GL shaders' distance fields, filled, with the dark
// outline ring as a stroke under the fill.
// ---------------------------------------------------------------------------------------------

namespace {

// Fills the current path with `fill` over a ring `outline` wide around it in `ring`; through
// a group when translucent, so the overlap is not blended twice.
void fillWithOutline(cairo_t* cr, const Color& fill, const Color& ring, float outline) {
  const bool group = fill.a < 1.0f || ring.a < 1.0f;
  if (group) cairo_push_group(cr);
  if (outline > 0.0f) {
    cairo_set_line_width(cr, 2.0 * outline);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    setSourceOpaque(cr, ring);
    cairo_stroke_preserve(cr);
  }
  setSourceOpaque(cr, fill);
  cairo_fill(cr);
  if (group) {
    cairo_pop_group_to_source(cr);
    cairo_paint_with_alpha(cr, fill.a);
  }
}

}  // namespace

void drawArrow(cairo_t* cr, const ScreenArrow& arrow) {
  if (!arrow.visible || arrow.outline.size() < 3) return;
  cairo_new_path(cr);
  cairo_move_to(cr, arrow.outline[0].x(), arrow.outline[0].y());
  for (std::size_t i = 1; i < arrow.outline.size(); ++i) {
    cairo_line_to(cr, arrow.outline[i].x(), arrow.outline[i].y());
  }
  cairo_close_path(cr);
  fillWithOutline(cr, arrow.fill, arrow.outline_color, arrow.outline_px);
}

void drawMarker(cairo_t* cr, const ScreenMarker& marker) {
  if (!marker.visible || !(marker.radius > 0.0f)) return;
  const float R = marker.radius, lw = marker.line_half_width;
  const double x = marker.centre.x(), y = marker.centre.y();
  const auto circle = [&](double r) {
    cairo_new_sub_path(cr);
    cairo_arc(cr, x, y, r, 0, 2 * M_PI);
    cairo_close_path(cr);
  };
  const auto segment = [&](double dx0, double dy0, double dx1, double dy1) {
    cairo_move_to(cr, x + dx0, y + dy0);
    cairo_line_to(cr, x + dx1, y + dy1);
  };
  cairo_new_path(cr);
  if (marker.shape == MarkerShape::Dot) {
    circle(R);
    fillWithOutline(cr, marker.fill, marker.outline_color, marker.outline_px);
    return;
  }
  // The strokes as one group, so where they cross they are blended once.
  const bool group = marker.fill.a < 1.0f;
  if (group) cairo_push_group(cr);
  setSourceOpaque(cr, marker.fill);
  if (marker.shape == MarkerShape::CentreOfMass) {
    // The two filled quarters (x y < 0: upper right and lower left, y down), then the ring.
    for (const double start : {-0.5 * M_PI, 0.5 * M_PI}) {
      cairo_move_to(cr, x, y);
      cairo_arc(cr, x, y, R, start, start + 0.5 * M_PI);
      cairo_close_path(cr);
    }
    cairo_fill(cr);
    circle(R - lw);
  }
  if (marker.shape == MarkerShape::Circle || marker.shape == MarkerShape::Icr) circle(R - lw);
  if (marker.shape == MarkerShape::Cross) {
    const double a = 0.7071 * R;
    segment(-a, -a, a, a);
    segment(-a, a, a, -a);
  } else if (marker.shape == MarkerShape::Icr) {
    const double c = 1.3 * R;
    segment(-c, 0, c, 0);
    segment(0, -c, 0, c);
  }
  cairo_set_dash(cr, nullptr, 0, 0);
  cairo_set_line_width(cr, 2.0 * lw);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_stroke(cr);
  if (group) {
    cairo_pop_group_to_source(cr);
    cairo_paint_with_alpha(cr, marker.fill.a);
  }
}

}  // namespace kinviz::render::vector_drawing
