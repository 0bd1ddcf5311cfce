#pragma once
// Tick selection for plot axes: nice numbers (1, 2 or 5 times a power of ten, nice_numbers.hpp),
// an axis range that covers the data and starts and ends on a tick, 4 to 8 ticks, and labels
// written from the integer tick index so that no floating-point noise shows (0.3, never
// 0.30000000000000004). An axis of angles takes the same rule on its own ladder: in degrees
// multiples of 90, 45 or 30 (15, 10, ... over a small span), in radians multiples of pi/2
// labelled pi/2, pi, 3pi/2, 2pi when the data span a few of them.

#include <string>
#include <vector>

#include "render/plot/nice_numbers.hpp"

namespace kinviz::render {

struct AxisTicks {
  double lo = 0, hi = 1;  ///< the axis range: the first and last tick (or the exact range)
  double step = 1;        ///< distance between ticks: a rung of `scale` times tickUnit(scale)
  int exponent = 0;       ///< the rung's power of ten
  TickScale scale = TickScale::Decimal;
  std::vector<double> values;       ///< lo, lo + step, ..., hi
  std::vector<std::string> labels;  ///< one per value
};

/// Ticks for data in [lo, hi] (lo <= hi, finite) on the ladder of `scale`: the smallest step
/// that needs at most max_ticks ticks (at least 2); with the default 8 that gives 4 to 8 ticks.
/// A range that is one value (or only rounding noise wide) is widened around it first: +-1
/// around 0, else +-10% of the value. Throws std::invalid_argument for non-finite input or
/// lo > hi.
AxisTicks niceTicks(double lo, double hi, int max_ticks = 8, TickScale scale = TickScale::Decimal);

/// Ticks of an axis that spans exactly [lo, hi] (a time axis, an x axis, a range the author
/// chose): lo and hi are the axis's ends, the ticks the densest nice ones inside it (within
/// 1e-9 of a step) that number at most max_ticks and at least 2. The covering ticks of
/// niceTicks when lo == hi or no choice has 2 inside.
AxisTicks exactTicks(double lo, double hi, int max_ticks, TickScale scale = TickScale::Decimal);

/// The ladder of an axis whose values are in `unit` over [lo, hi]: Degrees for "°", HalfPi for
/// "rad" when at least three multiples of pi/2 lie in [lo, hi] (within 1e-9 of pi/2) and, for
/// an axis that ends on the ticks covering the data (`covering`), the multiples of pi/2 around
/// [lo, hi] span at most 1.5 times hi - lo (so that -1.6..1.6 rad does not take an axis from
/// -pi to pi); Decimal otherwise.
TickScale tickScaleFor(const std::string& unit, double lo, double hi, bool covering);

/// The label of `index * step` for step = mantissa * 10^exponent: fixed notation with the
/// decimals of the step, the same on every tick of an axis ("0.0", "0.5", "1.0"; "200"), or
/// scientific ("1.5e-06", "2e+07") when the values are very large or very small. Zero never
/// has a sign.
std::string tickLabel(long index, int mantissa, int exponent, double largest_magnitude);

/// The label of `halves` times pi/2: "0", "π/2", "π", "3π/2", "2π", "-π/2", "-π" (UTF-8 π).
std::string halfPiLabel(long halves);

}  // namespace kinviz::render
