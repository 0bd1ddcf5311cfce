#include "app/cli/print_size.hpp"

#include <cmath>
#include <utility>

#include "app/cli/args.hpp"
#include "app/cli/message_number.hpp"

namespace kinviz {

namespace {

constexpr double kVectorDpi = 96.0;  // pixels per inch of a vector figure's picture
constexpr double kPrintPngDpi = 300.0;
constexpr int kMaxPixels = 8192;

struct Unit {
  const char* name;
  double points;  // points per unit
};
constexpr Unit kUnits[] = {{"mm", 72.0 / 25.4}, {"cm", 72.0 / 2.54}, {"in", 72.0}, {"pt", 1.0}};

}  // namespace

std::optional<double> parseLength(const std::string& text, const std::string& option) {
  if (parseDecimal(text)) return std::nullopt;
  for (const Unit& u : kUnits) {
    const std::string unit = u.name;
    if (text.size() <= unit.size() || text.compare(text.size() - unit.size(), unit.size(), unit))
      continue;
    const auto v = parseDecimal(text.substr(0, text.size() - unit.size()));
    if (!v || !(*v > 0.0))
      throw UsageError("option --" + option + ": '" + text +
                       "' is not a length, expected a positive number and a unit such as 8.5cm");
    return *v * u.points;
  }
  throw UsageError("option --" + option + ": '" + text +
                   "' is not a length, expected a number and one of the units mm, cm, in, pt "
                   "(such as 8.5cm or 9pt)");
}

namespace {

// --size W x H in lengths (points), or nullopt for a size in pixels (or none).
std::optional<std::pair<double, double>> printedSize(const Args& args) {
  const auto size = args.get("size");
  if (!size) return std::nullopt;
  const auto x = size->find('x');
  if (x == std::string::npos) return std::nullopt;  // parseSize explains
  const auto w = parseLength(size->substr(0, x), "size");
  const auto h = parseLength(size->substr(x + 1), "size");
  if (!w && !h) return std::nullopt;
  if (!w || !h)
    throw UsageError("option --size: '" + *size +
                     "' mixes pixels and lengths, expected both with units (12cmx8cm) or both "
                     "in pixels (1600x1000)");
  return std::pair{*w, *h};
}

int pixels(double points, double dpi, const char* what) {
  const double px = std::round(points * dpi / 72.0);
  if (px < 1.0 || px > kMaxPixels)
    throw UsageError(std::string("option --") + what + ": " + messageNumber(points) + " pt at " +
                     messageNumber(dpi) + " dpi is " + messageNumber(px) +
                     " pixels, expected 1 .. 8192 (see docs/limits.md)");
  return int(px);
}

}  // namespace

PrintLayout printLayout(const Args& args, bool vector_format, int default_w, int default_h,
                        float label_px) {
  const auto scale = args.number("scale", 0.25, 16.0);
  const auto dpi = args.number("dpi", 1.0, 10000.0);
  const auto font = args.get("font-size");
  std::optional<double> width;
  if (const auto w = args.get("width")) {
    width = parseLength(*w, "width");
    if (!width)
      throw UsageError("option --width: '" + *w +
                       "' has no unit, expected a length such as 8.5cm (or --size WxH in pixels)");
    if (args.has("size")) throw UsageError("option --width: not with --size, expected one of them");
  }
  const auto printed = printedSize(args);
  const bool physical = printed || width || font || dpi || (vector_format && !args.has("size"));
  PrintLayout out;
  if (!physical) {
    auto [w, h] = args.get("size") ? parseSize(*args.get("size"), "size")
                                   : std::pair<int, int>{default_w, default_h};
    out.scale = float(scale.value_or(1.0));
    out.width = int(std::lround(w * out.scale));
    out.height = int(std::lround(h * out.scale));
    if (out.width > kMaxPixels || out.height > kMaxPixels)
      throw UsageError("--size times --scale gives " + std::to_string(out.width) + "x" +
                       std::to_string(out.height) + ", larger than 8192x8192");
    return out;
  }
  if (scale)
    throw UsageError(
        "option --scale: not with a printed size (--dpi, --font-size, --width or "
        "--size in lengths), expected --font-size for the text");
  double font_pt = kDefaultFontPt;
  if (font) {
    const auto f = parseLength(*font, "font-size");
    if (!f || *f < 4.0 || *f > 72.0)
      throw UsageError("option --font-size: '" + *font +
                       "' is not a text size, expected a length from 4pt to 72pt such as 9pt");
    font_pt = *f;
  }
  out.printed = true;
  out.dpi = dpi.value_or(vector_format ? kVectorDpi : kPrintPngDpi);
  double w_pt = kDefaultPrintWidthPt, h_pt = kDefaultPrintHeightPt;
  if (printed) {
    std::tie(w_pt, h_pt) = *printed;
  } else if (width) {
    w_pt = *width;
    h_pt = *width * kDefaultPrintHeightPt / kDefaultPrintWidthPt;
  } else if (args.has("size")) {
    // A size in pixels at --dpi: printed at pixels / dpi inches.
    const auto [w, h] = parseSize(*args.get("size"), "size");
    w_pt = w * 72.0 / out.dpi;
    h_pt = h * 72.0 / out.dpi;
  }
  // A vector figure's picture is laid out at 96 pixels per inch and written at --dpi's page
  // size; its pixels are then out.dpi / 96 of a printed pixel, so the page keeps w_pt x h_pt.
  const double layout_dpi = vector_format ? kVectorDpi : out.dpi;
  const char* what = width ? "width" : "size";
  out.width = pixels(w_pt, layout_dpi, what);
  out.height = pixels(h_pt, layout_dpi, what);
  out.scale = float(font_pt * layout_dpi / 72.0 / label_px);
  if (vector_format) out.dpi = kVectorDpi;
  return out;
}

}  // namespace kinviz
