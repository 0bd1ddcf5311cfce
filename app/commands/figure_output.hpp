#pragma once
// The file formats `kinviz figure` writes, chosen by the output file's extension, and the
// atomic writing of the vector ones (render/backends/vector/vector_backend.hpp draws them).

#include <filesystem>

#include "app/cli/stage_times.hpp"
#include "render/backends/gl/gl_renderer.hpp"
#include "render/backends/vector/vector_backend.hpp"
#include "render/compose/composition.hpp"
#include "render/draw_list/draw_list.hpp"
#include "render/framing/crop.hpp"

namespace kinviz {

enum class FigureFormat { Png, Svg, Pdf };

/// The format for an output path by its extension (.png, .svg, .pdf, in any case). Throws
/// std::invalid_argument naming the extension and the accepted ones for anything else,
/// including no extension: kinviz never writes PNG bytes under another name. A path without an
/// extension that is standard output (-o /dev/stdout) is PNG.
FigureFormat figureFormatForPath(const std::filesystem::path& path);

/// Draws `list` as an SVG or PDF (format must be one of them) with the page size of its
/// pixels at `dpi`, an SVG's labels as `svg_text` says, and writes it to `path` atomically.
/// Throws IoError for the file, std::runtime_error when drawing fails.
void writeVectorFigure(const std::filesystem::path& path, const render::DrawList& list,
                       FigureFormat format, double dpi,
                       render::SvgText svg_text = render::SvgText::Text);
/// The same, of the rectangle `crop` of the picture only (--crop): the page is its size; marks
/// the stages "drawing" and "write" in `stages` if given.
void writeVectorFigure(const std::filesystem::path& path, const render::DrawList& list,
                       FigureFormat format, double dpi, const render::CropRect& crop,
                       render::SvgText svg_text = render::SvgText::Text,
                       StageTimes* stages = nullptr);

/// Writes a composition (render/compose/composition.hpp) as `format` to `path` atomically: SVG /
/// PDF by the vector backend at `dpi` (an SVG's labels as `svg_text` says), PNG by its CPU
/// raster, or by the GL renderer with `gl` (dpi > 0: the PNG's pHYs chunk). Returns the pixel
/// size written. Throws IoError for the file, std::runtime_error when drawing fails.
std::pair<int, int> writeCompositionFigure(const std::filesystem::path& path,
                                           const render::Composition& composition,
                                           FigureFormat format, double dpi,
                                           const render::RendererOptions* gl = nullptr,
                                           render::SvgText svg_text = render::SvgText::Text);

}  // namespace kinviz
