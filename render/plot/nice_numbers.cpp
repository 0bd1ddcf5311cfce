#include "render/plot/nice_numbers.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numbers>

namespace kinviz::render {

namespace {

// 10^e by repeated multiplication (exact up to 10^22), the reciprocal for negative e.
double pow10(int e) {
  double p = 1.0;
  for (int k = 0; k < std::abs(e); ++k) p *= 10.0;
  return e >= 0 ? p : 1.0 / p;
}

// The decimal ladder: 1 -> 2 -> 5 -> 10.
NiceNumber nextDecimal(NiceNumber r) {
  if (r.mantissa == 1) return {2, r.exponent};
  if (r.mantissa == 2) return {5, r.exponent};
  return {1, r.exponent + 1};
}

// 18 -> 36 -> 72 -> 180 (times a power of ten): 180, 360, 720, 1800, ... for degrees.
NiceNumber nextOf18(NiceNumber r) {
  if (r.mantissa == 18) return {36, r.exponent};
  if (r.mantissa == 36) return {72, r.exponent};
  return {18, r.exponent + 1};
}

}  // namespace

double tickUnit(TickScale scale) {
  return scale == TickScale::HalfPi ? 0.5 * std::numbers::pi : 1.0;
}

NiceNumber nextRung(TickScale scale, NiceNumber r) {
  switch (scale) {
    case TickScale::Decimal:
      return nextDecimal(r);
    case TickScale::Degrees:
      // Decimal up to 10, then 15, 30, 45, 90, 180 and 360 * {1, 2, 5} * 10^k.
      if (r.exponent < 1 && r.mantissa != 15 && r.mantissa != 45) return nextDecimal(r);
      if (r.mantissa == 1 && r.exponent == 1) return {15, 0};
      if (r.mantissa == 15) return {3, 1};
      if (r.mantissa == 3) return {45, 0};
      if (r.mantissa == 45) return {9, 1};
      if (r.mantissa == 9) return {18, 1};
      return nextOf18(r);
    case TickScale::HalfPi:
      // In halves of pi: 1, 2, then 4 * {1, 2, 5} * 10^k.
      if (r.exponent == 0 && r.mantissa < 4) return {r.mantissa * 2, 0};
      if (r.mantissa == 4) return {8, r.exponent};
      if (r.mantissa == 8) return {2, r.exponent + 1};
      return {4, r.exponent};
  }
  return nextDecimal(r);
}

double niceMultiple(long index, int mantissa, int exponent) {
  const double n = double(index) * mantissa;
  return exponent >= 0 ? n * pow10(exponent) : n / pow10(-exponent);
}

double niceStep(double raw) {
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  const double m = raw / p;
  // Each rung of the decade up to the midpoint to the next one; after 5 comes 10.
  for (int k = 0; k < 3; ++k) {
    const int next = k + 1 < 3 ? kNiceMantissas[k + 1] : 10 * kNiceMantissas[0];
    if (m < 0.5 * double(kNiceMantissas[k] + next)) return double(kNiceMantissas[k]) * p;
  }
  return 10.0 * p;
}

NiceCover niceCover(double lo, double hi, int max_count, TickScale scale) {
  const double unit = tickUnit(scale);
  const int e0 = int(std::floor(std::log10((hi - lo) / max_count))) - 1;
  NiceNumber rung{1, scale == TickScale::HalfPi    ? 0
                     : scale == TickScale::Degrees ? std::min(e0, 0)
                                                   : e0};
  for (;; rung = nextRung(scale, rung)) {
    const double step = niceMultiple(1, rung.mantissa, rung.exponent) * unit;
    const long first = long(std::floor(lo / step + 1e-9));
    const long last = long(std::ceil(hi / step - 1e-9));
    if (last - first + 1 <= max_count) return {rung, first, last};
  }
}

}  // namespace kinviz::render
