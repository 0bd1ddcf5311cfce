#include "kinematics/motion/expression_scanner.hpp"

#include <algorithm>
#include <cassert>
#include <charconv>
#include <cstdio>

#include "kinematics/motion/expression.hpp"
#include "kinematics/motion/expression_internal.hpp"

namespace kinviz::expression_detail {

bool isDigit(char c) {
  return c >= '0' && c <= '9';
}
bool isNameStart(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
}
bool isNameChar(char c) {
  return isNameStart(c) || isDigit(c);
}
bool isGrammarChar(char c) {
  return isNameChar(c) || c == '.' || c == '+' || c == '-' || c == '*' || c == '/' || c == '^' ||
         c == '(' || c == ')' || c == ',';
}

void ExpressionScanner::skipSpace() {
  while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\t' || text_[pos_] == '\n' ||
                                 text_[pos_] == '\r')) {
    ++pos_;
  }
}

int ExpressionScanner::columnAt(std::size_t pos) const {
  pos = std::min(pos, text_.size());
  if (pos < columnPos_) return columnOf(text_, pos);
  for (std::size_t i = columnPos_; i < pos; ++i) {
    if ((static_cast<unsigned char>(text_[i]) & 0xC0) != 0x80) ++column_;
  }
  columnPos_ = pos;
  return column_;
}

double ExpressionScanner::scanNumber() {
  const std::size_t begin = pos_;
  bool digits = false;
  while (pos_ < text_.size() && isDigit(text_[pos_])) ++pos_, digits = true;
  if (peek() == '.') {
    ++pos_;
    while (pos_ < text_.size() && isDigit(text_[pos_])) ++pos_, digits = true;
  }
  if (!digits) {
    // YAML's non-finite floats (.nan, .inf, .Inf, ...) read as '.' and a name otherwise.
    std::string word(text_.substr(begin, 4));
    for (char& ch : word) ch = char(ch >= 'A' && ch <= 'Z' ? ch - 'A' + 'a' : ch);
    if ((word == ".nan" || word == ".inf") &&
        (begin + 4 >= text_.size() || !isNameChar(text_[begin + 4])))
      fail(begin, "'" + std::string(text_.substr(begin, 4)) +
                      "' (YAML's not-a-number or infinity) is not a finite number, expected a "
                      "finite number");
    fail(begin, "malformed number '.', expected digits");
  }
  if (peek() == 'e' || peek() == 'E') {
    std::size_t p = pos_ + 1;
    if (p < text_.size() && (text_[p] == '+' || text_[p] == '-')) ++p;
    if (p >= text_.size() || !isDigit(text_[p])) {
      fail(begin, "malformed number '" + std::string(text_.substr(begin, p - begin)) +
                      "', expected digits after the exponent '" + text_[pos_] + "'");
    }
    while (p < text_.size() && isDigit(text_[p])) ++p;
    pos_ = p;
  }
  double value = 0.0;
  const auto r = std::from_chars(text_.data() + begin, text_.data() + pos_, value);
  if (r.ec == std::errc::result_out_of_range) {
    fail(begin, "number '" + std::string(text_.substr(begin, pos_ - begin)) +
                    "' is out of the range of a double");
  }
  assert(r.ec == std::errc() && r.ptr == text_.data() + pos_ && "number scanned but not read");
  return value;
}

std::string_view ExpressionScanner::scanName(bool dotted) {
  const std::size_t begin = pos_;
  while (pos_ < text_.size() && isNameChar(text_[pos_])) ++pos_;
  while (dotted && peek() == '.' && pos_ + 1 < text_.size() && isNameStart(text_[pos_ + 1])) {
    ++pos_;
    while (pos_ < text_.size() && isNameChar(text_[pos_])) ++pos_;
  }
  return text_.substr(begin, pos_ - begin);
}

std::size_t ExpressionScanner::unitLength() const {
  const std::string_view rest = text_.substr(pos_);
  if (rest.substr(0, 3) == "deg" && (rest.size() == 3 || !isNameChar(rest[3]))) return 3;
  if (rest.substr(0, 2) == "\xC2\xB0") return 2;  // U+00B0 DEGREE SIGN in UTF-8
  return 0;
}

void ExpressionScanner::fail(std::size_t pos, const std::string& detail) const {
  throw ExpressionError(detail, text_, columnAt(pos));
}

void ExpressionScanner::failCharacter() const {
  std::size_t end = pos_ + 1;
  while (end < text_.size() && (static_cast<unsigned char>(text_[end]) & 0xC0) == 0x80) ++end;
  const auto byte = static_cast<unsigned char>(text_[pos_]);
  if (byte < 0x20 || byte == 0x7f) {  // a control character: named by its code, one line
    char code[8];
    std::snprintf(code, sizeof code, "0x%02x", unsigned(byte));
    fail(pos_, std::string("unexpected control character ") + code);
  }
  fail(pos_, "unexpected character '" + std::string(text_.substr(pos_, end - pos_)) + "'");
}

}  // namespace kinviz::expression_detail
