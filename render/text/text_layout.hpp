#pragma once
// Text layout for labels: UTF-8 spans (sub/superscript, bold, italic) -> glyphs placed in
// pixels, with combining marks (dot U+0307, diaeresis U+0308, ...) centred over the previous
// glyph. No GL.

#include <string>
#include <string_view>
#include <vector>

#include "render/draw_list/draw_list.hpp"
#include "render/text/font.hpp"

namespace kinviz::render {

/// One glyph placed at a pen position (baseline, y down) relative to the layout origin.
struct PlacedGlyph {
  FontStyle style = FontStyle::Regular;
  int glyph = 0;
  char32_t codepoint = 0;
  float x = 0, y = 0;
  float size_px = 0;
};

/// A laid-out line. The origin is on the baseline at the left end (Align::Left), the middle
/// (Center) or the right end (Right) of the advance width.
struct TextLayout {
  std::vector<PlacedGlyph> glyphs;
  float width = 0;    ///< advance width of the line in pixels
  float ascent = 0;   ///< line box above the baseline (positive, normal-size font)
  float descent = 0;  ///< line box below the baseline (positive)
  float ink_x0 = 0, ink_y0 = 0, ink_x1 = 0, ink_y1 = 0;  ///< union of the glyph ink boxes
};

/// Size factor of sub- and superscripts relative to the normal text.
inline constexpr float kScriptScale = 0.7f;
/// Size factor of a subscript's subscript relative to the subscript, and how far below the
/// subscript's baseline it sits (a fraction of the normal size).
inline constexpr float kSubscriptScale2 = 0.8f;
inline constexpr float kSubscriptDrop2 = 0.13f;

/// Primes (U+2032..U+2034: B′, B″) as a textbook sets them: DejaVu's are short ticks at the
/// capitals' height, so they are drawn kPrimeScale times larger, growing downwards, with their
/// top kPrimeRaise (a fraction of the size) above the font's.
inline constexpr float kPrimeScale = 1.5f;
inline constexpr float kPrimeRaise = 0.04f;

/// Decodes UTF-8; throws std::invalid_argument naming the byte offset of a malformed sequence.
std::u32string decodeUtf8(std::string_view text);
/// Appends code point c to out as UTF-8 (c at most U+10FFFF).
void appendUtf8(std::string& out, char32_t c);
/// True for the combining marks drawn above the previous glyph (U+0300..U+0314).
bool isCombiningAbove(char32_t codepoint);
/// True for the prime, double and triple prime (U+2032..U+2034), set a little raised.
bool isPrime(char32_t codepoint);
/// Lays out the spans at size_px (already multiplied by the draw list's scale).
TextLayout layoutText(const std::vector<TextSpan>& spans, float size_px, Align align,
                      const FontSet& fonts);

}  // namespace kinviz::render
