// The labels' <text> elements spliced into cairo's SVG at their place in the paint order. cairo
// cannot write text, so where a picture's labels are drawn (after everything they sit on,
// before the next panel and the overlay, inside the clip of their panel) a marker is drawn
// instead: a small square in a colour no picture uses, which cairo writes as one <path>
// element. Once the document is written, each marker element is replaced by its text elements.

#include <cairo.h>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <string_view>

#include "render/backends/vector/vector_drawing.hpp"

namespace kinviz::render::vector_drawing {
namespace {

// The marker's colour: components of 1/256ths, exact as doubles, so that cairo writes them as
// exactly these percentages. No colour of a picture is written so: theirs are 1/255ths
// (11.764706%) or shaded, to cairo's six decimals, and a marker must match all three.
constexpr double kMarkerRed = 30.0 / 256.0, kMarkerGreen = 222.0 / 256.0,
                 kMarkerBlue = 78.0 / 256.0;
// How cairo writes it (rgb(11.71875%,86.71875%,30.46875%)), up to the separators.
constexpr std::string_view kMarkerRedText = "rgb(11.71875%";
constexpr std::string_view kMarkerRestText[2] = {"86.71875%", "30.46875%"};

// The start of the element of the marker whose colour is at `at`, or npos when it is not a
// marker's <path> element.
std::size_t markerElementStart(std::string_view svg, std::size_t at) {
  const std::size_t open = svg.rfind('<', at);
  if (open == std::string_view::npos || svg.compare(open, 5, "<path") != 0)
    return std::string_view::npos;
  const std::size_t close = svg.find("/>", at);
  if (close == std::string_view::npos || svg.find('<', open + 1) < close)
    return std::string_view::npos;
  // The other two components follow in the same colour.
  std::size_t p = at + kMarkerRedText.size();
  for (const std::string_view part : kMarkerRestText) {
    p = svg.find(part, p);
    if (p == std::string_view::npos || p > close || p > at + 40) return std::string_view::npos;
    p += part.size();
  }
  return open;
}

}  // namespace

void SvgTextLayers::add(cairo_t* cr, const FontSet& fonts,
                        const std::vector<FinishedLabel>& labels) {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  cairo_clip_extents(cr, &x0, &y0, &x1, &y1);
  if (!(x1 > x0 && y1 > y0)) return;  // nothing of the labels can be seen
  cairo_matrix_t to_device;
  cairo_get_matrix(cr, &to_device);
  layers_.push_back(svgTextElements(labels, fonts, to_device, next_id_));
  // Inside the clip (the page included), where cairo does not leave it out.
  const double half = std::min({0.5, 0.25 * (x1 - x0), 0.25 * (y1 - y0)});
  const double cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1);
  cairo_save(cr);
  cairo_new_path(cr);
  cairo_rectangle(cr, cx - half, cy - half, 2 * half, 2 * half);
  cairo_set_source_rgb(cr, kMarkerRed, kMarkerGreen, kMarkerBlue);
  cairo_fill(cr);
  cairo_restore(cr);
}

void SvgTextLayers::splice(std::vector<std::uint8_t>& bytes) const {
  const std::string_view svg(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  std::string out;
  out.reserve(bytes.size() + 64 * layers_.size());
  std::size_t copied = 0, layer = 0;
  for (std::size_t at = svg.find(kMarkerRedText); at != std::string_view::npos;
       at = svg.find(kMarkerRedText, at + 1)) {
    const std::size_t open = markerElementStart(svg, at);
    if (open == std::string_view::npos || open < copied) continue;
    if (layer == layers_.size())
      throw std::runtime_error("vector: the SVG has more text markers than pictures with labels");
    const std::size_t close = svg.find("/>", at) + 2;
    out.append(svg.substr(copied, open - copied));
    out += layers_[layer++];
    copied = close;
    if (copied < svg.size() && svg[copied] == '\n') ++copied;  // the text ends with its own
  }
  if (layer != layers_.size()) {
    throw std::runtime_error("vector: cairo's SVG has " + std::to_string(layer) + " of the " +
                             std::to_string(layers_.size()) +
                             " text markers drawn; the labels cannot be placed in it");
  }
  out.append(svg.substr(copied));
  bytes.assign(out.begin(), out.end());
}

}  // namespace kinviz::render::vector_drawing
