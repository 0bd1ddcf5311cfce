#include "render/backends/vector/vector_drawing.hpp"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

namespace kinviz::render::vector_drawing {
namespace {

cairo_status_t appendBytes(void* closure, const unsigned char* data, unsigned int length) {
  auto* out = static_cast<std::vector<std::uint8_t>*>(closure);
  out->insert(out->end(), data, data + length);
  return CAIRO_STATUS_SUCCESS;
}

}  // namespace

// A cairo context on `surface`, `units_per_px` surface units per pixel of the pictures, with
// the font and anti-aliasing settings of every kinviz drawing (`raster`: sets the
// anti-aliasing of the pixels; documents keep cairo's defaults and stay vectors).
std::unique_ptr<cairo_t, ContextDeleter> pictureContext(cairo_surface_t* surface,
                                                        double units_per_px, bool raster) {
  std::unique_ptr<cairo_t, ContextDeleter> context(cairo_create(surface));
  cairo_t* cr = context.get();
  cairo_scale(cr, units_per_px, units_per_px);
  // Text: unhinted outlines at their exact positions; in pixels with grey coverage (no
  // sub-pixel colour), shapes with cairo's analytic coverage anti-aliasing.
  cairo_font_options_t* font_options = cairo_font_options_create();
  cairo_font_options_set_hint_style(font_options, CAIRO_HINT_STYLE_NONE);
  cairo_font_options_set_hint_metrics(font_options, CAIRO_HINT_METRICS_OFF);
  if (raster) {
    cairo_set_antialias(cr, CAIRO_ANTIALIAS_GOOD);
    cairo_font_options_set_antialias(font_options, CAIRO_ANTIALIAS_GRAY);
  }
  cairo_set_font_options(cr, font_options);
  cairo_font_options_destroy(font_options);
  return context;
}

// cairo's ARGB32: one native-endian 32-bit word per pixel, alpha in the top byte, colour
// premultiplied -> straight-alpha RGBA bytes, as the GL path reads back (alpha 0: black).
Image imageOf(cairo_surface_t* surface, int width, int height) {
  cairo_surface_flush(surface);
  Image out(width, height);
  const unsigned char* data = cairo_image_surface_get_data(surface);
  const int stride = cairo_image_surface_get_stride(surface);
  for (int y = 0; y < height; ++y) {
    const auto* row = reinterpret_cast<const std::uint32_t*>(data + std::size_t(y) * stride);
    std::uint8_t* p = out.pixel(0, y);
    for (int x = 0; x < width; ++x, p += 4) {
      const std::uint32_t argb = row[x];
      const unsigned a = argb >> 24;
      const unsigned c[3] = {(argb >> 16) & 0xFFu, (argb >> 8) & 0xFFu, argb & 0xFFu};
      p[3] = std::uint8_t(a);
      if (a == 255) {
        for (int k = 0; k < 3; ++k) p[k] = std::uint8_t(c[k]);
      } else if (a != 0) {
        for (int k = 0; k < 3; ++k) p[k] = std::uint8_t(std::min(255u, (c[k] * 255u + a / 2) / a));
      }  // a == 0: Image starts as zeros
    }
  }
  return out;
}

std::unique_ptr<cairo_surface_t, SurfaceDeleter> imageSurfaceOn(Image& image) {
  const int stride = cairo_format_stride_for_width(CAIRO_FORMAT_ARGB32, image.width);
  if (stride != image.width * 4)
    throw std::runtime_error("vector: cairo's row stride differs from the image's");
  std::unique_ptr<cairo_surface_t, SurfaceDeleter> surface(cairo_image_surface_create_for_data(
      image.rgba.data(), CAIRO_FORMAT_ARGB32, image.width, image.height, stride));
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error(std::string("vector: cairo cannot make a raster image: ") +
                             cairo_status_to_string(cairo_surface_status(surface.get())));
  }
  return surface;
}

void toStraightRgba(cairo_surface_t* surface, Image& image) {
  cairo_surface_flush(surface);
  std::uint8_t* p = image.rgba.data();
  const std::size_t n = std::size_t(image.width) * std::size_t(image.height);
  for (std::size_t i = 0; i < n; ++i, p += 4) {
    std::uint32_t argb;
    std::memcpy(&argb, p, 4);
    const unsigned a = argb >> 24;
    const unsigned c[3] = {(argb >> 16) & 0xFFu, (argb >> 8) & 0xFFu, argb & 0xFFu};
    p[3] = std::uint8_t(a);
    if (a == 255) {
      for (int k = 0; k < 3; ++k) p[k] = std::uint8_t(c[k]);
    } else if (a != 0) {
      for (int k = 0; k < 3; ++k) p[k] = std::uint8_t(std::min(255u, (c[k] * 255u + a / 2) / a));
    } else {
      p[0] = p[1] = p[2] = 0;
    }
  }
}

std::unique_ptr<cairo_surface_t, SurfaceDeleter> imageSurface(int width, int height) {
  std::unique_ptr<cairo_surface_t, SurfaceDeleter> surface(
      cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height));
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error(std::string("vector: cairo cannot make a raster image: ") +
                             cairo_status_to_string(cairo_surface_status(surface.get())));
  }
  return surface;
}

// A document of width x height pixels at options.dpi, drawn by `draw(surface, points_per_px)`.
std::vector<std::uint8_t> document(int width, int height, const VectorOptions& options,
                                   const std::function<void(cairo_surface_t*, double)>& draw) {
  if (!(options.dpi > 0.0) || !std::isfinite(options.dpi)) {
    throw std::invalid_argument("vector: dpi must be a positive number, got " +
                                std::to_string(options.dpi));
  }
  std::vector<std::uint8_t> bytes;
  const double points_per_px = 72.0 / options.dpi;
  const double w_pt = width * points_per_px, h_pt = height * points_per_px;
  std::unique_ptr<cairo_surface_t, SurfaceDeleter> surface(
      options.format == VectorFormat::Svg
          ? cairo_svg_surface_create_for_stream(appendBytes, &bytes, w_pt, h_pt)
          : cairo_pdf_surface_create_for_stream(appendBytes, &bytes, w_pt, h_pt));
  if (options.format == VectorFormat::Svg) {
    cairo_svg_surface_set_document_unit(surface.get(), CAIRO_SVG_UNIT_PT);
  } else {
    cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_CREATOR, "kinviz");
  }
  draw(surface.get(), points_per_px);
  cairo_surface_finish(surface.get());
  const cairo_status_t status = cairo_surface_status(surface.get());
  if (status != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error(std::string("vector: cairo fails writing the ") +
                             vectorFormatName(options.format) + ": " +
                             cairo_status_to_string(status));
  }
  return bytes;
}

}  // namespace kinviz::render::vector_drawing
