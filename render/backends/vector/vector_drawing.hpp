#pragma once
// The vector backend's drawing with cairo, shared by its files (the API is vector_backend.hpp):
// one finished picture drawn in the order of the GL picture (vector_drawing.cpp) from its
// polylines and leader lines (vector_lines.cpp), arrows and markers (vector_markers.cpp), labels
// (vector_text.cpp; in an SVG as <text> elements, vector_svg_text.cpp and
// vector_svg_text_splice.cpp) and solids (vector_solids.cpp), onto the surfaces of a document or
// a CPU raster (vector_surfaces.cpp). Coordinates are pixels of the draw list. Internal to
// render/backends/vector/.

#include <cairo.h>
#include <ft2build.h>
#include FT_FREETYPE_H

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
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

class SvgTextLayers;

/// Draws the finished picture of `list` with `cr` (its pixel (0, 0) at the context's origin),
/// its labels as glyphs, or into `svg_text` as <text> elements when it is given; throws
/// std::runtime_error when cairo fails or a font is missing.
void drawPicture(cairo_t* cr, const DrawList& list, SvgTextLayers* svg_text = nullptr);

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

// ---------------------------------------------------------------------------------------------
// Labels as SVG text (vector_svg_text.cpp, vector_svg_text_splice.cpp)
// ---------------------------------------------------------------------------------------------

/// The <text> elements of `labels` (one per label, a <tspan> per run of one face and size, in
/// it one per glyph at its pen position, the spaces the layout does not draw put back; a halo
/// as a clone of the text under it) in a <g> whose transform is `to_device` (pixels of the
/// labels -> units of the document). The texts with a halo get the ids kinviz-label-N from
/// `next_id` on, which it counts up.
std::string svgTextElements(const std::vector<FinishedLabel>& labels, const FontSet& fonts,
                            const cairo_matrix_t& to_device, int& next_id);

/// The labels of an SVG document as text elements. cairo writes no <text>: each picture's
/// labels leave a marker in cairo's drawing where they are drawn in the paint order (inside
/// the clip of their panel), and splice() replaces the markers by their text elements once
/// cairo has written the document.
class SvgTextLayers {
 public:
  /// Draws with `cr` the marker of `labels`, which are drawn in the current transform and clip
  /// of `cr`, and keeps their text elements. Labels wholly clipped away leave nothing.
  void add(cairo_t* cr, const FontSet& fonts, const std::vector<FinishedLabel>& labels);
  /// Replaces the markers in `svg`, the document cairo wrote, by the text elements, in the
  /// order they were added; throws std::runtime_error when they are not there as drawn.
  void splice(std::vector<std::uint8_t>& svg) const;

 private:
  std::vector<std::string> layers_;
  int next_id_ = 1;  // of the next label with a halo (kinviz-label-N)
};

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
/// An ARGB32 image surface drawing into `image`'s pixels (all zero: transparent, as cairo's own
/// surfaces start), so that no second buffer of the picture's size is made and faulted in;
/// toStraightRgba turns them into the image's RGBA afterwards. Throws like imageSurface.
std::unique_ptr<cairo_surface_t, SurfaceDeleter> imageSurfaceOn(Image& image);
/// Converts the pixels `surface` (from imageSurfaceOn(image)) drew into image in place, as
/// imageOf does.
void toStraightRgba(cairo_surface_t* surface, Image& image);

/// The bytes of a document of width x height pixels in options.format at options.dpi, drawn by
/// `draw(surface, points_per_px)`. Throws std::invalid_argument for a dpi that is not positive,
/// std::runtime_error when cairo fails writing it.
std::vector<std::uint8_t> document(int width, int height, const VectorOptions& options,
                                   const std::function<void(cairo_surface_t*, double)>& draw);

}  // namespace kinviz::render::vector_drawing
