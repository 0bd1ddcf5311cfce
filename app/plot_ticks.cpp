#include "app/plot_ticks.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace kinviz {

namespace {

double pow10(int e) {
  double p = 1.0;
  for (int k = 0; k < std::abs(e); ++k) p *= 10.0;
  return e >= 0 ? p : 1.0 / p;
}

// index * mantissa * 10^exponent as exactly as a double can hold it.
double tickValue(long index, int mantissa, int exponent) {
  const double n = double(index) * mantissa;
  return exponent >= 0 ? n * pow10(exponent) : n / pow10(-exponent);
}

}  // namespace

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
  const int e0 = int(std::floor(std::log10((hi - lo) / max_ticks))) - 1;
  static const int kMantissas[3] = {1, 2, 5};
  for (int e = e0;; ++e) {
    for (int m : kMantissas) {
      const double step = tickValue(1, m, e);
      const long first = long(std::floor(lo / step + 1e-9));
      const long last = long(std::ceil(hi / step - 1e-9));
      if (last - first + 1 > max_ticks) continue;
      AxisTicks t;
      t.step = step;
      t.exponent = e;
      t.lo = tickValue(first, m, e);
      t.hi = tickValue(last, m, e);
      const double largest = std::max(std::abs(t.lo), std::abs(t.hi));
      for (long k = first; k <= last; ++k) {
        t.values.push_back(tickValue(k, m, e));
        t.labels.push_back(tickLabel(k, m, e, largest));
      }
      return t;
    }
  }
}

}  // namespace kinviz
