#include "render/plot/plot_ticks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace kinviz::render {

std::string tickLabel(long index, int mantissa, int exponent, double largest_magnitude) {
  const long n = index * mantissa;
  const bool scientific = largest_magnitude >= 1e6 || largest_magnitude < 1e-4;
  if (n == 0 && (scientific || exponent >= 0)) return "0";
  const bool negative = n < 0;
  std::string digits = std::to_string(negative ? -n : n);
  std::string out = negative ? "-" : "";
  if (scientific) {
    const int e10 = exponent + int(digits.size()) - 1;
    std::string mant = digits.substr(0, 1);
    std::string rest = digits.substr(1);
    while (!rest.empty() && rest.back() == '0') rest.pop_back();
    if (!rest.empty()) mant += "." + rest;
    char buf[16];
    std::snprintf(buf, sizeof buf, "e%c%02d", e10 < 0 ? '-' : '+', std::abs(e10));
    return out + mant + buf;
  }
  if (exponent >= 0) return out + digits + std::string(std::size_t(exponent), '0');
  const std::size_t decimals = std::size_t(-exponent);
  if (digits.size() <= decimals) digits = std::string(decimals + 1 - digits.size(), '0') + digits;
  return out + digits.substr(0, digits.size() - decimals) + "." +
         digits.substr(digits.size() - decimals);
}

std::string halfPiLabel(long halves) {
  if (halves == 0) return "0";
  const std::string sign = halves < 0 ? "-" : "";
  const long n = std::abs(halves);
  if (n % 2 == 0) return sign + (n == 2 ? "" : std::to_string(n / 2)) + "\u03c0";
  return sign + (n == 1 ? "" : std::to_string(n)) + "\u03c0/2";
}

AxisTicks niceTicks(double lo, double hi, int max_ticks, TickScale scale) {
  if (!std::isfinite(lo) || !std::isfinite(hi) || lo > hi)
    throw std::invalid_argument("niceTicks: the range must be finite with lo <= hi");
  if (max_ticks < 2) max_ticks = 2;
  const double magnitude = std::max(std::abs(lo), std::abs(hi));
  if (hi - lo <= 1e-9 * magnitude || hi - lo < 1e-300) {
    const double mid = 0.5 * (lo + hi);
    const double pad = mid == 0.0 || std::abs(mid) < 1e-300 ? 1.0 : 0.1 * std::abs(mid);
    lo = mid - pad;
    hi = mid + pad;
  }
  const NiceCover cover = niceCover(lo, hi, max_ticks, scale);
  const int m = cover.step.mantissa, e = cover.step.exponent;
  const double unit = tickUnit(scale);
  AxisTicks t;
  t.scale = scale;
  t.step = niceMultiple(1, m, e) * unit;
  t.exponent = e;
  t.lo = niceMultiple(cover.first, m, e) * unit;
  t.hi = niceMultiple(cover.last, m, e) * unit;
  const double largest = std::max(std::abs(t.lo), std::abs(t.hi));
  for (long k = cover.first; k <= cover.last; ++k) {
    t.values.push_back(niceMultiple(k, m, e) * unit);
    t.labels.push_back(scale == TickScale::HalfPi ? halfPiLabel(long(niceMultiple(k, m, e)))
                                                  : tickLabel(k, m, e, largest));
  }
  return t;
}

AxisTicks exactTicks(double lo, double hi, int max_ticks, TickScale scale) {
  if (!(lo < hi)) return niceTicks(lo, hi, max_ticks, scale);
  // The covering ticks have up to two outside the range: ask for up to two more, and keep the
  // densest choice with at most max_ticks inside.
  for (int m = max_ticks + 2; m >= 2; --m) {
    const AxisTicks t = niceTicks(lo, hi, m, scale);
    AxisTicks inside = t;
    inside.values.clear();
    inside.labels.clear();
    for (std::size_t k = 0; k < t.values.size(); ++k) {
      if (t.values[k] < lo - 1e-9 * t.step || t.values[k] > hi + 1e-9 * t.step) continue;
      inside.values.push_back(t.values[k]);
      inside.labels.push_back(t.labels[k]);
    }
    inside.lo = lo;
    inside.hi = hi;
    if (int(inside.values.size()) <= max_ticks && inside.values.size() >= 2) return inside;
  }
  return niceTicks(lo, hi, max_ticks, scale);
}

TickScale tickScaleFor(const std::string& unit, double lo, double hi, bool covering) {
  if (unit == "\u00b0") return TickScale::Degrees;
  if (unit == "rad" && lo <= hi) {
    const double half_pi = tickUnit(TickScale::HalfPi);
    const double first = std::ceil(lo / half_pi - 1e-9), last = std::floor(hi / half_pi + 1e-9);
    const double below = std::floor(lo / half_pi + 1e-9), above = std::ceil(hi / half_pi - 1e-9);
    if (last - first + 1 >= 3 && (!covering || (above - below) * half_pi <= 1.5 * (hi - lo)))
      return TickScale::HalfPi;
  }
  return TickScale::Decimal;
}

}  // namespace kinviz::render
