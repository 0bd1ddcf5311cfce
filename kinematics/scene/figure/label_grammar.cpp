#include "kinematics/scene/figure/label_grammar.hpp"

#include <cctype>

namespace kinviz {

namespace {

// The piece from the opener s[i] to the first `closer` after it, else to the end of s.
MarkupExtent delimited(std::string_view s, std::size_t i, char closer, MarkupPiece piece) {
  const std::size_t close = s.find(closer, i + 1);
  MarkupExtent e;
  e.piece = piece;
  e.open = i;
  e.begin = i + 1;
  e.closed = close != std::string_view::npos;
  e.end = e.closed ? close : s.size();
  e.next = e.closed ? close + 1 : s.size();
  return e;
}

}  // namespace

bool opensScript(char c, bool quoted) {
  return c == '^' || (c == '_' && !quoted);
}

bool opensQuotedText(char c) {
  return c == '"';
}

MarkupExtent quotedTextExtent(std::string_view s, std::size_t i) {
  return delimited(s, i, '"', MarkupPiece::Quoted);
}

MarkupExtent groupExtent(std::string_view s, std::size_t i) {
  return delimited(s, i, '}', MarkupPiece::Group);
}

MarkupExtent scriptArgumentExtent(std::string_view s, std::size_t i) {
  if (i < s.size() && opensQuotedText(s[i])) return quotedTextExtent(s, i);
  if (i < s.size() && s[i] == '{') return groupExtent(s, i);
  std::size_t end = i;
  while (end < s.size() && (std::isalnum(static_cast<unsigned char>(s[end])) || s[end] == '\'' ||
                            static_cast<unsigned char>(s[end]) >= 0x80))
    ++end;
  return {MarkupPiece::Run, i, i, end, end, true};
}

}  // namespace kinviz
