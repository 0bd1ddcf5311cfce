#pragma once
// Nice numbers: the ladder 1, 2, 5, 10, 20, 50, ... (1, 2 or 5 times a power of ten), in its
// two uses: the rung nearest a raw value (a grid's spacing, niceStep) and the smallest rung
// whose multiples cover a range in few enough steps (an axis's ticks, niceCover). A rung is
// held as its integer mantissa and exponent, so that its multiples are computed from integers
// (niceMultiple) and can be written without floating-point noise (plot_ticks.hpp).
//
// An axis of angles climbs a ladder of its own with the same rule (TickScale): degrees take
// the decimal rungs below 10 and then 10, 15, 30, 45, 90, 180, 360, 720, 1800, ...; radians
// count in units of pi/2 with the rungs 1, 2, 4, 8, 20, 40, ... (pi/2, pi, 2 pi, 4 pi, 10 pi).

namespace kinviz::render {

/// The mantissas of the rungs in one decade, smallest first.
inline constexpr int kNiceMantissas[3] = {1, 2, 5};

/// A rung of the ladder: mantissa * 10^exponent (times the unit of its TickScale).
struct NiceNumber {
  int mantissa = 1;
  int exponent = 0;
};

/// The ladder an axis's ticks climb.
enum class TickScale {
  Decimal,  ///< 1, 2, 5 times a power of ten
  Degrees,  ///< decimal below 10, then 10, 15, 30, 45, 90, 180, then 360 times 1, 2, 5, 10, ...
  HalfPi,   ///< in units of pi/2: 1, 2 (pi), then 4 (2 pi) times 1, 2, 5, 10, ...
};

/// The unit a scale's rungs count: pi/2 for HalfPi, else 1.
double tickUnit(TickScale scale);

/// The rung after `rung` on the ladder of `scale`.
NiceNumber nextRung(TickScale scale, NiceNumber rung);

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

/// The smallest rung of `scale` whose multiples (times tickUnit(scale)) from one at or below lo
/// to one at or above hi (each within 1e-9 of a step) number at most max_count, searched upwards
/// from a tenth of the power of ten at or below (hi - lo) / max_count (from the ladder's first
/// rung, pi/2, for HalfPi; from at most 1 for Degrees). Needs finite lo < hi and max_count >= 2.
NiceCover niceCover(double lo, double hi, int max_count, TickScale scale = TickScale::Decimal);

}  // namespace kinviz::render
