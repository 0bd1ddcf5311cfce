#include "kinematics/mobile_bases.hpp"

#include <cmath>
#include <sstream>

#include "kinematics/scene.hpp"

namespace kinviz {

namespace {

using BaseState = Eigen::Matrix<double, 5, 1>;

// d/dt of (x, y, theta, wheel_a, wheel_b) given the inputs' values at one instant.
BaseState baseRates(const MobileBase& base, const BaseState& s, double ua, double ub) {
  BaseState ds;
  double v = 0.0, omega = 0.0;
  if (base.kind == MobileBase::Kind::DiffDrive) {
    v = base.wheel_radius * (ua + ub) / 2.0;
    omega = base.wheel_radius * (ub - ua) / base.track;
    ds(3) = ua;
    ds(4) = ub;
  } else {
    v = ua;
    omega = v * std::tan(ub) / base.wheelbase;
    ds(3) = v / base.wheel_radius;
    ds(4) = v / (base.wheel_radius * std::cos(ub));
  }
  ds(0) = v * std::cos(s(2));
  ds(1) = v * std::sin(s(2));
  ds(2) = omega;
  return ds;
}

BaseState rk4Step(const MobileBase& base, const BaseState& s, double t, double h) {
  auto f = [&](const BaseState& x, double tau) {
    return baseRates(base, x, base.input_a.evaluate(tau).v, base.input_b.evaluate(tau).v);
  };
  const BaseState k1 = f(s, t);
  const BaseState k2 = f(s + 0.5 * h * k1, t + 0.5 * h);
  const BaseState k3 = f(s + 0.5 * h * k2, t + 0.5 * h);
  const BaseState k4 = f(s + h * k3, t + h);
  return s + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

// sin(x) / x, also near 0.
double sinc(double x) {
  if (std::abs(x) < 1e-4) return 1.0 - x * x / 6.0;  // next term x^4/120 < 1e-18
  return std::sin(x) / x;
}

// Constant inputs: the exact state at t. The base moves on a circular arc (a line when
// omega = 0): theta = theta0 + omega tau, and the chord from the start is
// v tau sinc(omega tau / 2) along the mean heading theta0 + omega tau / 2.
BaseState exactBase(const Model& model, const MobileBase& base, double t) {
  const double tau = t - model.start_time;
  const double ua = base.input_a.value(0.0), ub = base.input_b.value(0.0);
  double v = 0.0, omega = 0.0, wa = 0.0, wb = 0.0;
  if (base.kind == MobileBase::Kind::DiffDrive) {
    v = base.wheel_radius * (ua + ub) / 2.0;
    omega = base.wheel_radius * (ub - ua) / base.track;
    wa = ua;
    wb = ub;
  } else {
    v = ua;
    omega = v * std::tan(ub) / base.wheelbase;
    wa = v / base.wheel_radius;
    wb = v / (base.wheel_radius * std::cos(ub));
  }
  const double half = 0.5 * omega * tau, chord = v * tau * sinc(half);
  const double heading = base.initial(2) + half;
  BaseState s;
  s << base.initial(0) + chord * std::cos(heading), base.initial(1) + chord * std::sin(heading),
      base.initial(2) + omega * tau, wa * tau, wb * tau;
  return s;
}

// State at time t: from the cached grid point (or the start) along the fixed grid, then one
// partial step. Stepping goes backwards for t before the start time.
BaseState integrateBase(const Model& model, const MobileBase& base, Data::BaseCache& cache,
                        double t) {
  const double h = model.integration_step, t0 = model.start_time;
  const double steps = std::floor((t - t0) / h);
  if (!(std::abs(steps) <= double(kMaxIntegrationSteps))) {
    std::ostringstream os;
    os << "mobile base '" << base.name << "' cannot be evaluated at t = " << t
       << " s: its inputs vary with time, so it is integrated in steps of " << h
       << " s from the start time " << t0 << " s, at most " << double(kMaxIntegrationSteps)
       << " steps (" << double(kMaxIntegrationSteps) * h
       << " s; constant inputs have no limit, see docs/limits.md)";
    throw EvaluationError(model.source, base.where.line, base.where.column, os.str());
  }
  const long target = static_cast<long>(steps);
  const long dir = target >= 0 ? 1 : -1;
  const long goal = target >= 0 ? target : target + 1;  // grid point between start and t
  BaseState s;
  s << base.initial(0), base.initial(1), base.initial(2), 0.0, 0.0;
  long k = 0;
  if (cache.step >= 0 && dir > 0 && cache.step <= goal) {
    k = cache.step;
    s = cache.state;
  }
  while (k != goal) {
    s = rk4Step(base, s, t0 + double(k) * h, double(dir) * h);
    k += dir;
  }
  if (dir > 0) {
    cache.step = k;
    cache.state = s;
  }
  const double rest = t - (t0 + double(k) * h);
  if (rest != 0.0) s = rk4Step(base, s, t0 + double(k) * h, rest);
  return s;
}

}  // namespace

// Jets of every signal of a base at time t from its integrated state and its inputs: the
// rates come from the inputs exactly (no differencing of the integrated positions).
void mobileBaseSignals(const Model& model, const MobileBase& base, Data::BaseCache& cache, double t,
                       Jet out[MobileBase::SignalCount]) {
  const bool constant = !base.input_a.dependsOnTime() && !base.input_b.dependsOnTime();
  const BaseState s = constant ? exactBase(model, base, t) : integrateBase(model, base, cache, t);
  const Jet ua = base.input_a.evaluate(t), ub = base.input_b.evaluate(t);
  Jet v, omega, wa, wb;
  if (base.kind == MobileBase::Kind::DiffDrive) {
    v = 0.5 * base.wheel_radius * (ua + ub);
    omega = (base.wheel_radius / base.track) * (ub - ua);
    wa = ua;
    wb = ub;
  } else {
    v = ua;
    omega = (1.0 / base.wheelbase) * (v * tan(ub));
    wa = (1.0 / base.wheel_radius) * v;
    wb = (1.0 / base.wheel_radius) * (v / cos(ub));
  }
  const Jet theta{s(2), omega.v, omega.d};
  const Jet vx = v * cos(theta), vy = v * sin(theta);
  out[MobileBase::X] = {s(0), vx.v, vx.d};
  out[MobileBase::Y] = {s(1), vy.v, vy.d};
  out[MobileBase::Theta] = theta;
  out[MobileBase::WheelA] = {s(3), wa.v, wa.d};
  out[MobileBase::WheelB] = {s(4), wb.v, wb.d};
  out[MobileBase::Steer] = base.kind == MobileBase::Kind::Bicycle ? ub : Jet{};
}

}  // namespace kinviz
