#include "app/commands/figure_output.hpp"

#include <algorithm>
#include <cctype>
#include <stdexcept>
#include <string>

#include "app/io/atomic_file.hpp"
#include "app/io/png.hpp"
#include "render/backends/vector/vector_backend.hpp"

namespace kinviz {

FigureFormat figureFormatForPath(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  if (ext == ".png") return FigureFormat::Png;
  if (ext == ".svg") return FigureFormat::Svg;
  if (ext == ".pdf") return FigureFormat::Pdf;
  if (ext.empty() && isStandardOutput(path)) return FigureFormat::Png;  // -o /dev/stdout
  const std::string what =
      ext.empty() ? std::string("has no extension") : "has the extension '" + ext + "'";
  throw std::invalid_argument("'" + path.string() + "' " + what +
                              ", expected one kinviz writes: .png, .svg or .pdf");
}

void writeVectorFigure(const std::filesystem::path& path, const render::DrawList& list,
                       FigureFormat format, double dpi, render::SvgText svg_text) {
  writeVectorFigure(path, list, format, dpi, {0, 0, list.width, list.height}, svg_text);
}

void writeVectorFigure(const std::filesystem::path& path, const render::DrawList& list,
                       FigureFormat format, double dpi, const render::CropRect& crop,
                       render::SvgText svg_text, StageTimes* stages) {
  if (format == FigureFormat::Png) {
    throw std::invalid_argument("writeVectorFigure: PNG is not a vector format");
  }
  render::VectorOptions options;
  options.format =
      format == FigureFormat::Svg ? render::VectorFormat::Svg : render::VectorFormat::Pdf;
  options.dpi = dpi;
  options.crop = crop;
  options.svg_text = svg_text;
  const std::vector<std::uint8_t> bytes = render::renderVector(list, options);
  if (stages) stages->mark("drawing");
  writeFileAtomic(path, bytes, Durability::Replaced);
  if (stages) stages->mark("write");
}

std::pair<int, int> writeCompositionFigure(const std::filesystem::path& path,
                                           const render::Composition& composition,
                                           FigureFormat format, double dpi,
                                           const render::RendererOptions* gl,
                                           render::SvgText svg_text) {
  if (format != FigureFormat::Png) {
    render::VectorOptions options;
    options.format =
        format == FigureFormat::Svg ? render::VectorFormat::Svg : render::VectorFormat::Pdf;
    options.dpi = dpi > 0 ? dpi : 96.0;
    options.svg_text = svg_text;
    writeFileAtomic(path, render::renderVector(composition, options), Durability::Replaced);
    return {composition.width, composition.height};
  }
  render::Image image;
  if (gl) {
    render::GlRenderer renderer(*gl);
    renderer.render(composition, image);
  } else {
    image = render::renderRaster(composition);
  }
  PngOptions png;
  png.dpi = dpi;
  writePng(path, image, png, Durability::Replaced);
  return {image.width, image.height};
}

}  // namespace kinviz
