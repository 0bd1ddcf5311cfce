#include "app/cli/time_list.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "app/cli/args.hpp"
#include "app/cli/message_number.hpp"

namespace kinviz {

namespace {

// A whole-string finite number, or throws naming the option and the piece.
double number(const std::string& piece, const std::string& option, const std::string& what) {
  const char* begin = piece.c_str();
  char* end = nullptr;
  const double v = std::strtod(begin, &end);
  if (piece.empty() || end != begin + piece.size() || !std::isfinite(v))
    throw UsageError("option --" + option + ": " + what + " '" + piece +
                     "' is not a number, expected A:B:STEP or T1,T2,...");
  return v;
}

std::string tooMany(const std::string& option, double n) {
  std::ostringstream s;
  s << "option --" << option << ": " << messageNumber(n) << " instants is more than the limit of "
    << kMaxInstants << " (docs/limits.md), expected a larger step or a shorter range";
  return s.str();
}

}  // namespace

std::vector<double> parseTimeList(const std::string& text, const std::string& option) {
  std::vector<double> out;
  if (text.find(':') != std::string::npos) {
    std::vector<std::string> parts;
    std::stringstream ss(text);
    std::string part;
    while (std::getline(ss, part, ':')) parts.push_back(part);
    if (parts.size() != 3 || text.back() == ':')
      throw UsageError("option --" + option + ": '" + text +
                       "' is not a range, expected A:B:STEP (start, end, step in seconds)");
    const double a = number(parts[0], option, "start");
    const double b = number(parts[1], option, "end");
    const double step = number(parts[2], option, "step");
    if (!(step > 0.0))
      throw UsageError("option --" + option + ": step " + parts[2] +
                       " is not positive, expected a step > 0 seconds");
    if (b < a)
      throw UsageError("option --" + option + ": end " + parts[1] + " is before start " + parts[0] +
                       ", expected A <= B");
    const double span = (b - a) / step;
    if (!(span + 1.0 <= double(kMaxInstants))) throw UsageError(tooMany(option, span + 1.0));
    const long n = long(std::floor(span + 1e-9)) + 1;
    out.reserve(std::size_t(n));
    for (long k = 0; k < n; ++k) out.push_back(std::min(b, a + double(k) * step));
    return out;
  }
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    out.push_back(number(item, option, "time"));
    if (long(out.size()) > kMaxInstants) throw UsageError(tooMany(option, double(out.size())));
  }
  if (out.empty() || text.back() == ',')
    throw UsageError("option --" + option + ": '" + text +
                     "' has an empty time, expected A:B:STEP or T1,T2,...");
  return out;
}

std::vector<double> evenTimes(double from, double to, int samples) {
  std::vector<double> out(static_cast<std::size_t>(samples));
  for (int k = 0; k < samples; ++k)
    out[std::size_t(k)] = k == samples - 1 ? to : from + (to - from) * k / (samples - 1);
  return out;
}

}  // namespace kinviz
