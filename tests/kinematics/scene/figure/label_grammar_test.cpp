// The pieces of label markup: what opens a script, and where a script's argument, a group and
// quoted text begin and end, closed or not.
#include "kinematics/scene/figure/label_grammar.hpp"

#include <gtest/gtest.h>

#include <string_view>

namespace kinviz {
namespace {

void expectExtent(const MarkupExtent& e, MarkupPiece piece, std::size_t open, std::size_t begin,
                  std::size_t end, std::size_t next, bool closed) {
  EXPECT_EQ(e.piece, piece);
  EXPECT_EQ(e.open, open);
  EXPECT_EQ(e.begin, begin);
  EXPECT_EQ(e.end, end);
  EXPECT_EQ(e.next, next);
  EXPECT_EQ(e.closed, closed);
}

TEST(LabelGrammar, UnderscoreAndCaretOpenScriptsInQuotedTextOnlyTheCaret) {
  EXPECT_TRUE(opensScript('_', false));
  EXPECT_TRUE(opensScript('^', false));
  EXPECT_FALSE(opensScript('_', true));
  EXPECT_TRUE(opensScript('^', true));
  EXPECT_FALSE(opensScript('{', false));
  EXPECT_TRUE(opensQuotedText('"'));
  EXPECT_FALSE(opensQuotedText('\''));
}

TEST(LabelGrammar, AGroupEndsAtTheFirstClosingBrace) {
  const std::string_view s = "v_{Q/P}}x";
  SCOPED_TRACE(s);
  expectExtent(groupExtent(s, 2), MarkupPiece::Group, 2, 3, 6, 7, true);
  expectExtent(scriptArgumentExtent(s, 2), MarkupPiece::Group, 2, 3, 6, 7, true);
  // Not closed: to the end of the text.
  expectExtent(scriptArgumentExtent("omega_{B'", 6), MarkupPiece::Group, 6, 7, 9, 9, false);
  expectExtent(scriptArgumentExtent("x^{", 2), MarkupPiece::Group, 2, 3, 3, 3, false);
}

TEST(LabelGrammar, QuotedTextEndsAtTheNextQuote) {
  const std::string_view s = "l = 0.75 \"m\"";
  expectExtent(quotedTextExtent(s, 9), MarkupPiece::Quoted, 9, 10, 11, 12, true);
  // As a script's argument, and not closed.
  expectExtent(scriptArgumentExtent("F_\"s\"1", 2), MarkupPiece::Quoted, 2, 3, 4, 5, true);
  expectExtent(scriptArgumentExtent("F_\"max", 2), MarkupPiece::Quoted, 2, 3, 6, 6, false);
  // Cut at a group's end, a quote opened inside the group does not close.
  expectExtent(quotedTextExtent(std::string_view("F_{\"max}\"").substr(0, 7), 3),
               MarkupPiece::Quoted, 3, 4, 7, 7, false);
}

TEST(LabelGrammar, AnUndelimitedArgumentIsARunOfLettersDigitsAndPrimes) {
  expectExtent(scriptArgumentExtent("r_OP = x", 2), MarkupPiece::Run, 2, 2, 4, 4, true);
  expectExtent(scriptArgumentExtent("R_z''(phi)", 2), MarkupPiece::Run, 2, 2, 5, 5, true);
  expectExtent(scriptArgumentExtent("\xce\xb8_\xce\xb1 b", 3), MarkupPiece::Run, 3, 3, 5, 5, true);
  // Empty: before a space, another opener or the end of the text.
  expectExtent(scriptArgumentExtent("x_ y", 2), MarkupPiece::Run, 2, 2, 2, 2, true);
  expectExtent(scriptArgumentExtent("x__1", 2), MarkupPiece::Run, 2, 2, 2, 2, true);
  expectExtent(scriptArgumentExtent("x_", 2), MarkupPiece::Run, 2, 2, 2, 2, true);
}

}  // namespace
}  // namespace kinviz
