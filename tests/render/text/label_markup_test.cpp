#include "render/text/label_markup.hpp"

#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "kinematics/scene/figure/label_grammar.hpp"
#include "kinematics/scene/figure/label_syntax.hpp"
#include "render/text/font.hpp"
#include "render/text/text_layout.hpp"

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
           (s.script == Script::Subscript      ? "sub"
            : s.script == Script::Superscript  ? "sup"
            : s.script == Script::Subsubscript ? "sub2"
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

TEST(LabelMarkup, NamesSplitIntoStemAndIndex) {
  const auto parts = [](std::string_view name) {
    const NameParts p = nameParts(name);
    return p.stem + "|" + p.index;
  };
  EXPECT_EQ(parts("P_1"), "P|1");
  EXPECT_EQ(parts("P1"), "P|1");
  EXPECT_EQ(parts("B_{12}"), "B|12");
  EXPECT_EQ(parts("B"), "B|");
  EXPECT_EQ(parts("Q'"), "Q'|");
  EXPECT_EQ(parts("3"), "3|");
  EXPECT_EQ(parts("OP"), "OP|");
  // A word numbers what it describes: the number names it.
  EXPECT_EQ(parts("link3"), "3|");
  EXPECT_EQ(parts("body_2"), "2|");
  EXPECT_EQ(parts("wheel"), "wheel|");
  // A Greek name keeps its index.
  EXPECT_EQ(parts("theta1"), "theta|1");
}

TEST(LabelMarkup, NamedSymbolSetsEachNamesIndexAsItsOwnSubscript) {
  // v with subscript P1, the 1 a subscript of P (not "P1" flattened into one subscript).
  const std::string v_p1 = "v|n|bis\nP|sub|-is\n1|sub2|--s\n";
  EXPECT_EQ(describe(namedSymbol("v", {"P_1"}, true)), v_p1);
  EXPECT_EQ(describe(namedSymbol("v", {"P1"}, true)), v_p1);
  EXPECT_EQ(plainText(namedSymbol("v", {"P1"}, true)), "v_P_1");
  EXPECT_EQ(describe(namedSymbol("r", {"P1", "Q"}, true)),
            "r|n|bis\nP|sub|-is\n1|sub2|--s\nQ|sub|-is\n");
  EXPECT_EQ(describe(namedSymbol("\u03c9", {"link3"}, true)), "\u03c9|n|bis\n3|sub|--s\n");
  EXPECT_EQ(describe(namedSymbol("\u03c9", {"I", "B"}, true)), "\u03c9|n|bis\nIB|sub|-is\n");
  // Names without an index are set as mathSymbol sets them.
  EXPECT_EQ(describe(namedSymbol("I", {"1", "3"}, false)), describe(mathSymbol("I", "13", false)));
}

TEST(LabelMarkup, UnitsAsIso80000WritesThem) {
  EXPECT_EQ(describe(unitText("N m")), "N\u00b7m|n|--s\n");
  EXPECT_EQ(describe(unitText("N*m")), "N\u00b7m|n|--s\n");
  EXPECT_EQ(describe(unitText("m/s^2")), "m/s|n|--s\n2|sup|--s\n");
  EXPECT_EQ(describe(unitText("rad/s\u00b2")), "rad/s\u00b2|n|--s\n");
  EXPECT_EQ(describe(unitText("deg")), "\u00b0|n|--s\n");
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

// ---------------------------------------------------------------------------------------------
// The scene layer's checker and the parser read one grammar (label_grammar.hpp).

using ScriptText = std::vector<std::pair<Script, std::string>>;

// Text by script, each run of sub- or superscript text in brackets: "x_[12]3".
std::string scriptShape(const ScriptText& pieces) {
  std::string out;
  Script previous = Script::Normal;
  for (const auto& [script, text] : pieces) {
    if (script != previous && previous != Script::Normal) out += "]";
    if (script != previous && script == Script::Subscript) out += "_[";
    if (script != previous && script == Script::Superscript) out += "^[";
    previous = script;
    out += text;
  }
  if (previous != Script::Normal) out += "]";
  return out;
}

std::string scriptShape(const std::vector<TextSpan>& spans) {
  ScriptText pieces;
  for (const TextSpan& s : spans) pieces.emplace_back(s.script, s.text);
  return scriptShape(pieces);
}

// Markup as the grammar's pieces delimit it: the script each character lands in (the parser's
// structure, for markup whose characters stand for themselves: no Greek names, primes, '*' or
// number before a unit), and the opener of the first piece, in reading order, that does not
// close. A piece is read in the text cut at its end, so what opens inside it ends there.
class GrammarReading {
 public:
  explicit GrammarReading(std::string_view markup) : m_(markup) {
    std::size_t i = 0;
    if (!m_.empty() && m_[0] == '_') {
      i = script(1, Script::Subscript);
      while (i < m_.size() && m_[i] == ' ') ++i;
    }
    while (i < m_.size()) {
      if (opensScript(m_[i], false)) {
        i = script(i + 1, m_[i] == '_' ? Script::Subscript : Script::Superscript);
      } else if (opensQuotedText(m_[i])) {
        const MarkupExtent q = note(quotedTextExtent(m_, i));
        upright(q.begin, q.end, Script::Normal);
        i = q.next;
      } else {
        pieces_.emplace_back(Script::Normal, std::string(1, m_[i++]));
      }
    }
  }

  ScriptText pieces() const { return pieces_; }
  std::optional<std::size_t> unclosed() const { return unclosed_; }

 private:
  MarkupExtent note(const MarkupExtent& e) {
    if (!e.closed && !unclosed_) unclosed_ = e.open;
    return e;
  }

  // The argument at `at` of a script; returns where the text goes on.
  std::size_t script(std::size_t at, Script script) {
    const MarkupExtent a = note(scriptArgumentExtent(m_, at));
    if (a.piece == MarkupPiece::Quoted) {
      argument(a.open, a.next, script);
    } else {
      argument(a.begin, a.end, script);
    }
    return a.next;
  }

  // A script's argument m_[begin, end): quoted text in it upright, other characters as written.
  void argument(std::size_t begin, std::size_t end, Script script) {
    const std::string_view s = m_.substr(0, end);
    for (std::size_t i = begin; i < end;) {
      if (opensQuotedText(s[i])) {
        const MarkupExtent q = note(quotedTextExtent(s, i));
        upright(q.begin, q.end, script);
        i = q.next;
      } else {
        pieces_.emplace_back(script, std::string(1, s[i++]));
      }
    }
  }

  // Upright text m_[begin, end): '^' opens a superscript set as written.
  void upright(std::size_t begin, std::size_t end, Script script) {
    const std::string_view u = m_.substr(0, end);
    for (std::size_t i = begin; i < end;) {
      if (opensScript(u[i], true)) {
        const MarkupExtent a = note(scriptArgumentExtent(u, i + 1));
        pieces_.emplace_back(Script::Superscript, std::string(u.substr(a.begin, a.end - a.begin)));
        i = a.next;
      } else {
        pieces_.emplace_back(script, std::string(1, u[i++]));
      }
    }
  }

  std::string_view m_;
  ScriptText pieces_;
  std::optional<std::size_t> unclosed_;
};

TEST(LabelMarkup, CheckerAndParserAgreeWhereGroupsAndQuotesEnd) {
  // Each markup with the opener the checker reports (none: it passes) and the scripts the parser
  // sets. Where markup does not close, the group or quote runs to the end of the text or of
  // the piece it opened in, for the checker and the parser alike.
  struct Case {
    std::string_view markup;
    std::optional<std::size_t> unclosed;
    std::string_view shape;
  };
  const std::vector<Case> cases = {
      {"x_{12}3", std::nullopt, "x_[12]3"},
      {"x_{12 3", 2, "x_[12 3]"},
      {"x_{1}}2", std::nullopt, "x_[1]}2"},
      {"x^{2", 2, "x^[2]"},
      {"x_\"ab\"c", std::nullopt, "x_[ab]c"},
      {"x_\"ab c", 2, "x_[ab c]"},
      {"\"ab\"_2", std::nullopt, "ab_[2]"},
      {"\"ab_2", 0, "ab_2"},
      {"\"m^{2}\"_3", std::nullopt, "m^[2]_[3]"},
      {"\"m^{2\"_3", 3, "m^[2]_[3]"},
      {"\"m_{2}\"", std::nullopt, "m_{2}"},
      {"\"a_{b\"", std::nullopt, "a_{b"},
      {"F_{\"s\",1}", std::nullopt, "F_[s,1]"},
      {"F_{\"max}\"", 3, "F_[max]"},
      {"x_{a\"b}\"c", 4, "x_[ab]c"},
      {"a_{\"m^{2}\"}b", 3, "a_[m]^[2]}b"},
      {"{ and } alone", std::nullopt, "{ and } alone"},
      {"_{B} r_{OP", 7, "_[B]r_[OP]"},
      {"_\"I\" r", std::nullopt, "_[I]r"},
      {"x_", std::nullopt, "x"},
      {"x__{1}", std::nullopt, "x_[1]"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(std::string(c.markup));
    const GrammarReading grammar(c.markup);
    const std::optional<LabelSyntaxError> error = labelSyntaxError(c.markup);
    EXPECT_EQ(error ? std::optional<std::size_t>(error->offset) : std::nullopt, c.unclosed);
    EXPECT_EQ(grammar.unclosed(), c.unclosed);
    EXPECT_EQ(scriptShape(parseLabel(c.markup)), c.shape);
    EXPECT_EQ(scriptShape(grammar.pieces()), c.shape);
  }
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
