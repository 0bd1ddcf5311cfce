#include "render/backends/vector/vector_drawing.hpp"

#include <cairo.h>

#include <stdexcept>
#include <string>

namespace kinviz::render::vector_drawing {
namespace {

void checkStatus(cairo_t* cr) {
  const cairo_status_t status = cairo_status(cr);
  if (status != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error(std::string("vector: cairo fails drawing: ") +
                             cairo_status_to_string(status));
  }
}

}  // namespace

void setSource(cairo_t* cr, const Color& c) {
  cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a);
}

void setSourceOpaque(cairo_t* cr, const Color& c) {
  cairo_set_source_rgb(cr, c.r, c.g, c.b);
}

// Draws the finished picture of `list` with `cr` (its pixel (0, 0) at the context's origin).
// The one drawing code of every cairo surface, document or image, and of every panel.
void drawPicture(cairo_t* cr, const DrawList& list, SvgTextLayers* svg_text) {
  const FinishedPicture& fin = list.finished;
  CairoFonts* fonts = fin.labels.empty() || svg_text ? nullptr : &cairoFonts();
  if (!list.transparent) {
    setSource(cr, list.background);
    cairo_rectangle(cr, 0, 0, list.width, list.height);
    cairo_fill(cr);
  }
  // The order of the GL picture: solids with the depth-tested lines among them, then the
  // lines drawn on top, arrows, markers, leader lines and labels.
  drawSolidsAndLines(cr, list);
  for (const ScreenPolyline& p : fin.polylines) {
    if (p.on_top) drawPolyline(cr, p);
  }
  for (const ScreenArrow& a : fin.arrows) drawArrow(cr, a);
  for (const ScreenMarker& m : fin.markers) drawMarker(cr, m);
  for (const LeaderLine& l : fin.leaders) drawLeader(cr, l);
  if (fonts) {
    for (const FinishedLabel& label : fin.labels) drawLabel(cr, *fonts, label);
  } else if (svg_text && !fin.labels.empty()) {
    svg_text->add(cr, defaultFonts(), fin.labels);
  }
  checkStatus(cr);
}

}  // namespace kinviz::render::vector_drawing
