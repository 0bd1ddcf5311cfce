#pragma once
// Second-order forward-mode automatic differentiation in one variable (time).
// A Jet carries a value and its exact first and second derivatives: f, f', f''.

#include <cmath>

namespace kinviz {

/// f(t) with its exact first and second derivatives with respect to t at one instant.
struct Jet {
  double v = 0.0;   ///< value f
  double d = 0.0;   ///< first derivative f'
  double dd = 0.0;  ///< second derivative f''

  static constexpr Jet constant(double c) { return {c, 0.0, 0.0}; }
  static constexpr Jet variable(double t) { return {t, 1.0, 0.0}; }
};

inline Jet operator+(Jet a, Jet b) {
  return {a.v + b.v, a.d + b.d, a.dd + b.dd};
}
inline Jet operator-(Jet a, Jet b) {
  return {a.v - b.v, a.d - b.d, a.dd - b.dd};
}
inline Jet operator-(Jet a) {
  return {-a.v, -a.d, -a.dd};
}
inline Jet operator*(Jet a, Jet b) {
  return {a.v * b.v, a.d * b.v + a.v * b.d, a.dd * b.v + 2.0 * a.d * b.d + a.v * b.dd};
}
inline Jet operator*(double s, Jet a) {
  return {s * a.v, s * a.d, s * a.dd};
}
inline Jet operator*(Jet a, double s) {
  return s * a;
}

/// Chain rule for a scalar function g with g(u), g'(u), g''(u) known at u = a.v.
inline Jet chain(Jet a, double g, double g1, double g2) {
  return {g, g1 * a.d, g2 * a.d * a.d + g1 * a.dd};
}

inline Jet operator/(Jet a, Jet b) {
  // a * (1/b), with 1/u: (1/u)' = -1/u^2, (1/u)'' = 2/u^3.
  const double inv = 1.0 / b.v;
  return a * chain(b, inv, -inv * inv, 2.0 * inv * inv * inv);
}

// ---------------------------------------------------------------------------------------------
// Elementary functions. Each applies the chain rule with g(u), g'(u), g''(u) in closed form.
// They follow IEEE arithmetic at singular points (e.g. sqrt at 0 gives infinite derivatives).

/// sin(a): (sin u)' = cos u, (sin u)'' = -sin u.
inline Jet sin(Jet a) {
  const double s = std::sin(a.v);
  return chain(a, s, std::cos(a.v), -s);
}

/// cos(a): (cos u)' = -sin u, (cos u)'' = -cos u.
inline Jet cos(Jet a) {
  const double c = std::cos(a.v);
  return chain(a, c, -std::sin(a.v), -c);
}

/// tan(a): (tan u)' = 1 + tan^2 u, (tan u)'' = 2 tan u (1 + tan^2 u).
inline Jet tan(Jet a) {
  const double t = std::tan(a.v);
  const double g1 = 1.0 + t * t;
  return chain(a, t, g1, 2.0 * t * g1);
}

/// exp(a): every derivative of exp u is exp u.
inline Jet exp(Jet a) {
  const double e = std::exp(a.v);
  return chain(a, e, e, e);
}

/// log(a), natural logarithm; needs a.v > 0: (log u)' = 1/u, (log u)'' = -1/u^2.
inline Jet log(Jet a) {
  const double inv = 1.0 / a.v;
  return chain(a, std::log(a.v), inv, -inv * inv);
}

/// sqrt(a); needs a.v >= 0, derivatives are infinite at 0: (sqrt u)' = 1/(2 sqrt u).
inline Jet sqrt(Jet a) {
  const double r = std::sqrt(a.v);
  const double g1 = 0.5 / r;
  return chain(a, r, g1, -0.5 * g1 / a.v);
}

/// atan(a): (atan u)' = 1/(1 + u^2), (atan u)'' = -2u/(1 + u^2)^2.
inline Jet atan(Jet a) {
  const double g1 = 1.0 / (1.0 + a.v * a.v);
  return chain(a, std::atan(a.v), g1, -2.0 * a.v * g1 * g1);
}

/// atan2(y, x), the angle of (x, y); derivatives need (x, y) != (0, 0).
inline Jet atan2(Jet y, Jet x) {
  // theta' = N / D with N = x y' - y x', D = x^2 + y^2; N' = x y'' - y x''.
  const double n = x.v * y.d - y.v * x.d;
  const double dn = x.v * y.dd - y.v * x.dd;
  const double den = x.v * x.v + y.v * y.v;
  const double dden = 2.0 * (x.v * x.d + y.v * y.d);
  return {std::atan2(y.v, x.v), n / den, (dn * den - n * dden) / (den * den)};
}

/// sinh(a): (sinh u)' = cosh u, (sinh u)'' = sinh u.
inline Jet sinh(Jet a) {
  const double s = std::sinh(a.v);
  return chain(a, s, std::cosh(a.v), s);
}

/// cosh(a): (cosh u)' = sinh u, (cosh u)'' = cosh u.
inline Jet cosh(Jet a) {
  const double c = std::cosh(a.v);
  return chain(a, c, std::sinh(a.v), c);
}

/// tanh(a): (tanh u)' = 1 - tanh^2 u, (tanh u)'' = -2 tanh u (1 - tanh^2 u).
inline Jet tanh(Jet a) {
  const double t = std::tanh(a.v);
  const double g1 = 1.0 - t * t;
  return chain(a, t, g1, -2.0 * t * g1);
}

}  // namespace kinviz
