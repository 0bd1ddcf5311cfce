#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "render/backends/vector/vector_backend.hpp"
#include "render/compose/composition.hpp"
#include "render/finish/picture.hpp"
#include "render/text/label_markup.hpp"

namespace kinviz::render {
namespace {

Text label(std::vector<TextSpan> spans, Eigen::Vector2f at) {
  Text t;
  t.spans = std::move(spans);
  t.anchor = {at.x(), at.y(), 0};
  t.screen_space = true;
  return t;
}

// A finished 320x200 picture of the texts, nothing else.
DrawList finishedTexts(std::vector<Text> texts) {
  DrawList list;
  list.width = 320;
  list.height = 200;
  list.texts = std::move(texts);
  finishPicture(list);
  return list;
}

std::string svg(const DrawList& list, SvgText text = SvgText::Text) {
  VectorOptions options{VectorFormat::Svg, 96};
  options.svg_text = text;
  const std::vector<std::uint8_t> bytes = renderVector(list, options);
  return {bytes.begin(), bytes.end()};
}

// The character data of `xml` (its tags left out), as a browser's search reads it.
std::string textContent(const std::string& xml) {
  std::string out;
  bool in_tag = false;
  for (const char c : xml) {
    if (c == '<') in_tag = true;
    if (!in_tag) out += c;
    if (c == '>') in_tag = false;
  }
  return out;
}

// The <text> elements of the SVG of `list`, one after the other.
std::string elements(const DrawList& list) {
  const std::string doc = svg(list);
  std::string out;
  for (std::size_t at = doc.find("<text"); at != std::string::npos; at = doc.find("<text", at)) {
    const std::size_t end = doc.find("</text>", at) + 7;
    out += doc.substr(at, end - at);
    at = end;
  }
  return out;
}

// The text of each <text> element of the SVG of `list`, each followed by '|'.
std::string texts(const DrawList& list) {
  std::string out;
  const std::string all = elements(list);
  for (std::size_t at = 0; (at = all.find("<text", at)) != std::string::npos;) {
    const std::size_t end = all.find("</text>", at) + 7;
    out += textContent(all.substr(at, end - at)) + "|";
    at = end;
  }
  return out;
}

std::string number3(float v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", double(v));
  std::string s = buf;
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  return s;
}

TEST(SvgText, ASymbolIsTextWithItsSubscriptInASmallerTspanAtTheGlyphsPenPositions) {
  const DrawList list = finishedTexts({label(mathSymbol("v", "Q", true), {100, 100})});
  ASSERT_EQ(list.finished.labels.size(), 1u);
  const FinishedLabel& l = list.finished.labels[0];
  ASSERT_EQ(l.glyphs.size(), 2u);
  const std::string doc = svg(list);
  EXPECT_EQ(doc.find("xlink:href=\"#glyph"), std::string::npos) << "glyph outlines in text mode";
  const std::size_t text = doc.find("<text");
  ASSERT_NE(text, std::string::npos) << doc;
  const std::string element = doc.substr(text, doc.find("</text>", text) + 7 - text);
  EXPECT_EQ(textContent(element), "vQ");
  // v in bold italic DejaVu Serif, Q in italic serif at the subscript's size, each at its pen
  // position (pixels: the layer's transform takes them to points).
  const float v_em = defaultFonts().face(l.glyphs[0].style).emSize(l.glyphs[0].size_px);
  const float q_em = defaultFonts().face(l.glyphs[1].style).emSize(l.glyphs[1].size_px);
  EXPECT_LT(q_em, v_em);
  EXPECT_NE(element.find("<tspan font-family=\"'DejaVu Serif', serif\" font-style=\"italic\" "
                         "font-weight=\"bold\" font-size=\"" +
                         number3(v_em) + "\"><tspan x=\"" + number3(l.glyphs[0].x) + "\" y=\"" +
                         number3(l.glyphs[0].y) + "\">v</tspan></tspan>"),
            std::string::npos)
      << element;
  EXPECT_NE(element.find("<tspan font-family=\"'DejaVu Serif', serif\" font-style=\"italic\" "
                         "font-size=\"" +
                         number3(q_em) + "\"><tspan x=\"" + number3(l.glyphs[1].x) + "\" y=\"" +
                         number3(l.glyphs[1].y) + "\">Q</tspan></tspan>"),
            std::string::npos)
      << element;
  EXPECT_NE(doc.find("transform=\"matrix(0.75,0,0,0.75,0,0)\""), std::string::npos)
      << "pixels are not 0.75 pt at 96 dpi";
  // The halo: a clone of the text under it, filled and stroked (twice its width) in its colour
  // at its opacity; the text takes its colour from the group around it.
  EXPECT_NE(doc.find("<use xlink:href=\"#kinviz-label-1\" aria-hidden=\"true\" fill=\"#ffffff\" "
                     "stroke=\"#ffffff\" stroke-width=\"" +
                     number3(2 * l.halo_px) +
                     "\" stroke-linejoin=\"round\" opacity=\"0.85\"/>\n<g fill=\"#000000\"><text "
                     "id=\"kinviz-label-1\" xml:space=\"preserve\"><tspan"),
            std::string::npos)
      << doc.substr(text - 300, 600);
  EXPECT_EQ(doc.find("stroke", text), std::string::npos) << "the text itself is stroked";
  // The marker cairo drew in the labels' place is gone.
  EXPECT_EQ(doc.find("11.71875%"), std::string::npos);
}

TEST(SvgText, OutlinesAreCairosGlyphsAndNoText) {
  const DrawList list = finishedTexts({label(mathSymbol("v", "Q", true), {100, 100})});
  const std::string doc = svg(list, SvgText::Outlines);
  EXPECT_NE(doc.find("xlink:href=\"#glyph"), std::string::npos);
  EXPECT_EQ(doc.find("<text"), std::string::npos);
  EXPECT_EQ(doc.find("11.71875%"), std::string::npos);
  // A PDF is the same either way (cairo's text with embedded fonts).
  VectorOptions pdf{VectorFormat::Pdf, 96};
  const std::vector<std::uint8_t> a = renderVector(list, pdf);
  pdf.svg_text = SvgText::Outlines;
  EXPECT_EQ(a, renderVector(list, pdf));
}

TEST(SvgText, SpacesTheLayoutDoesNotDrawAreInTheText) {
  const DrawList list = finishedTexts(
      {label(legendText("position vector r"), {10, 40}), label(quantityText("0.75", "m"), {10, 90}),
       label({{"a  b", Script::Normal, false, false, false}}, {10, 140})});
  EXPECT_EQ(texts(list), "position vector r|0.75\u2009m|a  b|") << elements(list);
  // No space between letters set close (kerning) nor into a subscript.
  const DrawList tight = finishedTexts({label({{"AVATAR", Script::Normal}}, {10, 40}),
                                        label(mathSymbol("\u03c9", "IB", true), {10, 90})});
  EXPECT_EQ(texts(tight), "AVATAR|\u03c9IB|") << elements(tight);
}

TEST(SvgText, MarkupCharactersAreEscapedAndACombiningDotIsWhereTheLayoutPutIt) {
  const DrawList list = finishedTexts(
      {label({{"a<b & c>d", Script::Normal}}, {10, 40}), label(parseLabel("phidot"), {10, 100})});
  const std::string text = elements(list);
  EXPECT_EQ(texts(list), "a&lt;b &amp; c&gt;d|\u03c6&#x2060;\u0307|") << text;
  // The dot at its own pen position, after a word joiner, so that a viewer does not shape it
  // onto the letter (where DejaVu's anchors would hide θ's dot in its top).
  ASSERT_EQ(list.finished.labels.size(), 2u);
  const FinishedLabel& phidot = list.finished.labels[1];
  ASSERT_EQ(phidot.glyphs.size(), 2u);
  EXPECT_NE(text.find("\">\u03c6</tspan><tspan x=\"" + number3(phidot.glyphs[1].x) + "\" y=\"" +
                      number3(phidot.glyphs[1].y) + "\">&#x2060;\u0307</tspan>"),
            std::string::npos)
      << text;
}

TEST(SvgText, TranslucentTextIsTranslucentOverItsHalo) {
  Text faded = label(mathSymbol("v", "Q", true), {100, 100});
  faded.color = {0.2f, 0.3f, 0.4f, 0.5f};
  Text plain = label(mathSymbol("v", "P", true), {100, 150});
  plain.halo = false;
  const std::string text = elements(finishedTexts({faded, plain}));
  const std::string doc = svg(finishedTexts({faded, plain}));
  EXPECT_NE(doc.find("opacity=\"0.85\"/>\n<g fill=\"#334d66\" fill-opacity=\"0.5\"><text "
                     "id=\"kinviz-label-1\""),
            std::string::npos)
      << text;
  // Without a halo: no clone, the colour on the text.
  EXPECT_EQ(doc.find("kinviz-label-2"), std::string::npos) << text;
  EXPECT_NE(text.find("<text xml:space=\"preserve\" fill=\"#000000\"><tspan"), std::string::npos)
      << text;
}

TEST(SvgText, LabelsKeepTheirPlaceInThePaintOrderOfAComposition) {
  // A panel with a label, the overlay's arrow over it, the overlay's caption over that.
  Composition c;
  c.width = 300;
  c.height = 120;
  CompositionPanel p;
  p.rect = {10, 10, 100, 80};
  p.list.width = 100;
  p.list.height = 80;
  p.list.texts.push_back(label({{"panel", Script::Normal}}, {10, 40}));
  c.panels.push_back(p);
  c.overlay = overlayList(c.width, c.height, 1.0f);
  CompositionOverlay o(c.overlay);
  o.arrow({15, 45}, {185, 50}, {0, 0.6f, 0, 1}, 6.0f, 14.0f);
  o.text("caption", {150, 112}, 14, Align::Center, {0, 0, 0, 1});
  finishComposition(c);
  const std::vector<std::uint8_t> bytes = renderVector(c, {VectorFormat::Svg, 96});
  const std::string doc(bytes.begin(), bytes.end());
  const std::size_t panel = doc.find(">l</tspan>");  // "panel"'s l
  const std::size_t arrow = doc.find("fill:rgb(0%,60");
  const std::size_t caption = doc.find(">c</tspan>");
  ASSERT_NE(panel, std::string::npos) << doc;
  ASSERT_NE(arrow, std::string::npos) << doc;
  ASSERT_NE(caption, std::string::npos) << doc;
  EXPECT_LT(panel, arrow);
  EXPECT_LT(arrow, caption);
  // The panel's text is inside its clip and moved to its rectangle (7.5 pt = 10 px).
  EXPECT_LT(doc.rfind("clip-path", panel), panel);
  EXPECT_NE(doc.find("transform=\"matrix(0.75,0,0,0.75,7.5,7.5)\""), std::string::npos) << doc;
}

TEST(SvgText, ACropMovesTheTextWithThePicture) {
  const DrawList list = finishedTexts({label(mathSymbol("v", "Q", true), {100, 100})});
  VectorOptions options{VectorFormat::Svg, 96};
  options.crop = CropRect{40, 20, 200, 160};
  const std::vector<std::uint8_t> bytes = renderVector(list, options);
  const std::string doc(bytes.begin(), bytes.end());
  EXPECT_NE(doc.find("transform=\"matrix(0.75,0,0,0.75,-30,-15)\""), std::string::npos) << doc;
  EXPECT_NE(doc.find(">v</tspan>"), std::string::npos);
  // A crop that shows nothing of the picture has no labels and no marker left.
  options.crop = CropRect{400, 300, 50, 50};
  const std::vector<std::uint8_t> beyond = renderVector(list, options);
  const std::string empty(beyond.begin(), beyond.end());
  EXPECT_EQ(empty.find("<text"), std::string::npos);
  EXPECT_EQ(empty.find("11.71875%"), std::string::npos);
}

}  // namespace
}  // namespace kinviz::render
