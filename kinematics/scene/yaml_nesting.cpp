#include "kinematics/scene/yaml_nesting.hpp"

#include <algorithm>
#include <vector>

namespace kinviz {

namespace {

// Whether a line (without its comment) ends in a block scalar indicator: "key: |", "- >-",
// "text: |2+".
bool opensBlockScalar(std::string_view line) {
  std::size_t end = line.size();
  while (end > 0 && (line[end - 1] == ' ' || line[end - 1] == '\t' || line[end - 1] == '\r')) --end;
  while (end > 0 && (line[end - 1] == '+' || line[end - 1] == '-' ||
                     (line[end - 1] >= '0' && line[end - 1] <= '9')))
    --end;
  if (end == 0 || (line[end - 1] != '|' && line[end - 1] != '>')) return false;
  return end == 1 || line[end - 2] == ' ' || line[end - 2] == '\t';
}

}  // namespace

std::optional<TextPosition> findExcessNesting(std::string_view yaml, int limit) {
  std::vector<std::size_t> block;  // indentation (0-based columns) of the open block levels
  int flow = 0;                    // open [ and { brackets
  char quote = 0;                  // a quoted scalar open across lines: ' or "
  long scalar_indent = -1;         // inside a block scalar: deeper lines are its text
  int line_no = 0;
  std::size_t pos = 0;
  while (pos < yaml.size()) {
    std::size_t end = yaml.find('\n', pos);
    if (end == std::string_view::npos) end = yaml.size();
    const std::string_view line = yaml.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    std::size_t indent = 0;
    while (indent < line.size() && line[indent] == ' ') ++indent;
    const bool blank = indent == line.size() || line[indent] == '#' || line[indent] == '\r';
    if (scalar_indent >= 0) {
      if (blank || long(indent) > scalar_indent) continue;
      scalar_indent = -1;
    }
    if (blank && quote == 0) continue;
    std::size_t i = 0;
    if (quote == 0 && flow == 0) {
      while (!block.empty() && block.back() > indent) block.pop_back();
      if (block.empty() || block.back() < indent) block.push_back(indent);
      i = indent;
      // Compact nested lists and complex keys: "- - - x", "? - x".
      while (i < line.size() && (line[i] == '-' || line[i] == '?') &&
             (i + 1 == line.size() || line[i + 1] == ' ')) {
        ++i;
        while (i < line.size() && line[i] == ' ') ++i;
        if (i < line.size() && line[i] != '#') block.push_back(i);
        if (int(block.size()) > limit) return TextPosition{line_no, int(i) + 1};
      }
      if (int(block.size()) > limit)
        return TextPosition{line_no, int(std::min(i, line.size())) + 1};
    }
    const std::size_t content_start = i;
    std::size_t content_end = line.size();
    for (; i < line.size(); ++i) {
      const char c = line[i];
      if (quote != 0) {
        if (quote == '"' && c == '\\') {
          ++i;
        } else if (c == quote) {
          if (quote == '\'' && i + 1 < line.size() && line[i + 1] == '\'') {
            ++i;
          } else {
            quote = 0;
          }
        }
        continue;
      }
      const char before = i == 0 ? ' ' : line[i - 1];
      if (c == '#' && (before == ' ' || before == '\t' || i == content_start)) {
        content_end = i;
        break;
      }
      // A quote opens a quoted scalar only where a scalar starts ("it's" is plain text).
      if ((c == '"' || c == '\'') && (i == content_start || before == ' ' || before == ',' ||
                                      before == '[' || before == '{' || before == ':')) {
        quote = c;
        continue;
      }
      if (c == '[' || c == '{') {
        ++flow;
        if (int(block.size()) + flow > limit) return TextPosition{line_no, int(i) + 1};
      } else if ((c == ']' || c == '}') && flow > 0) {
        --flow;
      }
    }
    if (quote == 0 && flow == 0 && opensBlockScalar(line.substr(0, content_end)))
      scalar_indent = long(indent);
  }
  return std::nullopt;
}

TextPosition clampToText(std::string_view text, TextPosition position) {
  std::vector<std::size_t> starts = {0};
  for (std::size_t i = 0; i < text.size(); ++i)
    if (text[i] == '\n' && i + 1 < text.size()) starts.push_back(i + 1);
  const int lines = int(starts.size());
  TextPosition out;
  out.line = std::clamp(position.line, 1, lines);
  const std::size_t from = starts[std::size_t(out.line - 1)];
  std::size_t to = text.find('\n', from);
  if (to == std::string_view::npos) to = text.size();
  if (to > from && text[to - 1] == '\r') --to;
  out.column = std::clamp(position.column, 1, std::max(1, int(to - from)));
  return out;
}

}  // namespace kinviz
