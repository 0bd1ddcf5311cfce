#pragma once
// Second-order forward-mode automatic differentiation in one variable (time).
// A Jet carries a value and its exact first and second derivatives: f, f', f''.

#include <cmath>
#include <limits>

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

/// Chain rule for a function with a singular point (g' or g'' infinite there), never forming
/// 0 * inf. An infinite g' with a moving argument (u' != 0) gives the one-sided +-inf
/// derivatives, the g'' term dominating the g' term in f''. An infinite g' with u' = 0 leaves
/// the derivatives undetermined by u', u'' (sqrt(t^2) has a kink at 0): they are reported as
/// +inf. A finite g' with an infinite g'' and u' = 0 has the finite limit, as for (t^2)^1.5 at 0.
inline Jet chainSingular(Jet a, double g, double g1, double g2) {
  if (std::isinf(g1)) {
    if (a.d == 0.0)
      return {g, std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
    const double s2 = g2 * a.d * a.d;
    const double s1 = a.dd == 0.0 ? 0.0 : g1 * a.dd;
    return {g, g1 * a.d, std::isinf(s2) ? s2 : s2 + s1};
  }
  const double s2 = a.d == 0.0 ? 0.0 : g2 * a.d * a.d;
  return {g, g1 * a.d, s2 + g1 * a.dd};
}

// ---------------------------------------------------------------------------------------------
// Elementary functions. Each applies the chain rule with g(u), g'(u), g''(u) in closed form.
// This is the one Jet library: the motion expressions (expression.hpp) evaluate with these
// very functions. At the singular points of sqrt, asin, acos, pow and atan2 they follow
// chainSingular (one-sided infinite derivatives, never NaN from 0 * inf); domain errors give
// IEEE non-finite values.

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

/// sqrt(a); needs a.v >= 0: (sqrt u)' = 1/(2 sqrt u), (sqrt u)'' = -1/(4 u sqrt u). At u = 0
/// the derivatives are infinite (chainSingular): sqrt(t) at 0 gives {0, +inf, -inf}.
inline Jet sqrt(Jet a) {
  const double u = a.v + 0.0;  // -0 becomes +0, so that 1/sqrt(u) is +inf there
  const double r = std::sqrt(u);
  const double g1 = 0.5 / r;
  return chainSingular(a, r, g1, -0.5 * g1 / u);
}

/// asin(a); needs |a.v| <= 1: (asin u)' = 1/sqrt(1 - u^2), (asin u)'' = u/(1 - u^2)^(3/2);
/// infinite at u = +-1 (chainSingular).
inline Jet asin(Jet a) {
  const double g1 = 1.0 / std::sqrt(1.0 - a.v * a.v);
  return chainSingular(a, std::asin(a.v), g1, a.v * g1 * g1 * g1);
}

/// acos(a); needs |a.v| <= 1: (acos u)' = -1/sqrt(1 - u^2), (acos u)'' = -u/(1 - u^2)^(3/2);
/// infinite at u = +-1 (chainSingular).
inline Jet acos(Jet a) {
  const double g1 = 1.0 / std::sqrt(1.0 - a.v * a.v);
  return chainSingular(a, std::acos(a.v), -g1, -a.v * g1 * g1 * g1);
}

/// a^c for a constant non-integer c; needs a.v >= 0: (u^c)' = c u^(c-1), (u^c)'' = c (c-1)
/// u^(c-2). At u = 0: infinite derivatives for 0 < c < 1, the finite limits for c > 1.
inline Jet pow(Jet a, double c) {
  return chainSingular(a, std::pow(a.v, c), c * std::pow(a.v, c - 1.0),
                       c * (c - 1.0) * std::pow(a.v, c - 2.0));
}

/// atan(a): (atan u)' = 1/(1 + u^2), (atan u)'' = -2u/(1 + u^2)^2.
inline Jet atan(Jet a) {
  const double g1 = 1.0 / (1.0 + a.v * a.v);
  return chain(a, std::atan(a.v), g1, -2.0 * a.v * g1 * g1);
}

/// atan2(y, x), the angle of (x, y); at (0, 0) the value is std::atan2's and the derivatives
/// are +infinity.
inline Jet atan2(Jet y, Jet x) {
  if (x.v == 0.0 && y.v == 0.0) {
    return {std::atan2(y.v, x.v), std::numeric_limits<double>::infinity(),
            std::numeric_limits<double>::infinity()};
  }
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
