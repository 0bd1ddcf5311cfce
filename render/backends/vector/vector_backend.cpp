#include "render/backends/vector/vector_backend.hpp"

#include <cairo.h>

#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

#include "render/backends/vector/vector_drawing.hpp"
#include "render/finish/picture.hpp"

namespace kinviz::render {

const char* vectorFormatName(VectorFormat format) {
  return format == VectorFormat::Svg ? "svg" : "pdf";
}

namespace {

using vector_drawing::document;
using vector_drawing::drawPicture;
using vector_drawing::imageOf;
using vector_drawing::imageSurface;
using vector_drawing::kMaxImageSize;
using vector_drawing::pictureContext;
using vector_drawing::setSource;
using vector_drawing::SvgTextLayers;

// The list to draw: `given` when it has been through the finishing pass, else a finished copy
// (as a still). Throws std::invalid_argument for a size or scale out of range.
const DrawList& finishedList(const DrawList& given, std::optional<DrawList>& copy) {
  const DrawList& list = finishedOrCopy(given, copy);
  if (list.width < 1 || list.height < 1 || list.width > kMaxImageSize ||
      list.height > kMaxImageSize) {
    throw std::invalid_argument("vector: image size " + std::to_string(list.width) + " x " +
                                std::to_string(list.height) + " is out of range (expected 1.." +
                                std::to_string(kMaxImageSize) + " in each direction)");
  }
  if (!(list.scale > 0.0f) || !std::isfinite(list.scale)) {
    throw std::invalid_argument("vector: draw list scale must be a positive number, got " +
                                std::to_string(list.scale));
  }
  return list;
}

// A crop rectangle of a size the backends draw.
void checkCrop(const CropRect& crop) {
  if (crop.width < 1 || crop.height < 1 || crop.width > kMaxImageSize ||
      crop.height > kMaxImageSize) {
    throw std::invalid_argument("vector: crop size " + std::to_string(crop.width) + " x " +
                                std::to_string(crop.height) + " is out of range (expected 1.." +
                                std::to_string(kMaxImageSize) + " in each direction)");
  }
}

// The rectangle `crop` of the picture of `list`, its top-left at the surface's origin, the
// labels into `svg_text` when it is given. A crop beyond the picture shows background there, as
// a cropped GL image does.
void drawPicture(cairo_surface_t* surface, const DrawList& list, double units_per_px, bool raster,
                 const CropRect& crop, SvgTextLayers* svg_text = nullptr) {
  const auto context = pictureContext(surface, units_per_px, raster);
  cairo_t* cr = context.get();
  cairo_translate(cr, -crop.x, -crop.y);
  if (!list.transparent) {
    // The part of the crop outside the picture (the picture draws its own background).
    setSource(cr, list.background);
    cairo_set_fill_rule(cr, CAIRO_FILL_RULE_EVEN_ODD);
    cairo_rectangle(cr, crop.x, crop.y, crop.width, crop.height);
    cairo_rectangle(cr, 0, 0, list.width, list.height);
    cairo_fill(cr);
    cairo_set_fill_rule(cr, CAIRO_FILL_RULE_WINDING);
  }
  cairo_rectangle(cr, 0, 0, list.width, list.height);
  cairo_clip(cr);
  drawPicture(cr, list, svg_text);
}

}  // namespace

std::vector<std::uint8_t> renderVector(const DrawList& unfinished_or_finished,
                                       const VectorOptions& options) {
  std::optional<DrawList> finished_copy;
  const DrawList& list = finishedList(unfinished_or_finished, finished_copy);
  const CropRect crop = options.crop.value_or(CropRect{0, 0, list.width, list.height});
  checkCrop(crop);
  const bool svg_text = options.format == VectorFormat::Svg && options.svg_text == SvgText::Text;
  SvgTextLayers text;
  std::vector<std::uint8_t> bytes =
      document(crop.width, crop.height, options, [&](cairo_surface_t* surface, double units) {
        drawPicture(surface, list, units, false, crop, svg_text ? &text : nullptr);
      });
  if (svg_text) text.splice(bytes);
  return bytes;
}

Image renderRaster(const DrawList& unfinished_or_finished) {
  return renderRaster(unfinished_or_finished,
                      {0, 0, unfinished_or_finished.width, unfinished_or_finished.height});
}

Image renderRaster(const DrawList& unfinished_or_finished, const CropRect& crop) {
  std::optional<DrawList> finished_copy;
  const DrawList& list = finishedList(unfinished_or_finished, finished_copy);
  checkCrop(crop);
  Image image(crop.width, crop.height);
  const auto surface = vector_drawing::imageSurfaceOn(image);
  drawPicture(surface.get(), list, 1.0, true, crop);
  vector_drawing::toStraightRgba(surface.get(), image);
  return image;
}

}  // namespace kinviz::render
