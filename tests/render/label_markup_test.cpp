#include "render/label_markup.hpp"

#include <gtest/gtest.h>

#include <string>

#include "render/font.hpp"
#include "render/text_layout.hpp"

namespace kinviz::render {
namespace {

const FontSet& fonts() {
  static const FontSet set;
  return set;
}

// The spans as "text|script|bold|italic|serif" lines, for readable comparisons.
std::string describe(const std::vector<TextSpan>& spans) {
  std::string out;
  for (const TextSpan& s : spans) {
    out += s.text + "|" +
           (s.script == Script::Subscript     ? "sub"
            : s.script == Script::Superscript ? "sup"
                                              : "n") +
           "|" + (s.bold ? "b" : "-") + (s.italic ? "i" : "-") + (s.serif ? "s" : "-") + "\n";
  }
  return out;
}

TEST(LabelMarkup, VariablesAndFrameNamesAreItalicSerifDigitsUpright) {
  // The frame I, the letter l and the digit 1 are three different glyph styles or shapes.
  EXPECT_EQ(describe(parseLabel("I")), "I|n|-is\n");
  EXPECT_EQ(describe(parseLabel("F_1")), "F|n|-is\n1|sub|--s\n");
  EXPECT_EQ(describe(parseLabel("l1")), "l|n|-is\n1|n|--s\n");
  // Subscripts name frames and points: italic letter by letter.
  EXPECT_EQ(describe(parseLabel("_I r_OP")), "I|sub|-is\nr|n|bis\nOP|sub|-is\n");
  EXPECT_EQ(describe(parseLabel("omega_IB")), "\u03c9|n|bis\nIB|sub|-is\n");
  EXPECT_EQ(describe(parseLabel("Q'")), "Q|n|-is\n'|n|--s\n");
}

TEST(LabelMarkup, WordsOperatorsAndCapitalGreekAreUpright) {
  EXPECT_EQ(describe(parseLabel("ICR")), "ICR|n|--s\n");
  EXPECT_EQ(describe(parseLabel("v_max")), "v|n|bis\nmax|sub|--s\n");
  EXPECT_EQ(describe(parseLabel("a times b")), "a|n|bis\n \u00d7 |n|--s\nb|n|-is\n");
  EXPECT_EQ(describe(parseLabel("Delta phi")), "\u0394 |n|--s\n\u03c6|n|-is\n");
  EXPECT_EQ(describe(parseLabel("x^2")), "x|n|-is\n2|sup|--s\n");
  // A Greek letter typed in Unicode is a variable too; dots stay on their letter.
  EXPECT_EQ(describe(parseLabel("\u03b8_1")), "\u03b8|n|-is\n1|sub|--s\n");
  EXPECT_EQ(describe(parseLabel("phidot")), "\u03c6\u0307|n|-is\n");
  EXPECT_EQ(describe(parseLabel("v_{Q/P}")), "v|n|bis\nQ|sub|-is\n/|sub|--s\nP|sub|-is\n");
}

TEST(LabelMarkup, MathSymbolFlattensTheSubscriptKeepingItalics) {
  EXPECT_EQ(describe(mathSymbol("v", "F_A", true)), "v|n|bis\nFA|sub|-is\n");
  EXPECT_EQ(describe(mathSymbol("\u03c9", "I2", true)), "\u03c9|n|bis\nI|sub|-is\n2|sub|--s\n");
  EXPECT_EQ(describe(mathSymbol("ICR", "", false)), "ICR|n|--s\n");
  EXPECT_EQ(describe(mathSymbol("I", "12", false)), "I|n|-is\n12|sub|--s\n");
}

TEST(LabelMarkup, QuantitiesSetNumberAndUnitUpright) {
  // ISO 80000: "0.5 m" is upright, number and unit; parseLabel would make the lone m a variable.
  EXPECT_EQ(describe(quantityText("0.50", "m")), "0.50 m|n|--s\n");
  EXPECT_EQ(describe(parseLabel("0.50 m")), "0.50 |n|--s\nm|n|-is\n");
  EXPECT_EQ(describe(quantityText("2.5", "m/s^2")), "2.5 m/s|n|--s\n2|sup|--s\n");
  EXPECT_EQ(describe(quantityText("1.2", "N*m")), "1.2 N\u00b7m|n|--s\n");
  EXPECT_EQ(describe(quantityText("30", "deg")), "30\u00b0|n|--s\n");
  EXPECT_EQ(describe(quantityText("4", "")), "4|n|--s\n");
}

TEST(LabelMarkup, LegendWordsAreSansItsSymbolsSerif) {
  EXPECT_EQ(describe(legendText("velocity")), "velocity|n|---\n");
  EXPECT_EQ(describe(legendText("\u03c9 \u00d7 r (relative part)")),
            "\u03c9|n|bis\n \u00d7 |n|---\nr|n|bis\n (relative part)|n|---\n");
}

TEST(LabelMarkup, SerifSpansAreLaidOutInDejaVuSerif) {
  const TextLayout t = layoutText(parseLabel("F_1"), 20, Align::Left, fonts());
  ASSERT_EQ(t.glyphs.size(), 2u);
  EXPECT_EQ(t.glyphs[0].style, FontStyle::SerifItalic);
  EXPECT_EQ(t.glyphs[1].style, FontStyle::SerifRegular);
  EXPECT_NE(fonts().face(FontStyle::SerifItalic).path().find("DejaVuSerif-Italic"),
            std::string::npos);
  // Every Greek letter the markup knows has a glyph in the serif faces.
  for (const FontStyle style : {FontStyle::SerifItalic, FontStyle::SerifBoldItalic}) {
    for (const char32_t cp : {U'\u03C6', U'\u03C9', U'\u03B1', U'\u03B8', U'\u03C8', U'\u0394'})
      EXPECT_NE(fonts().face(style).glyphIndex(cp), 0) << std::hex << unsigned(cp);
  }
}

}  // namespace
}  // namespace kinviz::render
