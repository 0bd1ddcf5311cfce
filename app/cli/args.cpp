#include "app/cli/args.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <sstream>

#include "kinematics/motion/did_you_mean.hpp"

namespace kinviz {

Args& Args::option(const std::string& name, const std::string& help, bool repeatable) {
  order_.push_back(name);
  specs_[name] = {help, true, repeatable};
  return *this;
}

Args& Args::flag(const std::string& name, const std::string& help) {
  order_.push_back(name);
  specs_[name] = {help, false, false};
  return *this;
}

Args& Args::flagWithNumber(const std::string& name, const std::string& help) {
  order_.push_back(name);
  specs_[name] = {help, false, false, true};
  return *this;
}

void Args::parse(const std::vector<std::string>& words) {
  for (std::size_t i = 0; i < words.size(); ++i) {
    const std::string& w = words[i];
    if (w == "--help" || w == "-h") {
      help_ = true;
      continue;
    }
    if (w.size() < 2 || w[0] != '-' || (w.size() > 1 && (std::isdigit(w[1]) || w[1] == '.'))) {
      positional_.push_back(w);
      continue;
    }
    std::string name = w.substr(w.rfind('-', 1) == 1 ? 2 : 1);
    std::optional<std::string> inline_value;
    if (const auto eq = name.find('='); eq != std::string::npos) {
      inline_value = name.substr(eq + 1);
      name = name.substr(0, eq);
    }
    const auto it = specs_.find(name);
    if (it == specs_.end()) {
      const auto best = closestName(name, order_);
      throw UsageError("unknown option '" + w + "'" +
                       (best ? " (did you mean '" + optionSpelling(*best) + "'?)" : ""));
    }
    if (it->second.optional_number) {
      std::string value = inline_value.value_or("");
      const auto numeric = [](const std::string& v) {
        return !v.empty() && (std::isdigit(static_cast<unsigned char>(v[0])) || v[0] == '.');
      };
      if (!inline_value && i + 1 < words.size() && numeric(words[i + 1])) value = words[++i];
      values_[name] = {value};
      continue;
    }
    if (!it->second.takes_value) {
      if (inline_value) throw UsageError("option " + optionSpelling(name) + " takes no value");
      values_[name].push_back("");
      continue;
    }
    std::string value;
    if (inline_value) {
      value = *inline_value;
    } else {
      if (i + 1 >= words.size())
        throw UsageError("option " + optionSpelling(name) + " needs a value");
      value = words[++i];
    }
    if (!it->second.repeatable) values_[name].clear();
    values_[name].push_back(value);
  }
}

std::optional<Args::OptionKind> Args::optionKind(const std::string& name) const {
  const auto it = specs_.find(name);
  if (it == specs_.end()) return std::nullopt;
  return OptionKind{it->second.takes_value, it->second.repeatable, it->second.optional_number};
}

bool Args::has(const std::string& name) const {
  return values_.count(name) > 0;
}

std::optional<std::string> Args::get(const std::string& name) const {
  const auto it = values_.find(name);
  if (it == values_.end() || it->second.empty()) return std::nullopt;
  return it->second.back();
}

std::vector<std::string> Args::all(const std::string& name) const {
  const auto it = values_.find(name);
  return it == values_.end() ? std::vector<std::string>{} : it->second;
}

std::optional<double> Args::number(const std::string& name) const {
  const auto v = get(name);
  if (!v) return std::nullopt;
  const std::optional<double> out = parseDecimal(*v);
  if (!out)
    throw UsageError("option " + optionSpelling(name) + ": '" + *v +
                     "' is not a number, expected a decimal number such as 2, 0.5 or 1e-3");
  return out;
}

std::optional<double> Args::number(const std::string& name, double lo, double hi,
                                   bool lo_open) const {
  const std::optional<double> out = number(name);
  if (out && ((lo_open ? !(*out > lo) : !(*out >= lo)) || !(*out <= hi))) {
    std::ostringstream range;
    range << (lo_open ? "(" : "[") << lo << ", " << hi << "]";
    throw UsageError("option " + optionSpelling(name) + ": " + *get(name) +
                     " is out of range, expected a number in " + range.str() +
                     " (see docs/limits.md)");
  }
  return out;
}

std::optional<int> Args::integer(const std::string& name) const {
  const auto v = get(name);
  if (!v) return std::nullopt;
  int out = 0;
  const auto [ptr, ec] = std::from_chars(v->data(), v->data() + v->size(), out);
  if (v->empty() || ec != std::errc() || ptr != v->data() + v->size())
    throw UsageError("option " + optionSpelling(name) + ": '" + *v +
                     "' is not a whole number, expected digits such as 4");
  return out;
}

std::string Args::help() const {
  std::ostringstream os;
  os << "usage: " << usage_ << "\n";
  for (const auto& name : order_) {
    const Spec& s = specs_.at(name);
    std::string left = optionSpelling(name);
    if (s.takes_value) left += " VALUE";
    if (s.optional_number) left += " [N]";
    os << "  " << left << std::string(left.size() < 22 ? 22 - left.size() : 1, ' ') << s.help
       << "\n";
  }
  return os.str();
}

std::string Args::usageErrorLine(const std::string& message) const {
  // "kinviz figure SCENE ..." -> "kinviz figure".
  const std::size_t first = usage_.find(' ');
  const std::size_t second = first == std::string::npos ? first : usage_.find(' ', first + 1);
  const std::string command = usage_.substr(0, second);
  return "kinviz: " + message + " (" + command + " --help shows the usage)";
}

std::string optionSpelling(const std::string& name) {
  // -o as every Unix tool spells it; the axes are --x and --y as the docs write them (-x and
  // -y are accepted too).
  return (name == "o" ? "-" : "--") + name;
}

std::optional<double> parseDecimal(std::string_view text) {
  const auto digit = [&](std::size_t i) {
    return i < text.size() && text[i] >= '0' && text[i] <= '9';
  };
  std::size_t i = 0;
  if (i < text.size() && (text[i] == '+' || text[i] == '-')) ++i;
  std::size_t digits = 0;
  while (digit(i)) ++i, ++digits;
  if (i < text.size() && text[i] == '.') {
    ++i;
    while (digit(i)) ++i, ++digits;
  }
  if (digits == 0) return std::nullopt;
  if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    if (i < text.size() && (text[i] == '+' || text[i] == '-')) ++i;
    if (!digit(i)) return std::nullopt;
    while (digit(i)) ++i;
  }
  if (i != text.size()) return std::nullopt;
  const std::string_view body = text.front() == '+' ? text.substr(1) : text;
  double out = 0.0;
  const auto [ptr, ec] = std::from_chars(body.data(), body.data() + body.size(), out);
  if (ec != std::errc() || ptr != body.data() + body.size() || !std::isfinite(out))
    return std::nullopt;
  return out;
}

std::pair<int, int> parseSize(const std::string& text, const std::string& option) {
  const auto x = text.find('x');
  int w = 0, h = 0;
  bool ok = x != std::string::npos;
  if (ok) {
    const auto r1 = std::from_chars(text.data(), text.data() + x, w);
    const auto r2 = std::from_chars(text.data() + x + 1, text.data() + text.size(), h);
    ok = r1.ec == std::errc() && r1.ptr == text.data() + x && r2.ec == std::errc() &&
         r2.ptr == text.data() + text.size();
  }
  if (!ok)
    throw UsageError("option --" + option + ": '" + text +
                     "' is not a size, expected WIDTHxHEIGHT such as 1920x1080");
  if (w < 1 || h < 1 || w > 8192 || h > 8192)
    throw UsageError("option --" + option + ": size " + text +
                     " is out of range, expected 1x1 .. 8192x8192 (see docs/limits.md)");
  return {w, h};
}

}  // namespace kinviz
