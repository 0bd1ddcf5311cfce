#include "app/args.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <sstream>

#include "kinematics/did_you_mean.hpp"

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
    // Short aliases used by the commands: -o for --output.
    if (w == "-o") name = "o";
    const auto it = specs_.find(name);
    if (it == specs_.end()) {
      throw UsageError("unknown option '" + w + "'" + didYouMean(name, order_));
    }
    if (!it->second.takes_value) {
      if (inline_value) throw UsageError("option --" + name + " takes no value");
      values_[name].push_back("");
      continue;
    }
    std::string value;
    if (inline_value) {
      value = *inline_value;
    } else {
      if (i + 1 >= words.size()) throw UsageError("option --" + name + " needs a value");
      value = words[++i];
    }
    if (!it->second.repeatable) values_[name].clear();
    values_[name].push_back(value);
  }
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
  double out = 0.0;
  const auto [ptr, ec] = std::from_chars(v->data(), v->data() + v->size(), out);
  if (ec != std::errc() || ptr != v->data() + v->size() || !std::isfinite(out))
    throw UsageError("option --" + name + " needs a number, got '" + *v + "'");
  return out;
}

std::optional<int> Args::integer(const std::string& name) const {
  const auto v = get(name);
  if (!v) return std::nullopt;
  int out = 0;
  const auto [ptr, ec] = std::from_chars(v->data(), v->data() + v->size(), out);
  if (ec != std::errc() || ptr != v->data() + v->size())
    throw UsageError("option --" + name + " needs a whole number, got '" + *v + "'");
  return out;
}

std::string Args::help() const {
  std::ostringstream os;
  os << "usage: " << usage_ << "\n";
  for (const auto& name : order_) {
    const Spec& s = specs_.at(name);
    std::string left = (name.size() == 1 ? "-" : "--") + name;
    if (s.takes_value) left += " VALUE";
    os << "  " << left << std::string(left.size() < 22 ? 22 - left.size() : 1, ' ') << s.help
       << "\n";
  }
  return os.str();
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
    throw UsageError("option --" + option + " needs WIDTHxHEIGHT, e.g. 1920x1080, got '" + text +
                     "'");
  if (w < 1 || h < 1 || w > 8192 || h > 8192)
    throw UsageError("option --" + option + ": size " + text + " is outside 1x1 .. 8192x8192");
  return {w, h};
}

}  // namespace kinviz
