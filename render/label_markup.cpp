#include "render/label_markup.hpp"

#include <cctype>
#include <map>

namespace kinviz::render {

namespace {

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

// One word: Greek name -> letter, trailing dot/ddot -> combining dots.
std::string translate(std::string_view word) {
  const char* accent = "";
  for (const auto& [suffix, mark] :
       {std::pair<std::string_view, const char*>{"ddot", "\u0308"}, {"dot", "\u0307"}}) {
    if (word.size() > suffix.size() && word.substr(word.size() - suffix.size()) == suffix) {
      word.remove_suffix(suffix.size());
      accent = mark;
      break;
    }
  }
  std::string out;
  const auto it = greek().find(word);
  out = it != greek().end() ? it->second : std::string(word);
  return out + accent;
}

void push(std::vector<TextSpan>& spans, std::string text, Script script, bool bold) {
  if (text.empty()) return;
  if (!spans.empty() && spans.back().script == script && spans.back().bold == bold) {
    spans.back().text += text;
    return;
  }
  TextSpan s;
  s.text = std::move(text);
  s.script = script;
  s.bold = bold;
  spans.push_back(std::move(s));
}

// Reads a script argument after '_' or '^': {group} or a run of letters/digits.
std::string_view scriptArgument(std::string_view s, std::size_t& i) {
  if (i < s.size() && s[i] == '{') {
    const std::size_t close = s.find('}', i);
    const std::size_t end = close == std::string_view::npos ? s.size() : close;
    const std::string_view arg = s.substr(i + 1, end - i - 1);
    i = close == std::string_view::npos ? s.size() : close + 1;
    return arg;
  }
  const std::size_t start = i;
  while (i < s.size() && (std::isalnum(static_cast<unsigned char>(s[i])) || s[i] == '\'' ||
                          static_cast<unsigned char>(s[i]) >= 0x80))
    ++i;
  return s.substr(start, i - start);
}

// Subscript text: Greek names inside are translated word by word ("IB" stays "IB").
std::string scriptText(std::string_view arg) {
  const auto it = greek().find(arg);
  return it != greek().end() ? it->second : std::string(arg);
}

}  // namespace

std::vector<TextSpan> parseLabel(std::string_view s) {
  std::vector<TextSpan> spans;
  std::size_t i = 0;
  // Leading frame subscript: "_I r_OP".
  if (!s.empty() && s[0] == '_') {
    i = 1;
    push(spans, scriptText(scriptArgument(s, i)), Script::Subscript, false);
    while (i < s.size() && s[i] == ' ') ++i;
  }
  while (i < s.size()) {
    const char c = s[i];
    if (c == '_' || c == '^') {
      ++i;
      push(spans, scriptText(scriptArgument(s, i)),
           c == '_' ? Script::Subscript : Script::Superscript, false);
      continue;
    }
    if (std::isalpha(static_cast<unsigned char>(c))) {
      const std::size_t start = i;
      while (i < s.size() && std::isalpha(static_cast<unsigned char>(s[i]))) ++i;
      const std::string_view word = s.substr(start, i - start);
      std::string_view base = word;
      for (std::string_view suffix : {"ddot", "dot"})
        if (base.size() > suffix.size() && base.substr(base.size() - suffix.size()) == suffix)
          base.remove_suffix(suffix.size());
      push(spans, translate(word), Script::Normal, isVectorSymbol(base));
      continue;
    }
    const std::size_t start = i;
    ++i;
    while (i < s.size() && (static_cast<unsigned char>(s[i]) & 0xC0) == 0x80) ++i;  // UTF-8
    push(spans, std::string(s.substr(start, i - start)), Script::Normal, false);
  }
  return spans;
}

std::string plainText(const std::vector<TextSpan>& spans) {
  std::string out;
  for (const TextSpan& s : spans) {
    if (s.script == Script::Subscript) out += "_";
    if (s.script == Script::Superscript) out += "^";
    out += s.text;
  }
  return out;
}

}  // namespace kinviz::render
