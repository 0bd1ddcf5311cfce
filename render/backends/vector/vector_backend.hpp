#pragma once
// The vector backend: a finished draw list -> an SVG or PDF document through cairo, the same
// picture the GL backend rasterises. Solids become depth-sorted shaded polygons
// (solid_polygons.hpp), joined (solid_facet_merge.hpp), a sphere part one path with one radial
// gradient (sphere_gradient.hpp, orthographic cameras); lines, arrows, markers and labels are drawn
// as the GL shaders draw them, in pixels of the draw list, and the page is width x height pixels at
// `dpi` (points = pixels * 72 / dpi). Text is real text in the DejaVu faces the raster picture
// uses: in a PDF cairo's text with the faces embedded as subsets (it can be selected and
// searched), in an SVG <text> elements at the glyphs' pen positions (vector_svg_text.cpp; cairo
// writes glyph outlines, kept as SvgText::Outlines). The same drawing onto a
// cairo image surface is the CPU raster of a still figure (renderRaster; the analogue of
// matplotlib's Agg): no GL context, no shader compiles, a fraction of the GL path's memory. No GL.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "render/compose/composition.hpp"
#include "render/draw_list/draw_list.hpp"
#include "render/draw_list/image.hpp"
#include "render/framing/crop.hpp"

namespace kinviz::render {

enum class VectorFormat { Svg, Pdf };

/// How an SVG draws the labels: as <text> elements in the DejaVu faces, each glyph at the pen
/// position of the finished picture (editable, searchable; the viewer needs the fonts), or as
/// cairo's glyph outlines (the same look without the fonts; the text cannot be edited).
enum class SvgText { Text, Outlines };

struct VectorOptions {
  VectorFormat format = VectorFormat::Svg;
  /// Pixels per inch of the draw list: sets the physical page size. 96 is the CSS pixel, so an
  /// SVG shown in a browser at 100% has the draw list's pixel size.
  double dpi = 96.0;
  /// Draw only this rectangle of the picture (--crop, crop.hpp): the page is its size, the
  /// part outside the image is background.
  std::optional<CropRect> crop{};
  /// The labels of an SVG (a PDF always has cairo's text with embedded fonts).
  SvgText svg_text = SvgText::Text;
};

/// The document bytes for `list`. Throws std::invalid_argument for a size or scale out of
/// range or a dpi that is not positive, std::runtime_error when cairo fails or a font is
/// missing.
std::vector<std::uint8_t> renderVector(const DrawList& list, const VectorOptions& options);

/// The picture of `list` rasterised on the CPU by cairo (an ARGB32 image surface, anti-aliased
/// shapes, grey-anti-aliased unhinted glyph outlines), as straight-alpha RGBA of the list's
/// pixel size: a transparent background has alpha 0 (colour 0), as in the GL read-back.
/// Throws as renderVector does.
Image renderRaster(const DrawList& list);
/// The same, of the rectangle `crop` of the picture only.
Image renderRaster(const DrawList& list, const CropRect& crop);

/// The same for a composition (composition.hpp) whose lists are finished: its background, each
/// panel's picture clipped to its rectangle, the overlay over all. Throws std::invalid_argument
/// for an unfinished list, a panel list not of its rectangle's size or a size out of range.
std::vector<std::uint8_t> renderVector(const Composition& composition,
                                       const VectorOptions& options);
Image renderRaster(const Composition& composition);

/// A PDF of one page per composition, in order, each of the first one's size (a beamer slide
/// uncovers a construction page by page). Throws as renderVector does, and
/// std::invalid_argument for no pages or pages of different sizes.
std::vector<std::uint8_t> renderPdfPages(const std::vector<Composition>& pages, double dpi);

/// "svg" / "pdf".
const char* vectorFormatName(VectorFormat format);

}  // namespace kinviz::render
