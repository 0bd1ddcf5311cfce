#include "app/plot/plot_units.hpp"

#include <numbers>

namespace kinviz {

std::optional<AngleUnit> parseAngleUnit(std::string_view text) {
  if (text == "deg") return AngleUnit::Degree;
  if (text == "rad") return AngleUnit::Radian;
  return std::nullopt;
}

bool isAngleUnit(const std::string& unit) {
  return unit == "rad" || unit == "rad/s" || unit == "rad/s\u00b2";
}

std::string shownAngleUnit(const std::string& unit, AngleUnit angles) {
  if (angles == AngleUnit::Radian || !isAngleUnit(unit)) return unit;
  return "\u00b0" + unit.substr(3);
}

double radiansToDegrees(double v) {
  return v * 180.0 / std::numbers::pi;
}

}  // namespace kinviz
