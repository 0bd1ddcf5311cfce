#include "render/backends/vector/vector_backend.hpp"

#include <cairo.h>

#include <stdexcept>
#include <string>

#include "render/backends/vector/vector_drawing.hpp"

namespace kinviz::render {
namespace {

using vector_drawing::document;
using vector_drawing::drawPicture;
using vector_drawing::imageOf;
using vector_drawing::imageSurface;
using vector_drawing::kMaxImageSize;
using vector_drawing::pictureContext;
using vector_drawing::setSource;
using vector_drawing::SvgTextLayers;

// The composition: its background, each panel clipped to its rectangle, the overlay; the
// labels into `svg_text` when it is given.
void drawComposition(cairo_surface_t* surface, const Composition& c, double units_per_px,
                     bool raster, SvgTextLayers* svg_text = nullptr) {
  const auto context = pictureContext(surface, units_per_px, raster);
  cairo_t* cr = context.get();
  if (!c.transparent) {
    setSource(cr, c.background);
    cairo_rectangle(cr, 0, 0, c.width, c.height);
    cairo_fill(cr);
  }
  for (const CompositionPanel& p : c.panels) {
    cairo_save(cr);
    cairo_translate(cr, p.rect.x, p.rect.y);
    cairo_rectangle(cr, 0, 0, p.rect.w, p.rect.h);
    cairo_clip(cr);
    drawPicture(cr, p.list, svg_text);
    cairo_restore(cr);
  }
  drawPicture(cr, c.overlay, svg_text);
}

// Checks a composition's size and that its lists are finished; throws std::invalid_argument.
void checkComposition(const Composition& c) {
  if (c.width < 1 || c.height < 1 || c.width > kMaxImageSize || c.height > kMaxImageSize)
    throw std::invalid_argument("vector: composition size " + std::to_string(c.width) + " x " +
                                std::to_string(c.height) + " is out of range");
  const auto check = [](const DrawList& l) {
    if (!l.finished.done)
      throw std::invalid_argument("vector: a composition's lists must be finished first");
  };
  for (const CompositionPanel& p : c.panels) {
    check(p.list);
    if (p.list.width != p.rect.w || p.list.height != p.rect.h)
      throw std::invalid_argument("vector: a panel's list is not the size of its rectangle");
  }
  check(c.overlay);
}

}  // namespace

std::vector<std::uint8_t> renderVector(const Composition& composition,
                                       const VectorOptions& options) {
  checkComposition(composition);
  const bool svg_text = options.format == VectorFormat::Svg && options.svg_text == SvgText::Text;
  SvgTextLayers text;
  std::vector<std::uint8_t> bytes = document(
      composition.width, composition.height, options, [&](cairo_surface_t* surface, double units) {
        drawComposition(surface, composition, units, false, svg_text ? &text : nullptr);
      });
  if (svg_text) text.splice(bytes);
  return bytes;
}

std::vector<std::uint8_t> renderPdfPages(const std::vector<Composition>& pages, double dpi) {
  if (pages.empty()) throw std::invalid_argument("vector: a PDF of pages needs at least one page");
  for (const Composition& c : pages) {
    checkComposition(c);
    if (c.width != pages.front().width || c.height != pages.front().height)
      throw std::invalid_argument("vector: the pages of a PDF must have one size");
  }
  VectorOptions options;
  options.format = VectorFormat::Pdf;
  options.dpi = dpi;
  return document(pages.front().width, pages.front().height, options,
                  [&](cairo_surface_t* surface, double units) {
                    for (std::size_t i = 0; i < pages.size(); ++i) {
                      drawComposition(surface, pages[i], units, false);
                      if (i + 1 < pages.size()) cairo_surface_show_page(surface);
                    }
                  });
}

Image renderRaster(const Composition& composition) {
  checkComposition(composition);
  Image image(composition.width, composition.height);
  const auto surface = vector_drawing::imageSurfaceOn(image);
  drawComposition(surface.get(), composition, 1.0, true);
  vector_drawing::toStraightRgba(surface.get(), image);
  return image;
}

}  // namespace kinviz::render
