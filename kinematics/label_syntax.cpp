#include "kinematics/label_syntax.hpp"

#include "kinematics/scene.hpp"

namespace kinviz {

namespace {

std::optional<LabelSyntaxError> unclosedGroup(std::size_t at) {
  return LabelSyntaxError{at, "'{' opens a group that is not closed, expected '}' (as in v_{Q/P})"};
}

std::optional<LabelSyntaxError> unclosedQuote(std::size_t at) {
  return LabelSyntaxError{
      at, "'\"' opens upright text that is not closed, expected a closing '\"' (as in 0.75 \"m\")"};
}

// The markup of s[begin, end): what render/label_markup.cpp reads. A group after '_' or '^'
// ends at the first '}', quoted text at the next '"'; what opens inside either must close
// there. In quoted (upright) text only '^' opens a group (m/s^{2}); '_' is a character.
std::optional<LabelSyntaxError> check(std::string_view s, std::size_t begin, std::size_t end,
                                      bool quoted = false) {
  std::size_t i = begin;
  while (i < end) {
    const char c = s[i];
    if (c == '"') {
      const std::size_t close = s.find('"', i + 1);
      if (close == std::string_view::npos || close >= end) return unclosedQuote(i);
      if (auto e = check(s, i + 1, close, true)) return e;
      i = close + 1;
    } else if ((c == '^' || (c == '_' && !quoted)) && i + 1 < end && s[i + 1] == '{') {
      const std::size_t close = s.find('}', i + 2);
      if (close == std::string_view::npos || close >= end) return unclosedGroup(i + 1);
      if (auto e = check(s, i + 2, close, quoted)) return e;
      i = close + 1;
    } else {
      ++i;
    }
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
  return check(markup, 0, markup.size());
}

void checkLabelSyntax(const std::string& source, const std::string& text, SourceLocation at,
                      bool quoted, const std::string& what) {
  const auto e = labelSyntaxError(text);
  if (!e) return;
  const int column = at.column + (quoted ? 1 : 0) + columns(text, e->offset);
  throw SceneError(source, at.line, column, what + " '" + excerpt(text) + "': " + e->message);
}

}  // namespace kinviz
