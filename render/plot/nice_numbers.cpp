#include "render/plot/nice_numbers.hpp"

#include <cmath>
#include <cstdlib>

namespace kinviz::render {

namespace {

// 10^e by repeated multiplication (exact up to 10^22), the reciprocal for negative e.
double pow10(int e) {
  double p = 1.0;
  for (int k = 0; k < std::abs(e); ++k) p *= 10.0;
  return e >= 0 ? p : 1.0 / p;
}

}  // namespace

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

NiceCover niceCover(double lo, double hi, int max_count) {
  const int e0 = int(std::floor(std::log10((hi - lo) / max_count))) - 1;
  for (int e = e0;; ++e) {
    for (int m : kNiceMantissas) {
      const double step = niceMultiple(1, m, e);
      const long first = long(std::floor(lo / step + 1e-9));
      const long last = long(std::ceil(hi / step - 1e-9));
      if (last - first + 1 > max_count) continue;
      return {{m, e}, first, last};
    }
  }
}

}  // namespace kinviz::render
