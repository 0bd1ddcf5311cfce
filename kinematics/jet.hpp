#pragma once
// Second-order forward-mode automatic differentiation in one variable (time).
// A Jet carries a value and its exact first and second derivatives: f, f', f''.

#include <cmath>

namespace kinviz {

/// f(t) with its exact first and second derivatives with respect to t at one instant.
struct Jet {
  double v = 0.0;  ///< value f
  double d = 0.0;  ///< first derivative f'
  double dd = 0.0; ///< second derivative f''

  static constexpr Jet constant(double c) { return {c, 0.0, 0.0}; }
  static constexpr Jet variable(double t) { return {t, 1.0, 0.0}; }
};

inline Jet operator+(Jet a, Jet b) { return {a.v + b.v, a.d + b.d, a.dd + b.dd}; }
inline Jet operator-(Jet a, Jet b) { return {a.v - b.v, a.d - b.d, a.dd - b.dd}; }
inline Jet operator-(Jet a) { return {-a.v, -a.d, -a.dd}; }
inline Jet operator*(Jet a, Jet b) {
  return {a.v * b.v, a.d * b.v + a.v * b.d, a.dd * b.v + 2.0 * a.d * b.d + a.v * b.dd};
}
inline Jet operator*(double s, Jet a) { return {s * a.v, s * a.d, s * a.dd}; }
inline Jet operator*(Jet a, double s) { return s * a; }

/// Chain rule for a scalar function g with g(u), g'(u), g''(u) known at u = a.v.
inline Jet chain(Jet a, double g, double g1, double g2) {
  return {g, g1 * a.d, g2 * a.d * a.d + g1 * a.dd};
}

inline Jet operator/(Jet a, Jet b) {
  // a * (1/b), with 1/u: (1/u)' = -1/u^2, (1/u)'' = 2/u^3.
  const double inv = 1.0 / b.v;
  return a * chain(b, inv, -inv * inv, 2.0 * inv * inv * inv);
}

}  // namespace kinviz
