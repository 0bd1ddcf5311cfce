#include "render/text/label_markup.hpp"

#include <algorithm>
#include <cctype>
#include <map>

#include "kinematics/scene/figure/label_grammar.hpp"
#include "render/text/text_layout.hpp"

namespace kinviz::render {

namespace {

constexpr const char* kThinSpace = "\u2009";  // between a number and its unit

const std::map<std::string, std::string, std::less<>>& greek() {
  static const std::map<std::string, std::string, std::less<>> g = {
      {"alpha", "\u03b1"}, {"beta", "\u03b2"},   {"gamma", "\u03b3"}, {"delta", "\u03b4"},
      {"theta", "\u03b8"}, {"lambda", "\u03bb"}, {"mu", "\u03bc"},    {"pi", "\u03c0"},
      {"rho", "\u03c1"},   {"sigma", "\u03c3"},  {"tau", "\u03c4"},   {"phi", "\u03c6"},
      {"psi", "\u03c8"},   {"omega", "\u03c9"},  {"Omega", "\u03a9"}, {"Delta", "\u0394"},
      {"times", "\u00d7"}, {"cdot", "\u00b7"}};
  return g;
}

bool isVectorSymbol(std::string_view word) {
  return word == "r" || word == "v" || word == "a" || word == "omega" || word == "alpha" ||
         word == "e" || word == "n";
}

// Italic: a variable, i.e. one letter or a lower-case Greek name (not an operator such as
// "times", not an upper-case Greek letter, not a word of several letters).
bool isVariable(std::string_view word) {
  if (word.size() == 1) return std::isalpha(static_cast<unsigned char>(word[0])) != 0;
  const auto it = greek().find(word);
  return it != greek().end() && word != "times" && word != "cdot" &&
         std::islower(static_cast<unsigned char>(word[0]));
}

// A lower-case Greek letter, or a Latin letter, given as one code point.
bool isLetterSymbol(char32_t c) {
  return (c >= 0x03b1 && c <= 0x03c9) || (c < 0x80 && std::isalpha(int(c)));
}

std::string_view withoutDots(std::string_view word) {
  for (std::string_view suffix : {"ddot", "dot"})
    if (word.size() > suffix.size() && word.substr(word.size() - suffix.size()) == suffix)
      return word.substr(0, word.size() - suffix.size());
  return word;
}

// One word: Greek name -> letter, trailing dot/ddot -> combining dots.
std::string translate(std::string_view word) {
  const std::string_view base = withoutDots(word);
  const char* accent = base.size() == word.size()           ? ""
                       : word.substr(base.size()) == "ddot" ? "\u0308"
                                                            : "\u0307";
  const auto it = greek().find(base);
  return (it != greek().end() ? it->second : std::string(base)) + accent;
}

void push(std::vector<TextSpan>& spans, std::string text, Script script, bool bold, bool italic,
          bool serif = true) {
  if (text.empty()) return;
  if (!spans.empty() && spans.back().script == script && spans.back().bold == bold &&
      spans.back().italic == italic && spans.back().serif == serif) {
    spans.back().text += text;
    return;
  }
  TextSpan s;
  s.text = std::move(text);
  s.script = script;
  s.bold = bold;
  s.italic = italic;
  s.serif = serif;
  spans.push_back(std::move(s));
}

// Reads a script argument after '_' or '^' (label_grammar.hpp delimits it): the inside of a
// {group}, "upright text" with its quotes (pushScript sets it upright) or a run of letters and
// digits. Advances i past it.
std::string_view scriptArgument(std::string_view s, std::size_t& i) {
  const MarkupExtent arg = scriptArgumentExtent(s, i);
  i = arg.next;
  if (arg.piece == MarkupPiece::Quoted) return s.substr(arg.open, arg.next - arg.open);
  return s.substr(arg.begin, arg.end - arg.begin);
}

// One UTF-8 character starting at s[i] (advances i).
std::string_view utf8Char(std::string_view s, std::size_t& i) {
  const std::size_t start = i;
  ++i;
  while (i < s.size() && (static_cast<unsigned char>(s[i]) & 0xC0) == 0x80) ++i;
  return s.substr(start, i - start);
}

bool isGreekLetterUtf8(std::string_view ch) {
  try {
    const std::u32string cp = decodeUtf8(ch);
    return cp.size() == 1 && cp[0] >= 0x03b1 && cp[0] <= 0x03c9;
  } catch (const std::invalid_argument&) {
    return false;
  }
}

// A run of apostrophes at s[i], just after a letter, set as primes as a textbook sets them
// (B' -> B′, B'' -> B″, B''' -> B‴), unless a letter follows (an apostrophe inside a word, as
// in "Newton's", stays). Advances i past the run; returns "" (i unchanged) when it is no prime.
std::string primes(std::string_view s, std::size_t& i) {
  std::size_t end = i;
  while (end < s.size() && s[end] == '\'') ++end;
  if (end == i || (end < s.size() && std::isalpha(static_cast<unsigned char>(s[end])))) return {};
  std::size_t n = end - i;
  i = end;
  std::string out;
  for (; n >= 3; n -= 3) out += "\u2034";
  if (n == 2) out += "\u2033";
  if (n == 1) out += "\u2032";
  return out;
}

// The primes after a letter just pushed, in the letter's style (B' -> B′ in B's italic).
void pushPrimes(std::vector<TextSpan>& spans, std::string_view s, std::size_t& i) {
  if (spans.empty()) return;
  std::string p = primes(s, i);
  if (p.empty()) return;
  const TextSpan& letter = spans.back();
  push(spans, std::move(p), letter.script, letter.bold, letter.italic, letter.serif);
}

bool isDegree(std::string_view units) {
  return units == "deg" || units == "\u00b0";
}

// Upright text as ISO 80000 sets units (quantityText): "m/s^2" with the 2 a superscript, "N*m"
// as N·m, "deg" as °; other characters as written.
void pushUpright(std::vector<TextSpan>& spans, std::string_view units, Script script) {
  if (isDegree(units)) {
    push(spans, "\u00b0", script, false, false);
    return;
  }
  std::size_t i = 0;
  while (i < units.size()) {
    const char c = units[i];
    if (opensScript(c, true)) {
      ++i;
      const std::string_view arg = scriptArgument(units, i);
      push(spans, std::string(arg), Script::Superscript, false, false);
    } else if (c == '*') {
      ++i;
      push(spans, "\u00b7", script, false, false);  // N*m -> N·m
    } else {
      push(spans, std::string(utf8Char(units, i)), script, false, false);
    }
  }
}

// A unit after a number: the spaces between them become one thin space (none before °), as
// between the number and the unit of a generated quantity.
void separateFromNumber(std::vector<TextSpan>& spans, std::string_view units, Script script) {
  if (spans.empty() || spans.back().script != script || spans.back().italic) return;
  std::string& t = spans.back().text;
  std::size_t end = t.size();
  while (end > 0 && t[end - 1] == ' ') --end;
  if (end == 0 || !std::isdigit(static_cast<unsigned char>(t[end - 1]))) return;
  t.resize(end);
  if (!isDegree(units)) t += kThinSpace;
}

// "upright text" at s[i] (the opening quote): the text up to the closing quote (or the end),
// set upright; after a number, as its unit.
void pushQuoted(std::vector<TextSpan>& spans, std::string_view s, std::size_t& i, Script script) {
  const MarkupExtent quoted = quotedTextExtent(s, i);
  const std::string_view inner = s.substr(quoted.begin, quoted.end - quoted.begin);
  i = quoted.next;
  separateFromNumber(spans, inner, script);
  pushUpright(spans, inner, script);
}

// Subscript or superscript text. A Greek name is its letter (italic); otherwise names of
// frames and points ("IB", "OP", "A") are italic letter by letter, a lower-case word of several
// letters ("max") is upright, digits and signs are upright; "quoted" text is upright.
void pushScript(std::vector<TextSpan>& spans, std::string_view arg, Script script) {
  const auto it = greek().find(arg);
  if (it != greek().end()) {
    push(spans, it->second, script, false, isVariable(arg));
    return;
  }
  std::size_t i = 0;
  while (i < arg.size()) {
    const auto c = static_cast<unsigned char>(arg[i]);
    if (opensQuotedText(arg[i])) {
      pushQuoted(spans, arg, i, script);
    } else if (std::islower(c)) {
      const std::size_t start = i;
      while (i < arg.size() && std::islower(static_cast<unsigned char>(arg[i]))) ++i;
      const std::string_view word = arg.substr(start, i - start);
      push(spans, translate(word), script, false, isVariable(withoutDots(word)));
      pushPrimes(spans, arg, i);
    } else if (std::isupper(c)) {
      push(spans, std::string(1, arg[i++]), script, false, true);
      pushPrimes(spans, arg, i);
    } else {
      const std::string_view ch = utf8Char(arg, i);
      const bool greek_letter = isGreekLetterUtf8(ch);
      push(spans, std::string(ch), script, false, greek_letter);
      if (greek_letter) pushPrimes(spans, arg, i);
    }
  }
}

}  // namespace

std::vector<TextSpan> parseLabel(std::string_view s) {
  std::vector<TextSpan> spans;
  std::size_t i = 0;
  // Leading frame subscript: "_I r_OP".
  if (!s.empty() && s[0] == '_') {
    i = 1;
    pushScript(spans, scriptArgument(s, i), Script::Subscript);
    while (i < s.size() && s[i] == ' ') ++i;
  }
  while (i < s.size()) {
    const char c = s[i];
    if (opensScript(c, false)) {
      ++i;
      pushScript(spans, scriptArgument(s, i), c == '_' ? Script::Subscript : Script::Superscript);
      continue;
    }
    if (opensQuotedText(c)) {
      pushQuoted(spans, s, i, Script::Normal);
      continue;
    }
    if (std::isalpha(static_cast<unsigned char>(c))) {
      const std::size_t start = i;
      while (i < s.size() && std::isalpha(static_cast<unsigned char>(s[i]))) ++i;
      const std::string_view word = s.substr(start, i - start);
      const std::string_view base = withoutDots(word);
      push(spans, translate(word), Script::Normal, isVectorSymbol(base), isVariable(base));
      pushPrimes(spans, s, i);
      continue;
    }
    const std::string_view ch = utf8Char(s, i);
    const bool greek_letter = isGreekLetterUtf8(ch);
    push(spans, std::string(ch), Script::Normal, false, greek_letter);
    if (greek_letter) pushPrimes(spans, s, i);
  }
  return spans;
}

std::vector<TextSpan> mathSymbol(std::string_view name, std::string_view sub, bool bold) {
  std::vector<TextSpan> s;
  const std::u32string cps = decodeUtf8(name);
  push(s, std::string(name), Script::Normal, bold, cps.size() == 1 && isLetterSymbol(cps[0]));
  // The subscript names things ("F_A" + "B" -> FAB): markup signs go, letters are names.
  std::string flat;
  for (const char c : sub)
    if (c != '_' && c != '^' && c != '{' && c != '}') flat += c;
  pushScript(s, flat, Script::Subscript);
  return s;
}

NameParts nameParts(std::string_view name) {
  std::string n;
  for (const char c : name)
    if (c != '{' && c != '}') n += c;
  NameParts parts;
  const std::size_t us = n.find('_');
  if (us != std::string::npos && us > 0) {
    parts.stem = n.substr(0, us);
    for (const char c : n.substr(us + 1))
      if (c != '_') parts.index += c;
  } else {
    std::size_t k = n.size();
    while (k > 0 && std::isdigit(static_cast<unsigned char>(n[k - 1]))) --k;
    parts.stem = n.substr(0, k == 0 ? n.size() : k);
    if (k > 0) parts.index = n.substr(k);
  }
  const bool word = parts.stem.size() > 1 && greek().find(parts.stem) == greek().end() &&
                    std::all_of(parts.stem.begin(), parts.stem.end(), [](char c) {
                      return std::islower(static_cast<unsigned char>(c)) != 0;
                    });
  if (word && !parts.index.empty()) parts = {parts.index, ""};
  return parts;
}

std::vector<TextSpan> namedSymbol(std::string_view symbol, const std::vector<std::string>& names,
                                  bool bold) {
  std::vector<TextSpan> s = mathSymbol(symbol, "", bold);
  for (const std::string& name : names) {
    const NameParts parts = nameParts(name);
    std::string stem;
    for (const char c : parts.stem)
      if (c != '^') stem += c;
    pushScript(s, stem, Script::Subscript);
    pushScript(s, parts.index, Script::Subsubscript);
  }
  return s;
}

std::vector<TextSpan> unitText(std::string_view units) {
  std::string written;
  for (const char c : units) written += c == ' ' ? '*' : c;  // "N m" -> N·m
  std::vector<TextSpan> spans;
  pushUpright(spans, written, Script::Normal);
  return spans;
}

std::vector<TextSpan> legendText(std::string_view text) {
  std::vector<TextSpan> spans;
  const std::u32string cps = decodeUtf8(text);
  // Byte offsets of the code points, to cut the UTF-8 text.
  std::vector<std::size_t> at;
  for (std::size_t i = 0; i < text.size();) {
    at.push_back(i);
    utf8Char(text, i);
  }
  at.push_back(text.size());
  const auto letter = [&](std::size_t k) { return k < cps.size() && isLetterSymbol(cps[k]); };
  for (std::size_t k = 0; k < cps.size(); ++k) {
    const bool lone = letter(k) && (k == 0 || !letter(k - 1)) && !letter(k + 1);
    const std::string ch(text.substr(at[k], at[k + 1] - at[k]));
    if (lone)
      push(spans, ch, Script::Normal, true, true, true);
    else
      push(spans, ch, Script::Normal, false, false, false);
  }
  return spans;
}

std::vector<TextSpan> quantityText(std::string_view number, std::string_view units) {
  std::vector<TextSpan> spans;
  push(spans, std::string(number), Script::Normal, false, false);
  if (units.empty()) return spans;
  if (!isDegree(units)) push(spans, kThinSpace, Script::Normal, false, false);
  pushUpright(spans, units, Script::Normal);
  return spans;
}

std::string plainText(const std::vector<TextSpan>& spans) {
  std::string out;
  Script previous = Script::Normal;
  for (const TextSpan& s : spans) {
    // One '_' or '^' for a script however its letters are set (italic names, upright digits).
    if (s.script != previous && s.script == Script::Subscript && previous != Script::Subsubscript)
      out += "_";
    if (s.script != previous && s.script == Script::Subsubscript) out += "_";
    if (s.script != previous && s.script == Script::Superscript) out += "^";
    previous = s.script;
    out += s.text;
  }
  return out;
}

}  // namespace kinviz::render
