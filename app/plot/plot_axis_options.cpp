#include "app/plot/plot_axis_options.hpp"

#include <charconv>
#include <cmath>
#include <numbers>
#include <optional>
#include <string_view>

#include "kinematics/scene/figure/label_syntax.hpp"

namespace kinviz {

namespace {

// One end of a range: a decimal number, or [sign][decimal]pi[/whole number].
std::optional<double> rangeEnd(std::string_view text) {
  const std::size_t pi = text.find("pi");
  if (pi == std::string_view::npos) return parseDecimal(text);
  std::string_view factor = text.substr(0, pi), divisor = text.substr(pi + 2);
  double k = 1.0;
  if (factor == "-" || factor == "+") {
    k = factor == "-" ? -1.0 : 1.0;
  } else if (!factor.empty()) {
    const std::optional<double> f = parseDecimal(factor);
    if (!f) return std::nullopt;
    k = *f;
  }
  double n = 1.0;
  if (!divisor.empty()) {
    if (divisor.front() != '/') return std::nullopt;
    divisor.remove_prefix(1);
    long d = 0;
    const auto [ptr, ec] = std::from_chars(divisor.data(), divisor.data() + divisor.size(), d);
    if (divisor.empty() || ec != std::errc() || ptr != divisor.data() + divisor.size() || d <= 0)
      return std::nullopt;
    n = double(d);
  }
  const double v = k * std::numbers::pi / n;
  return std::isfinite(v) ? std::optional<double>(v) : std::nullopt;
}

std::string label(const Args& args, const std::string& name) {
  const std::string text = *args.get(name);
  if (const auto e = labelSyntaxError(text))
    throw UsageError("option --" + name + ": '" + text + "': " + e->message);
  return text;
}

}  // namespace

render::PlotRange parsePlotRange(const std::string& text, const std::string& option) {
  const std::size_t colon = text.find(':');
  const std::string expected =
      ", expected A:B with A < B (numbers such as -1.5:2, or multiples of pi such as -pi:pi or "
      "0:3pi/2)";
  if (colon == std::string::npos || text.find(':', colon + 1) != std::string::npos)
    throw UsageError("option --" + option + ": '" + text + "' is not a range" + expected);
  const std::optional<double> lo = rangeEnd(std::string_view(text).substr(0, colon));
  const std::optional<double> hi = rangeEnd(std::string_view(text).substr(colon + 1));
  if (!lo || !hi)
    throw UsageError("option --" + option + ": '" + text + "' is not a range" + expected);
  if (!(*lo < *hi))
    throw UsageError("option --" + option + ": '" + text + "' does not end after it starts" +
                     expected);
  return {*lo, *hi};
}

void declarePlotAxisOptions(Args& args, const std::string& prefix) {
  args.option(prefix + "units",
              "angles and angular rates in deg (°, °/s, °/s²) or rad (default); a quantity's "
              "own :deg or :rad suffix wins")
      .option(prefix + "xlabel", "the x axis label (label markup; \"\" for none)")
      .option(prefix + "ylabel", "the y axis label (label markup; \"\" for none)")
      .option(prefix + "xrange", "the x axis spans exactly A:B (e.g. 0:360, -pi:pi)")
      .option(prefix + "yrange", "the y axis spans exactly A:B");
}

PlotAxisOptions plotAxisOptions(const Args& args, const std::string& prefix) {
  PlotAxisOptions o;
  for (const char* name : {"units", "xlabel", "ylabel", "xrange", "yrange"})
    if (o.first_given.empty() && args.has(prefix + name)) o.first_given = prefix + name;
  if (const auto u = args.get(prefix + "units")) {
    const std::optional<AngleUnit> a = parseAngleUnit(*u);
    if (!a)
      throw UsageError("option --" + prefix + "units: '" + *u +
                       "' is not a unit of angles, expected deg or rad");
    o.angles = *a;
  }
  if (args.has(prefix + "xlabel")) o.x.label = label(args, prefix + "xlabel");
  if (args.has(prefix + "ylabel")) o.y.label = label(args, prefix + "ylabel");
  if (const auto r = args.get(prefix + "xrange")) o.x.range = parsePlotRange(*r, prefix + "xrange");
  if (const auto r = args.get(prefix + "yrange")) o.y.range = parsePlotRange(*r, prefix + "yrange");
  return o;
}

}  // namespace kinviz
