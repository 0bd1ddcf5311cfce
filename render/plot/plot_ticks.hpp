#pragma once
// Tick selection for plot axes: nice numbers (1, 2 or 5 times a power of ten, nice_numbers.hpp),
// an axis range that covers the data and starts and ends on a tick, 4 to 8 ticks, and labels
// written from the integer tick index so that no floating-point noise shows (0.3, never
// 0.30000000000000004).

#include <string>
#include <vector>

namespace kinviz::render {

struct AxisTicks {
  double lo = 0, hi = 1;  ///< the axis range: the first and last tick
  double step = 1;        ///< distance between ticks: m * 10^exponent, m in {1, 2, 5}
  int exponent = 0;
  std::vector<double> values;       ///< lo, lo + step, ..., hi
  std::vector<std::string> labels;  ///< one per value
};

/// Ticks for data in [lo, hi] (lo <= hi, finite): the smallest nice step that needs at most
/// max_ticks ticks (at least 2); with the default 8 that gives 4 to 8 ticks. A range that is one
/// value (or only rounding noise wide) is widened around it first: +-1 around 0, else +-10% of the
/// value. Throws std::invalid_argument for non-finite input or lo > hi.
AxisTicks niceTicks(double lo, double hi, int max_ticks = 8);

/// The label of `index * step` for step = mantissa * 10^exponent: fixed notation with the
/// decimals of the step, the same on every tick of an axis ("0.0", "0.5", "1.0"; "200"), or
/// scientific ("1.5e-06", "2e+07") when the values are very large or very small. Zero never
/// has a sign.
std::string tickLabel(long index, int mantissa, int exponent, double largest_magnitude);

}  // namespace kinviz::render
