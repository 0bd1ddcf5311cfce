#include "render/text/text_layout.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace kinviz::render {

void appendUtf8(std::string& out, char32_t c) {
  if (c < 0x80) {
    out += char(c);
  } else if (c < 0x800) {
    out += char(0xC0 | (c >> 6));
    out += char(0x80 | (c & 0x3F));
  } else if (c < 0x10000) {
    out += char(0xE0 | (c >> 12));
    out += char(0x80 | ((c >> 6) & 0x3F));
    out += char(0x80 | (c & 0x3F));
  } else {
    out += char(0xF0 | (c >> 18));
    out += char(0x80 | ((c >> 12) & 0x3F));
    out += char(0x80 | ((c >> 6) & 0x3F));
    out += char(0x80 | (c & 0x3F));
  }
}

std::u32string decodeUtf8(std::string_view text) {
  std::u32string out;
  out.reserve(text.size());
  std::size_t i = 0;
  const auto bad = [&](const char* what) {
    throw std::invalid_argument("text: malformed UTF-8 at byte " + std::to_string(i) + " of \"" +
                                std::string(text) + "\": " + what);
  };
  while (i < text.size()) {
    const auto c = static_cast<unsigned char>(text[i]);
    int extra = 0;
    char32_t cp = 0;
    if (c < 0x80) {
      cp = c;
    } else if ((c & 0xE0) == 0xC0) {
      extra = 1, cp = c & 0x1F;
    } else if ((c & 0xF0) == 0xE0) {
      extra = 2, cp = c & 0x0F;
    } else if ((c & 0xF8) == 0xF0) {
      extra = 3, cp = c & 0x07;
    } else {
      bad("unexpected byte (expected the start of a character)");
    }
    if (extra > 0 && i + extra >= text.size()) bad("sequence cut short");
    for (int k = 1; k <= extra; ++k) {
      const auto cc = static_cast<unsigned char>(text[i + k]);
      if ((cc & 0xC0) != 0x80) bad("expected a continuation byte");
      cp = (cp << 6) | (cc & 0x3F);
    }
    static constexpr char32_t kMin[4] = {0, 0x80, 0x800, 0x10000};
    if (cp < kMin[extra] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF))
      bad("overlong or invalid code point");
    out.push_back(cp);
    i += extra + 1;
  }
  return out;
}

bool isCombiningAbove(char32_t cp) {
  return cp >= 0x0300 && cp <= 0x0314;
}

bool isPrime(char32_t cp) {
  return cp >= 0x2032 && cp <= 0x2034;
}

TextLayout layoutText(const std::vector<TextSpan>& spans, float size_px, Align align,
                      const FontSet& fonts) {
  TextLayout out;
  const Font& regular = fonts.face(FontStyle::Regular);
  out.ascent = regular.ascent(size_px);
  out.descent = regular.descent(size_px);

  float pen = 0;
  bool have_ink = false;
  // The last base glyph (for kerning and combining marks) and the top of what is stacked on it.
  int prev = -1;
  float base_cx = 0, base_top = 0;
  for (const TextSpan& span : spans) {
    const FontStyle style = fontStyle(span.bold, span.italic, span.serif);
    const Font& font = fonts.face(style);
    float size = size_px, baseline = 0;
    if (span.script == Script::Subscript) size *= kScriptScale, baseline = 0.24f * size_px;
    if (span.script == Script::Superscript) size *= kScriptScale, baseline = -0.42f * size_px;
    if (span.script == Script::Subsubscript)
      size *= kScriptScale * kSubscriptScale2, baseline = (0.24f + kSubscriptDrop2) * size_px;
    int prev_in_span = -1;
    for (const char32_t cp : decodeUtf8(span.text)) {
      const int glyph = font.glyphIndex(cp);
      const bool prime = isPrime(cp);
      const float glyph_size = prime ? kPrimeScale * size : size;
      const GlyphMetrics m = font.metrics(glyph, glyph_size);
      const bool has_ink = m.x1 > m.x0;
      PlacedGlyph g{style, glyph, cp, pen, baseline, glyph_size};
      if (isCombiningAbove(cp) && prev >= 0) {
        // Centre the mark's ink over the previous glyph, just above what is already there.
        const float gap = 0.07f * size;
        g.x = base_cx - 0.5f * (m.x0 + m.x1);
        g.y = has_ink ? base_top - gap - m.y1 : baseline;
        if (has_ink) base_top = g.y + m.y0;
      } else {
        if (prev_in_span >= 0) pen += font.kerning(prev_in_span, glyph, size);
        g.x = pen;
        // A prime's top a little above where the font puts it (at the capitals' height), the
        // larger tick reaching further down.
        if (prime) g.y += font.metrics(glyph, size).y0 - m.y0 - kPrimeRaise * size;
        pen += m.advance;
        prev = prev_in_span = glyph;
        base_cx = has_ink ? g.x + 0.5f * (m.x0 + m.x1) : g.x + 0.5f * m.advance;
        base_top = has_ink ? g.y + m.y0 : g.y - 0.5f * size;
      }
      if (has_ink) {
        const float x0 = g.x + m.x0, x1 = g.x + m.x1, y0 = g.y + m.y0, y1 = g.y + m.y1;
        if (!have_ink) {
          out.ink_x0 = x0, out.ink_x1 = x1, out.ink_y0 = y0, out.ink_y1 = y1;
          have_ink = true;
        } else {
          out.ink_x0 = std::min(out.ink_x0, x0), out.ink_x1 = std::max(out.ink_x1, x1);
          out.ink_y0 = std::min(out.ink_y0, y0), out.ink_y1 = std::max(out.ink_y1, y1);
        }
        out.glyphs.push_back(g);
      }
    }
  }
  out.width = pen;
  const float shift = align == Align::Left ? 0.0f : align == Align::Center ? -0.5f * pen : -pen;
  if (shift != 0.0f) {
    for (PlacedGlyph& g : out.glyphs) g.x += shift;
    out.ink_x0 += shift;
    out.ink_x1 += shift;
  }
  return out;
}

}  // namespace kinviz::render
