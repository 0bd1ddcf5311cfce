#pragma once
// The structure of label markup (render/text/label_markup.hpp sets it): what opens a sub- or
// superscript, and where a script's argument, a group "{...}" and "quoted" upright text begin
// and end. The scene layer checks with it that a label's groups and quotes close
// (label_syntax.hpp); the render parser reads the markup with it, so both delimit the same
// pieces.
//
//   '_' and '^' open a script; in quoted text only '^' does ("m/s^{2}"; there '_' is a
//   character). A script's argument is a group (from '{' to the first '}'), quoted text (from
//   '"' to the next '"') or a run of letters, digits, apostrophes and non-ASCII bytes (possibly
//   empty). A group or quoted text that does not close runs to the end of the text.
//
// Offsets are bytes of the text given; to delimit inside a piece, pass the text cut at the
// piece's end.

#include <cstddef>
#include <string_view>

namespace kinviz {

/// What a piece of markup is.
enum class MarkupPiece {
  Run,     ///< letters, digits, apostrophes and non-ASCII bytes: a script argument without
           ///< delimiters
  Group,   ///< "{...}"
  Quoted,  ///< "\"...\"": upright text
};

/// Where one piece of markup lies in its text (byte offsets, open <= begin <= end <= next).
struct MarkupExtent {
  MarkupPiece piece = MarkupPiece::Run;
  std::size_t open = 0;   ///< the opening '{' or '"' (a run: its first byte, = begin)
  std::size_t begin = 0;  ///< the first byte inside
  std::size_t end = 0;    ///< one past the last byte inside: the closer, or the end of the text
  std::size_t next = 0;   ///< where the text goes on: after the closer, or the end of the text
  bool closed = true;     ///< false when the text ends before the closer (a run: always true)
};

/// True when c opens a sub- or superscript: '_' or '^', in quoted text (`quoted`) only '^'.
bool opensScript(char c, bool quoted);
/// True when c opens quoted (upright) text: '"'.
bool opensQuotedText(char c);

/// The quoted text whose opening '"' is s[i]: up to the next '"', else to the end of s.
MarkupExtent quotedTextExtent(std::string_view s, std::size_t i);
/// The group whose opening '{' is s[i]: up to the first '}', else to the end of s.
MarkupExtent groupExtent(std::string_view s, std::size_t i);
/// The argument of a script at s[i], just after its '_' or '^' (i <= s.size()): quoted text, a
/// group, or a run of letters, digits, apostrophes and non-ASCII bytes.
MarkupExtent scriptArgumentExtent(std::string_view s, std::size_t i);

}  // namespace kinviz
