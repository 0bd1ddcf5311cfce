#include "kinematics/multibody/scene_error.hpp"

#include <cmath>
#include <sstream>
#include <utility>

#include "kinematics/multibody/utf8_text.hpp"

namespace kinviz {

namespace {

// Control characters (a newline or NUL byte inside a quoted name) and bytes that are not UTF-8
// (raw binary in a scene file) written as escapes, so that every error is one line of valid
// UTF-8 text.
std::string oneLine(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  const char* hex = "0123456789abcdef";
  for (std::size_t i = 0; i < text.size();) {
    const char c = text[i];
    const auto u = static_cast<unsigned char>(c);
    const std::size_t n = utf8SequenceLength(text, i);
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (n == 0 || u < 0x20 || u == 0x7f) {
      out += "\\x";
      out += hex[u >> 4];
      out += hex[u & 15];
    } else {
      out.append(text, i, n);
      i += n;
      continue;
    }
    ++i;
  }
  return out;
}

// A message of at most about 2 KiB: longer ones (a text echoed whole) keep their start and end.
std::string bounded(std::string text) {
  constexpr std::size_t kKeep = 1000;
  if (text.size() <= 2 * kKeep + 100) return text;
  std::size_t head = kKeep, tail = text.size() - kKeep;
  while (head > 0 && (static_cast<unsigned char>(text[head]) & 0xC0) == 0x80) --head;
  while (tail < text.size() && (static_cast<unsigned char>(text[tail]) & 0xC0) == 0x80) ++tail;
  return text.substr(0, head) + " [... " + std::to_string(tail - head) + " bytes ...] " +
         text.substr(tail);
}

}  // namespace

SceneError::SceneError(std::string file, int line, int column, std::string message)
    : std::runtime_error(oneLine(file) + ":" + std::to_string(line) + ":" + std::to_string(column) +
                         ": " + oneLine(bounded(message))),
      file_(std::move(file)),
      line_(line),
      column_(column),
      message_(std::move(message)) {}

std::string numberWord(double x) {
  if (std::isnan(x)) return "not a number";
  std::ostringstream os;
  os << x;
  return os.str();
}

}  // namespace kinviz
