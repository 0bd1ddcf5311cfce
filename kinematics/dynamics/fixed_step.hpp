#pragma once
// Fixed-step time integrators, written once; each user only states its derivative function.
//
//   rk4Step(f, t, x, h): the classical fourth-order Runge-Kutta step of x' = f(t, x), for any
//     state type with x + y and scalar * x (an Eigen vector of fixed or dynamic size). Global
//     error O(h^4); exact when the solution is a polynomial of degree <= 4 in t with f = f(t).
//   rk4StepSecondOrder(a, t, q, v, h): the same step for q' = v, v' = a(t, q, v), written on
//     the pair instead of the stacked state (q, v) so no stacking is needed; it is the same
//     arithmetic, bit for bit, as rk4Step on the stacked state with f = (v, a(t, q, v)).
//   semiImplicitEulerStep(a, t, q, v, h): v += h a(t, q, v), then q += h v (with the new v).
//     First order, but symplectic: on a conservative system its energy error stays bounded
//     (O(h)) instead of drifting.
//
// The stage states are evaluated into State before f or a sees them (no expression templates
// reach the derivative function), and the order of the floating-point operations is fixed:
// k2 at x + (0.5 h) k1, k3 at x + (0.5 h) k2, k4 at x + h k3, x + (h / 6)(k1 + 2 k2 + 2 k3 + k4).

namespace kinviz {

/// One RK4 step of x' = f(t, x) from t to t + h; f(double, const State&) returns a State.
template <class State, class Rate>
State rk4Step(const Rate& f, double t, const State& x, double h) {
  const State k1 = f(t, x);
  const State x2 = x + 0.5 * h * k1;
  const State k2 = f(t + 0.5 * h, x2);
  const State x3 = x + 0.5 * h * k2;
  const State k3 = f(t + 0.5 * h, x3);
  const State x4 = x + h * k3;
  const State k4 = f(t + h, x4);
  return State(x + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4));
}

/// One RK4 step of q' = v, v' = a(t, q, v) from t to t + h, in place; a(double, const Vec&,
/// const Vec&) returns the accelerations as a Vec.
template <class Vec, class Acceleration>
void rk4StepSecondOrder(const Acceleration& a, double t, Vec& q, Vec& v, double h) {
  const Vec k1q = v;
  const Vec k1v = a(t, q, v);
  const Vec k2q = v + 0.5 * h * k1v;
  const Vec q2 = q + 0.5 * h * k1q;
  const Vec k2v = a(t + 0.5 * h, q2, k2q);
  const Vec k3q = v + 0.5 * h * k2v;
  const Vec q3 = q + 0.5 * h * k2q;
  const Vec k3v = a(t + 0.5 * h, q3, k3q);
  const Vec k4q = v + h * k3v;
  const Vec q4 = q + h * k3q;
  const Vec k4v = a(t + h, q4, k4q);
  q += (h / 6.0) * (k1q + 2.0 * k2q + 2.0 * k3q + k4q);
  v += (h / 6.0) * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
}

/// One semi-implicit (symplectic) Euler step of q' = v, v' = a(t, q, v), in place.
template <class Vec, class Acceleration>
void semiImplicitEulerStep(const Acceleration& a, double t, Vec& q, Vec& v, double h) {
  v += h * a(t, q, v);
  q += h * v;
}

}  // namespace kinviz
