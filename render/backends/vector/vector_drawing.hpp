#pragma once
// The vector backend's drawing with cairo, shared by its files (the API is vector_backend.hpp):
// one finished picture drawn in the order of the GL picture (vector_drawing.cpp) from its
// polylines and leader lines (vector_lines.cpp), arrows and markers (vector_markers.cpp), labels
// (vector_text.cpp) and solids (vector_solids.cpp), onto the surfaces of a document or a CPU
// raster (vector_surfaces.cpp). Coordinates are pixels of the draw list. Internal to
// render/backends/vector/.

#include <cairo.h>
#include <ft2build.h>
#include FT_FREETYPE_H

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "render/backends/vector/vector_backend.hpp"
#include "render/draw_list/draw_list.hpp"
#include "render/draw_list/image.hpp"
#include "render/finish/picture.hpp"
#include "render/text/font.hpp"

namespace kinviz::render::vector_drawing {

/// The largest width and height of a picture, a crop or a composition, in pixels.
inline constexpr int kMaxImageSize = 8192;

// ---------------------------------------------------------------------------------------------
// Colours and the picture (vector_drawing.cpp)
// ---------------------------------------------------------------------------------------------

/// Makes `c` (with its alpha) the source of `cr`.
void setSource(cairo_t* cr, const Color& c);
/// Makes `c` without its alpha (opaque) the source of `cr`.
void setSourceOpaque(cairo_t* cr, const Color& c);

/// Draws the finished picture of `list` with `cr` (its pixel (0, 0) at the context's origin);
/// throws std::runtime_error when cairo fails or a font is missing.
void drawPicture(cairo_t* cr, const DrawList& list);

// ---------------------------------------------------------------------------------------------
// The items of a picture
// ---------------------------------------------------------------------------------------------

/// Strokes a finished polyline (vector_lines.cpp); needs `cr` in pixels of the list.
void drawPolyline(cairo_t* cr, const ScreenPolyline& line);
/// Strokes a label's leader line (vector_lines.cpp).
void drawLeader(cairo_t* cr, const LeaderLine& leader);

/// Fills an arrow's outline over its outline ring (vector_markers.cpp).
void drawArrow(cairo_t* cr, const ScreenArrow& arrow);
/// Draws a marker of its shape (vector_markers.cpp).
void drawMarker(cairo_t* cr, const ScreenMarker& marker);

/// The DejaVu faces of the layout as cairo font faces (vector_text.cpp).
struct CairoFonts {
  const FontSet* fonts = &defaultFonts();  // the faces of the layout: file names, em size
  FT_Library library = nullptr;
  std::array<cairo_font_face_t*, kFontStyleCount> faces{};
};

/// The fonts of every label, made on the first call and kept for the process; throws
/// std::runtime_error when FreeType fails or cannot load a font file.
CairoFonts& cairoFonts();
/// Draws a label's halo and glyphs with `fonts` (vector_text.cpp).
void drawLabel(cairo_t* cr, CairoFonts& fonts, const FinishedLabel& label);

/// Draws the solids of `list` with its depth-tested polylines among them (vector_solids.cpp).
void drawSolidsAndLines(cairo_t* cr, const DrawList& list);

// ---------------------------------------------------------------------------------------------
// Surfaces and contexts (vector_surfaces.cpp)
// ---------------------------------------------------------------------------------------------

struct SurfaceDeleter {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
struct ContextDeleter {
  void operator()(cairo_t* c) const { cairo_destroy(c); }
};

/// A cairo context on `surface` at `units_per_px` surface units per pixel with the font and
/// anti-aliasing settings of every kinviz drawing (`raster`: those of pixels).
std::unique_ptr<cairo_t, ContextDeleter> pictureContext(cairo_surface_t* surface,
                                                        double units_per_px, bool raster);

/// A width x height ARGB32 image surface; throws std::runtime_error when cairo cannot make it.
std::unique_ptr<cairo_surface_t, SurfaceDeleter> imageSurface(int width, int height);
/// The straight-alpha RGBA pixels of the width x height image surface `surface`.
Image imageOf(cairo_surface_t* surface, int width, int height);

/// The bytes of a document of width x height pixels in options.format at options.dpi, drawn by
/// `draw(surface, points_per_px)`. Throws std::invalid_argument for a dpi that is not positive,
/// std::runtime_error when cairo fails writing it.
std::vector<std::uint8_t> document(int width, int height, const VectorOptions& options,
                                   const std::function<void(cairo_surface_t*, double)>& draw);

}  // namespace kinviz::render::vector_drawing
