#pragma once
// The printed size of a figure: --size with lengths (12cmx8cm), --width, --font-size and --dpi
// give a figure whose page, text and lines are in points at the size it is printed at; a size
// in pixels without them keeps a picture for the screen.

#include <optional>
#include <string>

namespace kinviz {

class Args;

/// A length with its unit ("8.5cm", "60mm", "3.2in", "9pt") in points (1 in = 72 pt); nullopt
/// for a plain number (pixels). Throws UsageError naming the option for anything else.
std::optional<double> parseLength(const std::string& text, const std::string& option);

/// How a figure's picture maps to paper.
struct PrintLayout {
  int width = 0;         ///< picture width in pixels (already scaled)
  int height = 0;        ///< picture height in pixels
  float scale = 1.0f;    ///< text and line scale of the picture
  double dpi = 0.0;      ///< pixels per inch; 0: a screen picture (no pHYs; vectors at 96)
  bool printed = false;  ///< sized in points: page, text and lines at the printed size
};

/// The default printed size of a figure without --size or --width: 16 cm x 10 cm, the width of
/// a page's text block or of a slide, with 9 pt labels.
inline constexpr double kDefaultPrintWidthPt = 16.0 / 2.54 * 72.0;
inline constexpr double kDefaultPrintHeightPt = 10.0 / 2.54 * 72.0;
inline constexpr double kDefaultFontPt = 9.0;

/// Reads --size, --width, --font-size, --dpi and --scale for a figure. A figure is printed
/// when --size is in lengths, or --width, --font-size or --dpi is given, or (vector) it has no
/// --size at all; its labels are then --font-size (default 9 pt) at the printed size and a PNG
/// is at --dpi (default 300). Otherwise --size is in pixels (default_w x default_h) times
/// --scale, as on a screen. label_px is the label height in pixels at scale 1.
PrintLayout printLayout(const Args& args, bool vector_format, int default_w, int default_h,
                        float label_px);

}  // namespace kinviz
