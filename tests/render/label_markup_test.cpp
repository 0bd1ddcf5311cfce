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

TEST(LabelMarkup, ApostrophesAfterALetterArePrimesInItsStyle) {
  // B' and B'' of the Euler sequence: the prime U+2032 and double prime U+2033, not the
  // apostrophe, italic like the letter they mark.
  EXPECT_EQ(describe(parseLabel("Q'")), "Q\u2032|n|-is\n");
  EXPECT_EQ(describe(parseLabel("B''")), "B\u2033|n|-is\n");
  EXPECT_EQ(describe(parseLabel("B'''")), "B\u2034|n|-is\n");
  EXPECT_EQ(describe(parseLabel("B''''")), "B\u2034\u2032|n|-is\n");
  EXPECT_EQ(describe(parseLabel("r'")), "r\u2032|n|bis\n");
  EXPECT_EQ(describe(parseLabel("phi'")), "\u03c6\u2032|n|-is\n");
  EXPECT_EQ(describe(parseLabel("\u03b8'")), "\u03b8\u2032|n|-is\n");
  // In sub- and superscripts, grouped or not: R_z''(phi), omega_{B'}.
  EXPECT_EQ(describe(parseLabel("R_z''(phi)")),
            "R|n|-is\nz\u2033|sub|-is\n(|n|--s\n\u03c6|n|-is\n)|n|--s\n");
  EXPECT_EQ(describe(parseLabel("omega_{B'}")), "\u03c9|n|bis\nB\u2032|sub|-is\n");
  EXPECT_EQ(describe(parseLabel("_{B''} r_OP")), "B\u2033|sub|-is\nr|n|bis\nOP|sub|-is\n");
  EXPECT_EQ(describe(parseLabel("x^{a'}")), "x|n|-is\na\u2032|sup|-is\n");
  EXPECT_EQ(describe(mathSymbol("v", "B'", true)), "v|n|bis\nB\u2032|sub|-is\n");
  // An apostrophe inside a word, or not after a letter, stays one.
  EXPECT_EQ(describe(parseLabel("Newton's")), "Newton'|n|--s\ns|n|-is\n");
  EXPECT_EQ(describe(parseLabel("1'")), "1'|n|--s\n");
}

TEST(LabelMarkup, QuotedTextIsUprightAUnitAfterANumberAThinSpaceAway) {
  // ISO 80000: l italic (a variable), 0.75 and m upright, a thin space U+2009 between them.
  EXPECT_EQ(describe(parseLabel("l = 0.75 \"m\"")), "l|n|-is\n = 0.75\u2009m|n|--s\n");
  EXPECT_EQ(describe(parseLabel("v_B = 1.2\"m/s\"")),
            "v|n|bis\nB|sub|-is\n = 1.2\u2009m/s|n|--s\n");
  EXPECT_EQ(describe(parseLabel("a = 9.81 \"m/s^2\"")),
            "a|n|bis\n = 9.81\u2009m/s|n|--s\n2|sup|--s\n");
  EXPECT_EQ(describe(parseLabel("tau = 3 \"N*m\"")), "\u03c4|n|-is\n = 3\u2009N\u00b7m|n|--s\n");
  EXPECT_EQ(describe(parseLabel("psi = 50 \"deg\"")), "\u03c8|n|-is\n = 50\u00b0|n|--s\n");
  // Upright words, also as a subscript (quoted or in a group); no thin space after a letter.
  EXPECT_EQ(describe(parseLabel("F_\"s\"")), "F|n|-is\ns|sub|--s\n");
  EXPECT_EQ(describe(parseLabel("F_{\"s\",1}")), "F|n|-is\ns,1|sub|--s\n");
  EXPECT_EQ(describe(parseLabel("\"slider\" P")), "slider |n|--s\nP|n|-is\n");
  EXPECT_EQ(describe(parseLabel("x \"m\"")), "x|n|-is\n m|n|--s\n");
  // The same text as a generated quantity: a unit written by hand looks like a dimension's.
  EXPECT_EQ(parseLabel("0.75 \"m\"")[0].text, quantityText("0.75", "m")[0].text);
}

TEST(LabelMarkup, MathSymbolFlattensTheSubscriptKeepingItalics) {
  EXPECT_EQ(describe(mathSymbol("v", "F_A", true)), "v|n|bis\nFA|sub|-is\n");
  EXPECT_EQ(describe(mathSymbol("\u03c9", "I2", true)), "\u03c9|n|bis\nI|sub|-is\n2|sub|--s\n");
  EXPECT_EQ(describe(mathSymbol("ICR", "", false)), "ICR|n|--s\n");
  EXPECT_EQ(describe(mathSymbol("I", "12", false)), "I|n|-is\n12|sub|--s\n");
}

TEST(LabelMarkup, QuantitiesSetNumberAndUnitUpright) {
  // ISO 80000: "0.5 m" is upright, number and unit; parseLabel would make the lone m a variable.
  EXPECT_EQ(describe(quantityText("0.50", "m")), "0.50\u2009m|n|--s\n");
  EXPECT_EQ(describe(parseLabel("0.50 m")), "0.50 |n|--s\nm|n|-is\n");
  EXPECT_EQ(describe(quantityText("2.5", "m/s^2")), "2.5\u2009m/s|n|--s\n2|sup|--s\n");
  EXPECT_EQ(describe(quantityText("1.2", "N*m")), "1.2\u2009N\u00b7m|n|--s\n");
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
  // Primes and the thin space have glyphs in every face (so no fallback is needed, not even
  // for the triple prime).
  for (int f = 0; f < kFontStyleCount; ++f) {
    for (const char32_t cp : {U'\u2032', U'\u2033', U'\u2034', U'\u2009'})
      EXPECT_NE(fonts().face(static_cast<FontStyle>(f)).glyphIndex(cp), 0)
          << std::hex << unsigned(cp);
  }
  // Every Greek letter the markup knows has a glyph in the serif faces.
  for (const FontStyle style : {FontStyle::SerifItalic, FontStyle::SerifBoldItalic}) {
    for (const char32_t cp : {U'\u03C6', U'\u03C9', U'\u03B1', U'\u03B8', U'\u03C8', U'\u0394'})
      EXPECT_NE(fonts().face(style).glyphIndex(cp), 0) << std::hex << unsigned(cp);
  }
}

}  // namespace
}  // namespace kinviz::render
