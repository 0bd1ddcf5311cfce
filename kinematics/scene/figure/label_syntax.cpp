#include "kinematics/scene/figure/label_syntax.hpp"

#include "kinematics/scene/figure/label_grammar.hpp"
#include "kinematics/scene/scene.hpp"

namespace kinviz {

namespace {

std::optional<LabelSyntaxError> unclosedGroup(std::size_t at) {
  return LabelSyntaxError{at, "'{' opens a group that is not closed, expected '}' (as in v_{Q/P})"};
}

std::optional<LabelSyntaxError> unclosedQuote(std::size_t at) {
  return LabelSyntaxError{
      at, "'\"' opens upright text that is not closed, expected a closing '\"' (as in 0.75 \"m\")"};
}

// The markup of s[begin, s.size()), as render/text/label_markup.cpp reads it: its groups and
// quoted texts, delimited by label_grammar.hpp, must close, and what opens inside either must
// close there (so the text of a nested check ends where its piece ends). In quoted (upright)
// text only '^' opens a group (m/s^{2}); '_' is a character.
std::optional<LabelSyntaxError> check(std::string_view s, std::size_t begin, bool quoted = false) {
  std::size_t i = begin;
  while (i < s.size()) {
    MarkupExtent piece;
    if (opensQuotedText(s[i])) {
      piece = quotedTextExtent(s, i);
    } else if (opensScript(s[i], quoted)) {
      piece = scriptArgumentExtent(s, i + 1);
    } else {
      ++i;
      continue;
    }
    if (!piece.closed) {
      return piece.piece == MarkupPiece::Group ? unclosedGroup(piece.open)
                                               : unclosedQuote(piece.open);
    }
    if (piece.piece != MarkupPiece::Run) {
      const bool inside_quoted = quoted || piece.piece == MarkupPiece::Quoted;
      if (auto e = check(s.substr(0, piece.end), piece.begin, inside_quoted)) return e;
    }
    i = piece.next;
  }
  return std::nullopt;
}

// Characters (UTF-8 code points) in the first `bytes` bytes of s: the columns they take.
int columns(std::string_view s, std::size_t bytes) {
  int n = 0;
  for (std::size_t i = 0; i < bytes && i < s.size(); ++i)
    if ((static_cast<unsigned char>(s[i]) & 0xC0) != 0x80) ++n;
  return n;
}

}  // namespace

std::optional<LabelSyntaxError> labelSyntaxError(std::string_view markup) {
  return check(markup, 0);
}

void checkLabelSyntax(const std::string& source, const std::string& text, SourceLocation at,
                      bool quoted, const std::string& what) {
  const auto e = labelSyntaxError(text);
  if (!e) return;
  const int column = at.column + (quoted ? 1 : 0) + columns(text, e->offset);
  throw SceneError(source, at.line, column, what + " '" + excerpt(text) + "': " + e->message);
}

}  // namespace kinviz
