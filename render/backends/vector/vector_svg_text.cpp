// The labels of an SVG as <text> elements: what a viewer draws as text, an editor edits and a
// browser's search finds, laid out as kinviz laid it out. Every glyph is a <tspan> at the pen
// position of the finished picture (FinishedLabel), so neither the viewer's advances nor its
// kerning move anything (librsvg reads only the first value of an x list, so one x per glyph
// is the form every viewer places alike). A combining mark (the dot of θ̇) is a glyph of its own
// too, where the layout centred it over its letter: shaped onto the letter by the viewer, it
// would sit where the font's anchors say (DejaVu puts θ's dot into its top), and Chromium would
// not move it. A word joiner (U+2060, invisible, no width) before it ends the letter's
// character, so that the mark is placed as positioned, and keeps librsvg from drawing the
// dotted circle of a mark on nothing. The spaces the layout does not draw (they have no ink) are
// put back into the text where the pen jumps by their width, so "position vector" reads as
// two words.

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "render/backends/vector/vector_drawing.hpp"
#include "render/text/text_layout.hpp"

namespace kinviz::render::vector_drawing {
namespace {

// A number with at most `decimals` decimals, without trailing zeros ("12.5", "3", "-0.25").
std::string number(double v, int decimals = 3) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  std::string s = buf;
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  return s == "-0" ? "0" : s;
}

// "#rrggbb" of a colour's components (its alpha apart: an opacity attribute).
std::string hexColour(const Color& c) {
  const auto byte = [](float v) {
    return int(std::lround(std::fmin(std::fmax(double(v), 0.0), 1.0) * 255.0));
  };
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", byte(c.r), byte(c.g), byte(c.b));
  return buf;
}

// A code point as XML character data: UTF-8, markup characters escaped, the characters XML 1.0
// cannot hold (controls, U+FFFE, U+FFFF) as U+FFFD.
void appendXmlChar(std::string& out, char32_t c) {
  if (c == '<') return void(out += "&lt;");
  if (c == '>') return void(out += "&gt;");
  if (c == '&') return void(out += "&amp;");
  if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0xFFFE || c == 0xFFFF ||
      c > 0x10FFFF)
    c = 0xFFFD;
  appendUtf8(out, c);
}

// The font attributes of a run: family, style and weight of its DejaVu face, its em size.
std::string fontAttributes(FontStyle style, float size_px, const FontSet& fonts) {
  const bool bold = style == FontStyle::Bold || style == FontStyle::BoldItalic ||
                    style == FontStyle::SerifBold || style == FontStyle::SerifBoldItalic;
  const bool italic = style == FontStyle::Italic || style == FontStyle::BoldItalic ||
                      style == FontStyle::SerifItalic || style == FontStyle::SerifBoldItalic;
  std::string a = isSerif(style) ? " font-family=\"'DejaVu Serif', serif\""
                                 : " font-family=\"'DejaVu Sans', sans-serif\"";
  if (italic) a += " font-style=\"italic\"";
  if (bold) a += " font-weight=\"bold\"";
  a += " font-size=\"" + number(fonts.face(style).emSize(size_px)) + "\"";
  return a;
}

// The spaces between the glyph `prev` and the next base glyph at `next_x`: where the pen has
// moved on from prev's advance by about a thin space's width (a number and its unit), a thin
// space, by more, as many spaces as fit best; the kerning of two letters is far less than
// either.
std::string spacesBetween(const FinishedGlyph& prev, float next_x, const FontSet& fonts) {
  const Font& font = fonts.face(prev.style);
  const float gap = next_x - (prev.x + font.metrics(prev.glyph, prev.size_px).advance);
  const float space = font.metrics(font.glyphIndex(U' '), prev.size_px).advance;
  const float thin = font.metrics(font.glyphIndex(U'\u2009'), prev.size_px).advance;
  if (gap > 0.5f * (thin + space))
    return std::string(std::size_t(std::max(1L, std::lround(gap / space))), ' ');
  if (gap > 0.5f * thin) return "\u2009";
  return {};
}

// The glyphs of a label as runs of one face and size, each glyph a tspan at its pen position.
std::string labelContent(const FinishedLabel& label, const FontSet& fonts) {
  std::string out;
  const FinishedGlyph* prev = nullptr;       // the glyph before
  const FinishedGlyph* prev_base = nullptr;  // the last glyph that is not a combining mark
  for (const FinishedGlyph& g : label.glyphs) {
    const bool mark = isCombiningAbove(g.codepoint);
    if (prev) {
      if (prev_base && !mark) out += spacesBetween(*prev_base, g.x, fonts);
      out += "</tspan>";
    }
    if (!prev || prev->style != g.style || prev->size_px != g.size_px) {
      if (prev) out += "</tspan>";
      out += "<tspan" + fontAttributes(g.style, g.size_px, fonts) + ">";
    }
    out += "<tspan x=\"" + number(g.x) + "\" y=\"" + number(g.y) + "\">";
    if (mark) out += "&#x2060;";
    appendXmlChar(out, g.codepoint);
    prev = &g;
    if (!mark) prev_base = &g;
  }
  if (prev) out += "</tspan></tspan>";
  return out;
}

std::string opacity(const char* attribute, float alpha) {
  return alpha >= 1.0f ? std::string()
                       : std::string(" ") + attribute + "=\"" + number(double(alpha)) + "\"";
}

}  // namespace

// One <text> per label, its halo drawn as drawLabel draws it, under all of its glyphs: a clone
// of the text (<use>) filled and stroked in the halo's colour, the stroke twice the halo's width
// with round joins, at the halo's opacity as one layer (as cairo paints it), then the text. The
// halo is no stroke of the text itself (paint-order): viewers paint each positioned glyph's
// stroke and fill in turn, so the halo of each letter would cut into the one before. The text
// takes its colour from a group around it, so that the clone takes the halo's. Editing or
// moving the text in an editor changes its halo with it (Chromium's search finds the clone's
// text too, at the same place).
std::string svgTextElements(const std::vector<FinishedLabel>& labels, const FontSet& fonts,
                            const cairo_matrix_t& m, int& next_id) {
  std::string out = "<g transform=\"matrix(" + number(m.xx, 6) + "," + number(m.yx, 6) + "," +
                    number(m.xy, 6) + "," + number(m.yy, 6) + "," + number(m.x0, 6) + "," +
                    number(m.y0, 6) +
                    ")\" text-rendering=\"geometricPrecision\" "
                    "style=\"font-variant-ligatures:none\">\n";
  for (const FinishedLabel& label : labels) {
    if (label.glyphs.empty()) continue;
    const std::string content = labelContent(label, fonts);
    const std::string fill =
        " fill=\"" + hexColour(label.color) + "\"" + opacity("fill-opacity", label.color.a);
    if (!(label.halo_px > 0.0f && label.halo_color.a > 0.0f)) {
      out += "<text xml:space=\"preserve\"" + fill + ">" + content + "</text>\n";
      continue;
    }
    const std::string id = "kinviz-label-" + std::to_string(next_id++);
    const std::string halo = hexColour(label.halo_color);
    out += "<use xlink:href=\"#" + id + "\" aria-hidden=\"true\" fill=\"" + halo + "\" stroke=\"" +
           halo + "\" stroke-width=\"" + number(2.0 * double(label.halo_px)) +
           "\" stroke-linejoin=\"round\"" + opacity("opacity", label.halo_color.a) + "/>\n";
    out += "<g" + fill + "><text id=\"" + id + "\" xml:space=\"preserve\">" + content +
           "</text></g>\n";
  }
  out += "</g>\n";
  return out;
}

}  // namespace kinviz::render::vector_drawing
