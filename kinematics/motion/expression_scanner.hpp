#pragma once
// The characters of an expression's text: which ones the grammar knows, and a cursor over the
// text that skips spaces, reads numbers and names, gives columns and throws ExpressionErrors at
// a byte offset.

#include <cstddef>
#include <string>
#include <string_view>

namespace kinviz::expression_detail {

/// True for '0' to '9'.
bool isDigit(char c);
/// True for the first character of a name: an ASCII letter or '_'.
bool isNameStart(char c);
/// True for a character inside a name: a name start or a digit.
bool isNameChar(char c);
/// True for every character the grammar uses (names, numbers, operators, parentheses, ',').
bool isGrammarChar(char c);

/// A cursor at byte pos_ of an expression's text; the parser reads the text through it.
class ExpressionScanner {
 protected:
  /// A cursor at the start of text (which must outlive the scanner).
  explicit ExpressionScanner(std::string_view text) : text_(text) {}

  /// Advances past spaces, tabs and line breaks.
  void skipSpace();
  /// The character at the cursor, or '\0' at the end of the text.
  char peek() const { return pos_ < text_.size() ? text_[pos_] : '\0'; }
  /// The 1-based column (in characters) of byte offset pos. Counted on from the last offset
  /// asked for when pos is not before it, so a left-to-right parse counts each byte once (a
  /// flat sum of a million terms stays linear).
  int columnAt(std::size_t pos) const;

  /// Reads the number at the cursor (digits, '.', an exponent) and advances past it; throws on
  /// a malformed number or one out of the range of a double.
  double scanNumber();
  /// Reads the name at the cursor and advances past it; `dotted`: also a name with dots
  /// ("link1.angle_dot").
  std::string_view scanName(bool dotted);
  /// The length in bytes of the unit "deg" or "°" at the cursor (not "degx"), 0 when there is
  /// none.
  std::size_t unitLength() const;

  /// Throws the ExpressionError `detail` at byte offset pos.
  [[noreturn]] void fail(std::size_t pos, const std::string& detail) const;
  /// Throws "unexpected character" for the (possibly multi-byte UTF-8) character at the cursor.
  [[noreturn]] void failCharacter() const;

  std::string_view text_;
  std::size_t pos_ = 0;

 private:
  mutable std::size_t columnPos_ = 0;  // byte offset of the last columnAt() answer
  mutable int column_ = 1;             // and that answer
};

}  // namespace kinviz::expression_detail
