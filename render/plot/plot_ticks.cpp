#include "render/plot/plot_ticks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "render/plot/nice_numbers.hpp"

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

AxisTicks niceTicks(double lo, double hi, int max_ticks) {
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
  const NiceCover cover = niceCover(lo, hi, max_ticks);
  const int m = cover.step.mantissa, e = cover.step.exponent;
  AxisTicks t;
  t.step = niceMultiple(1, m, e);
  t.exponent = e;
  t.lo = niceMultiple(cover.first, m, e);
  t.hi = niceMultiple(cover.last, m, e);
  const double largest = std::max(std::abs(t.lo), std::abs(t.hi));
  for (long k = cover.first; k <= cover.last; ++k) {
    t.values.push_back(niceMultiple(k, m, e));
    t.labels.push_back(tickLabel(k, m, e, largest));
  }
  return t;
}

}  // namespace kinviz::render
