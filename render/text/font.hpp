#pragma once
// TrueType fonts through stb_truetype: glyph lookup, metrics in pixels and signed distance
// field bitmaps. No GL. The DejaVu Sans and DejaVu Serif families (Debian's fonts-dejavu-core
// and fonts-dejavu-extra) are located at run time.

#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace kinviz::render {

/// The faces labels use: DejaVu Sans in four styles (words, the legend) and DejaVu Serif in
/// four (mathematical symbols: italic variables, upright digits, as a textbook sets them).
enum class FontStyle {
  Regular,
  Bold,
  Italic,
  BoldItalic,
  SerifRegular,
  SerifBold,
  SerifItalic,
  SerifBoldItalic
};

/// How many FontStyle values there are (the faces of a FontSet).
inline constexpr int kFontStyleCount = 8;

/// Font style from bold / italic / serif flags.
FontStyle fontStyle(bool bold, bool italic, bool serif = false);

/// True for the DejaVu Serif faces.
bool isSerif(FontStyle style);

/// Glyph metrics at one pixel size, y down from the baseline (so y0 < 0 is above it).
struct GlyphMetrics {
  float advance = 0;  ///< pen advance in pixels
  float x0 = 0, y0 = 0, x1 = 0,
        y1 = 0;  ///< ink box relative to the pen position; empty if x0 >= x1
};

/// A single-channel signed distance field of one glyph: value 128 on the outline, larger
/// inside, falling by sdf_per_pixel per pixel; (x_offset, y_offset) places its top-left corner
/// relative to the pen position (y down).
struct GlyphSdf {
  int width = 0, height = 0;
  int x_offset = 0, y_offset = 0;
  float sdf_per_pixel = 0;
  std::vector<std::uint8_t> values;  ///< width * height, rows top-down
};

/// One TrueType face loaded from a file.
class Font {
 public:
  /// Loads the font file; throws std::runtime_error naming the file when it cannot be read or
  /// parsed.
  explicit Font(const std::string& path);
  ~Font();
  Font(const Font&) = delete;
  Font& operator=(const Font&) = delete;

  /// Glyph index of a Unicode code point (0 = missing glyph).
  int glyphIndex(char32_t codepoint) const;
  /// Metrics of a glyph at a pixel size (size = ascent - descent, the line height).
  GlyphMetrics metrics(int glyph, float size_px) const;
  /// Kerning adjustment in pixels between two consecutive glyphs.
  float kerning(int left, int right, float size_px) const;
  /// Ascent above the baseline in pixels (positive).
  float ascent(float size_px) const;
  /// Descent below the baseline in pixels (positive).
  float descent(float size_px) const;
  /// The em size in pixels of this face at a pixel size (what other font engines call the
  /// font size: size_px is ascent + descent, the em is the face's design square).
  float emSize(float size_px) const;
  /// SDF bitmap of a glyph at a pixel size with `padding` pixels of distance range outside.
  GlyphSdf sdf(int glyph, float size_px, int padding) const;
  /// The file this face was loaded from.
  const std::string& path() const { return path_; }

 private:
  struct Impl;
  std::string path_;
  std::unique_ptr<Impl> impl_;
};

/// Full path of a font file found in the usual font directories ($KINVIZ_FONT_DIR first);
/// throws std::runtime_error listing the places searched and the package to install.
std::string findFontFile(const std::string& file_name);

/// DejaVu Sans and DejaVu Serif in their four styles each, each face loaded on its first use.
class FontSet {
 public:
  /// Locates DejaVuSans{,-Bold,-Oblique,-BoldOblique}.ttf and
  /// DejaVuSerif{,-Bold,-Italic,-BoldItalic}.ttf; throws when one is missing. A face is read
  /// and parsed when it is first asked for (a figure uses two or three of the eight).
  FontSet();
  /// The face of a style (loaded now if it is not yet; safe from several threads at once).
  const Font& face(FontStyle style) const;

 private:
  std::string paths_[kFontStyleCount];
  mutable std::once_flag loaded_[kFontStyleCount];
  mutable std::unique_ptr<Font> faces_[kFontStyleCount];
};

}  // namespace kinviz::render
