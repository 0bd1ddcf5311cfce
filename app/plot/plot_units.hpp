#pragma once
// Angles on a plot in the unit the lecturer asks for: a quantity in radians (an angle, an
// angular rate, an angular acceleration) shown in degrees on request, per quantity
// ("coordinates.theta2.q:deg") or for all of them (--units deg), with the unit written as
// ISO 80000 writes it: °, °/s, °/s². The conversion is q * 180 / pi, exactly that double.

#include <optional>
#include <string>
#include <string_view>

namespace kinviz {

/// The unit angles are shown in.
enum class AngleUnit { Radian, Degree };

/// "deg" -> Degree, "rad" -> Radian, anything else nullopt.
std::optional<AngleUnit> parseAngleUnit(std::string_view text);

/// Whether a quantity in `unit` is an angle or an angular rate: "rad", "rad/s", "rad/s²".
bool isAngleUnit(const std::string& unit);

/// The unit of an angle quantity shown in `angles`: "rad" -> "°", "rad/s" -> "°/s",
/// "rad/s²" -> "°/s²" in degrees; `unit` itself in radians or when it is not an angle unit.
std::string shownAngleUnit(const std::string& unit, AngleUnit angles);

/// A value in radians (or rad/s, rad/s²) in degrees: v * 180 / pi, evaluated left to right.
double radiansToDegrees(double v);

}  // namespace kinviz
