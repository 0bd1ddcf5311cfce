#include "render/text/text_layout.hpp"

#include <gtest/gtest.h>

#include <string>

namespace kinviz::render {
namespace {

const FontSet& fonts() {
  static const FontSet set;
  return set;
}

TEST(TextLayout, DecodesUtf8IncludingGreekAndCombiningMarks) {
  EXPECT_EQ(decodeUtf8("a\xcf\x86\xcc\x87"), (std::u32string{U'a', 0x3C6, 0x307}));
  EXPECT_EQ(decodeUtf8("\xe2\x86\x92\xf0\x9f\x98\x80"), (std::u32string{0x2192, 0x1F600}));
  EXPECT_TRUE(decodeUtf8("").empty());
}

TEST(TextLayout, MalformedUtf8ThrowsNamingTheByte) {
  for (const std::string bad : {"ab\xff", "ab\xcf", "ab\xcf\x41", "\xc0\x80", "\xed\xa0\x80"}) {
    try {
      decodeUtf8(bad);
      FAIL() << "no exception";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("byte"), std::string::npos) << e.what();
    }
  }
  try {
    decodeUtf8("ab\xff");
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("byte 2"), std::string::npos) << e.what();
  }
}

TEST(TextLayout, GlyphsAdvanceLeftToRight) {
  const TextLayout t = layoutText({{"ABC"}}, 20, Align::Left, fonts());
  ASSERT_EQ(t.glyphs.size(), 3u);
  EXPECT_EQ(t.glyphs[0].x, 0.0f);
  EXPECT_GT(t.glyphs[1].x, t.glyphs[0].x + 5);
  EXPECT_GT(t.glyphs[2].x, t.glyphs[1].x + 5);
  EXPECT_GT(t.width, t.glyphs[2].x);
  EXPECT_LT(t.ink_y0, -10.0f);  // capitals reach well above the baseline
  EXPECT_NEAR(t.ink_y1, 0.0f, 1.0f);
  EXPECT_GT(t.ascent, 10.0f);
  EXPECT_GT(t.descent, 2.0f);
}

TEST(TextLayout, SpacesAdvanceWithoutGlyphs) {
  const TextLayout t = layoutText({{"a b"}}, 20, Align::Left, fonts());
  EXPECT_EQ(t.glyphs.size(), 2u);
  EXPECT_GT(t.width, layoutText({{"ab"}}, 20, Align::Left, fonts()).width + 3);
}

TEST(TextLayout, SubscriptsAreSmallerAndLowerSuperscriptsHigher) {
  const TextLayout t = layoutText({{"x"}, {"i", Script::Subscript}, {"2", Script::Superscript}}, 20,
                                  Align::Left, fonts());
  ASSERT_EQ(t.glyphs.size(), 3u);
  EXPECT_EQ(t.glyphs[0].size_px, 20.0f);
  EXPECT_FLOAT_EQ(t.glyphs[1].size_px, 20.0f * kScriptScale);
  EXPECT_GT(t.glyphs[1].y, 2.0f);
  EXPECT_LT(t.glyphs[2].y, -5.0f);
  EXPECT_GT(t.glyphs[1].x, t.glyphs[0].x);
}

TEST(TextLayout, ASubscriptsSubscriptIsSmallerAndLowerStill) {
  // v with subscript P1, the 1 a subscript of P.
  const TextLayout t = layoutText({{"v"}, {"P", Script::Subscript}, {"1", Script::Subsubscript}},
                                  20, Align::Left, fonts());
  ASSERT_EQ(t.glyphs.size(), 3u);
  EXPECT_FLOAT_EQ(t.glyphs[2].size_px, 20.0f * kScriptScale * kSubscriptScale2);
  EXPECT_GT(t.glyphs[2].y, t.glyphs[1].y + 2.0f);
  EXPECT_GT(t.glyphs[2].x, t.glyphs[1].x);
}

TEST(TextLayout, CombiningDotSitsCentredAbovePhi) {
  const TextLayout t = layoutText({{"\xcf\x86\xcc\x87"}}, 40, Align::Left, fonts());
  ASSERT_EQ(t.glyphs.size(), 2u);
  const Font& f = fonts().face(FontStyle::Regular);
  const PlacedGlyph& phi = t.glyphs[0];
  const PlacedGlyph& dot = t.glyphs[1];
  const GlyphMetrics mp = f.metrics(phi.glyph, 40), md = f.metrics(dot.glyph, 40);
  EXPECT_NEAR(dot.x + 0.5f * (md.x0 + md.x1), phi.x + 0.5f * (mp.x0 + mp.x1), 0.01f);
  EXPECT_LT(dot.y + md.y1, phi.y + mp.y0);  // the dot's bottom is above phi's top
  EXPECT_GT(dot.y + md.y1, phi.y + mp.y0 - 6);
  // The mark does not advance the pen.
  EXPECT_FLOAT_EQ(t.width, layoutText({{"\xcf\x86"}}, 40, Align::Left, fonts()).width);
}

TEST(TextLayout, DiaeresisStacksOverTheLetter) {
  const TextLayout t = layoutText({{"x\xcc\x88"}}, 30, Align::Left, fonts());
  ASSERT_EQ(t.glyphs.size(), 2u);
  EXPECT_LT(t.glyphs[1].y, t.glyphs[0].y);
}

TEST(TextLayout, PrimesSitALittleRaisedRightAfterTheirLetter) {
  // B' as a textbook sets B′: the prime glyph (with its own width, not the apostrophe's) just
  // after the italic B, larger than DejaVu draws it, its top a little above the capital's.
  const float size = 20;
  const Font& italic = fonts().face(FontStyle::SerifItalic);
  const TextLayout t =
      layoutText({{"B\u2032", Script::Normal, false, true, true}}, size, Align::Left, fonts());
  ASSERT_EQ(t.glyphs.size(), 2u);
  const PlacedGlyph& p = t.glyphs[1];
  EXPECT_EQ(p.codepoint, U'\u2032');
  EXPECT_EQ(p.glyph, italic.glyphIndex(U'\u2032'));
  EXPECT_FLOAT_EQ(p.size_px, kPrimeScale * size);
  const GlyphMetrics b = italic.metrics(italic.glyphIndex('B'), size);
  const GlyphMetrics prime = italic.metrics(p.glyph, p.size_px);
  EXPECT_FLOAT_EQ(p.x, b.advance + italic.kerning(t.glyphs[0].glyph, p.glyph, size));
  EXPECT_FLOAT_EQ(t.width, p.x + prime.advance);
  const float top = p.y + prime.y0;  // the prime's top, y down
  EXPECT_NEAR(top, italic.metrics(p.glyph, size).y0 - kPrimeRaise * size, 1e-4);
  EXPECT_LT(top, b.y0);                        // above the capital's top
  EXPECT_LT(p.y + prime.y1, 0.5f * b.y0);      // its foot above the capital's middle
  EXPECT_LT(prime.advance, 0.5f * b.advance);  // close to the letter, not a letter's width
  // The double prime is one glyph, raised as much relative to its own script; B″ in a subscript.
  const TextLayout t2 =
      layoutText({{"B"}, {"B\u2033", Script::Subscript}}, size, Align::Left, fonts());
  ASSERT_EQ(t2.glyphs.size(), 3u);
  const Font& regular = fonts().face(FontStyle::Regular);
  const PlacedGlyph& pp = t2.glyphs[2];
  EXPECT_EQ(pp.codepoint, U'\u2033');
  EXPECT_NEAR(pp.y + regular.metrics(pp.glyph, pp.size_px).y0,
              t2.glyphs[1].y + regular.metrics(pp.glyph, t2.glyphs[1].size_px).y0 -
                  kPrimeRaise * t2.glyphs[1].size_px,
              1e-4);
}

TEST(TextLayout, AlignmentShiftsTheOrigin) {
  const std::vector<TextSpan> spans = {{"Label"}};
  const TextLayout left = layoutText(spans, 20, Align::Left, fonts());
  const TextLayout centre = layoutText(spans, 20, Align::Center, fonts());
  const TextLayout right = layoutText(spans, 20, Align::Right, fonts());
  EXPECT_FLOAT_EQ(centre.glyphs[0].x, -0.5f * left.width);
  EXPECT_FLOAT_EQ(right.glyphs[0].x, -left.width);
  EXPECT_NEAR(right.ink_x1, 0.0f, 2.0f);
  EXPECT_NEAR(centre.ink_x0 + centre.ink_x1, 0.0f, 2.0f);
}

TEST(TextLayout, BoldAndItalicUseTheirFaces) {
  const TextLayout t = layoutText({{"a", Script::Normal, true, false},
                                   {"a", Script::Normal, false, true},
                                   {"a", Script::Normal, true, true}},
                                  20, Align::Left, fonts());
  ASSERT_EQ(t.glyphs.size(), 3u);
  EXPECT_EQ(t.glyphs[0].style, FontStyle::Bold);
  EXPECT_EQ(t.glyphs[1].style, FontStyle::Italic);
  EXPECT_EQ(t.glyphs[2].style, FontStyle::BoldItalic);
  EXPECT_GT(layoutText({{"mmmm", Script::Normal, true}}, 20, Align::Left, fonts()).width,
            layoutText({{"mmmm"}}, 20, Align::Left, fonts()).width);
}

TEST(TextLayout, GreekLettersHaveGlyphs) {
  const Font& f = fonts().face(FontStyle::Regular);
  for (const char32_t cp : {U'\u03C6', U'\u03C9', U'\u03B1', U'\u0394', U'\u0307', U'\u0308'}) {
    EXPECT_NE(f.glyphIndex(cp), 0) << std::hex << unsigned(cp);
  }
}

TEST(Font, SdfIsInsideHighOutsideLow) {
  const Font& f = fonts().face(FontStyle::Regular);
  const GlyphSdf s = f.sdf(f.glyphIndex(U'I'), 48, 8);
  ASSERT_GT(s.width, 16);
  ASSERT_GT(s.height, 16);
  EXPECT_FLOAT_EQ(s.sdf_per_pixel, 16.0f);
  EXPECT_EQ(s.values[0], 0);  // corner: far outside
  EXPECT_GT(s.values[std::size_t(s.height / 2) * s.width + s.width / 2], 128);  // stem: inside
}

TEST(Font, MissingFontFileNamesThePackage) {
  try {
    findFontFile("NoSuchFont-Regular.ttf");
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("fonts-dejavu-core"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("NoSuchFont-Regular.ttf"), std::string::npos);
  }
  EXPECT_THROW(Font("no/such/file.ttf"), std::runtime_error);
}

}  // namespace
}  // namespace kinviz::render
