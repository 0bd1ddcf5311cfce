#pragma once
// Nice numbers: the ladder 1, 2, 5, 10, 20, 50, ... (1, 2 or 5 times a power of ten), in its
// two uses: the rung nearest a raw value (a grid's spacing, niceStep) and the smallest rung
// whose multiples cover a range in few enough steps (an axis's ticks, niceCover). A rung is
// held as its integer mantissa and exponent, so that its multiples are computed from integers
// (niceMultiple) and can be written without floating-point noise (plot_ticks.hpp).

namespace kinviz::render {

/// The mantissas of the rungs in one decade, smallest first.
inline constexpr int kNiceMantissas[3] = {1, 2, 5};

/// A rung of the ladder: mantissa * 10^exponent, mantissa one of kNiceMantissas.
struct NiceNumber {
  int mantissa = 1;
  int exponent = 0;
};

/// index * mantissa * 10^exponent as exactly as a double holds it: the integer index * mantissa
/// times 10^exponent, or divided by 10^-exponent when the exponent is negative.
double niceMultiple(long index, int mantissa, int exponent);

/// The nice number nearest raw (raw > 0): 1, 2, 5 or 10 times the power of ten at or below raw,
/// choosing at the midpoints 1.5, 3.5 and 7.5 of raw's mantissa.
double niceStep(double raw);

/// A rung and the indices of its first and last multiples around a range.
struct NiceCover {
  NiceNumber step;
  long first = 0;  ///< first * step <= lo
  long last = 0;   ///< last * step >= hi
};

/// The smallest rung whose multiples from one at or below lo to one at or above hi (each within
/// 1e-9 of a step) number at most max_count, searched upwards from a tenth of the power of ten at
/// or below (hi - lo) / max_count. Needs finite lo < hi and max_count >= 2.
NiceCover niceCover(double lo, double hi, int max_count);

}  // namespace kinviz::render
