#include "kinematics/bases/mobile_bases.hpp"

#include <cmath>
#include <sstream>

#include "kinematics/bases/ackermann.hpp"
#include "kinematics/dynamics/fixed_step.hpp"
#include "kinematics/multibody/scene_error.hpp"

namespace kinviz {

namespace {

using BaseState = Eigen::Matrix<double, 7, 1>;  // x, y, theta, four wheel angles

// The motion of a base at one instant, exact in its inputs' jets: the speed v of its origin
// along its heading, its turning rate omega, the wheels' spin rates (entries it has not: 0) and
// its steering angles (central, left, right; those it has not: 0).
struct BaseMotion {
  Jet v, omega;
  Jet wheel[4];
  Jet steer[3];
};

BaseMotion baseMotion(const MobileBase& base, Jet ua, Jet ub) {
  BaseMotion m;
  switch (base.kind) {
    case MobileBase::Kind::DiffDrive:
      m.v = 0.5 * base.wheel_radius * (ua + ub);
      m.omega = (base.wheel_radius / base.track) * (ub - ua);
      m.wheel[0] = ua;
      m.wheel[1] = ub;
      break;
    case MobileBase::Kind::Bicycle:
      m.v = ua;
      m.omega = (1.0 / base.wheelbase) * (ua * tan(ub));
      m.wheel[0] = (1.0 / base.wheel_radius) * ua;
      m.wheel[1] = (1.0 / base.wheel_radius) * (ua / cos(ub));
      m.steer[0] = ub;
      break;
    case MobileBase::Kind::Ackermann: {
      const AckermannMotion a =
          ackermannMotion(base.wheelbase, base.track, base.wheel_radius, ua, ub);
      m.v = ua;
      m.omega = a.omega;
      for (int i = 0; i < 4; ++i) m.wheel[i] = a.wheel_rate[i];
      m.steer[0] = ub;
      m.steer[1] = a.steer_left;
      m.steer[2] = a.steer_right;
      break;
    }
  }
  return m;
}

// d/dt of (x, y, theta, wheels) given the inputs' values at one instant.
BaseState baseRates(const MobileBase& base, const BaseState& s, double ua, double ub) {
  const BaseMotion m = baseMotion(base, Jet::constant(ua), Jet::constant(ub));
  BaseState ds;
  ds(0) = m.v.v * std::cos(s(2));
  ds(1) = m.v.v * std::sin(s(2));
  ds(2) = m.omega.v;
  for (int i = 0; i < 4; ++i) ds(3 + i) = m.wheel[i].v;
  return ds;
}

BaseState stepBase(const MobileBase& base, const BaseState& s, double t, double h) {
  auto f = [&](double tau, const BaseState& x) {
    return baseRates(base, x, base.input_a.evaluate(tau).v, base.input_b.evaluate(tau).v);
  };
  return rk4Step(f, t, s, h);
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
  const BaseMotion m = baseMotion(base, Jet::constant(base.input_a.value(0.0)),
                                  Jet::constant(base.input_b.value(0.0)));
  const double v = m.v.v, omega = m.omega.v;
  const double half = 0.5 * omega * tau, chord = v * tau * sinc(half);
  const double heading = base.initial(2) + half;
  BaseState s;
  s << base.initial(0) + chord * std::cos(heading), base.initial(1) + chord * std::sin(heading),
      base.initial(2) + omega * tau, m.wheel[0].v * tau, m.wheel[1].v * tau, m.wheel[2].v * tau,
      m.wheel[3].v * tau;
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
  s << base.initial(0), base.initial(1), base.initial(2), 0.0, 0.0, 0.0, 0.0;
  long k = 0;
  if (cache.step >= 0 && dir > 0 && cache.step <= goal) {
    k = cache.step;
    s = cache.state;
  }
  while (k != goal) {
    s = stepBase(base, s, t0 + double(k) * h, double(dir) * h);
    k += dir;
  }
  if (dir > 0) {
    cache.step = k;
    cache.state = s;
  }
  const double rest = t - (t0 + double(k) * h);
  if (rest != 0.0) s = stepBase(base, s, t0 + double(k) * h, rest);
  return s;
}

}  // namespace

// Jets of every signal of a base at time t from its integrated state and its inputs: the
// rates come from the inputs exactly (no differencing of the integrated positions).
void mobileBaseSignals(const Model& model, const MobileBase& base, Data::BaseCache& cache, double t,
                       Jet out[MobileBase::SignalCount]) {
  const bool constant = !base.input_a.dependsOnTime() && !base.input_b.dependsOnTime();
  const BaseState s = constant ? exactBase(model, base, t) : integrateBase(model, base, cache, t);
  const BaseMotion m = baseMotion(base, base.input_a.evaluate(t), base.input_b.evaluate(t));
  const Jet theta{s(2), m.omega.v, m.omega.d};
  const Jet vx = m.v * cos(theta), vy = m.v * sin(theta);
  out[MobileBase::X] = {s(0), vx.v, vx.d};
  out[MobileBase::Y] = {s(1), vy.v, vy.d};
  out[MobileBase::Theta] = theta;
  const MobileBase::Signal wheels[4] = {MobileBase::WheelA, MobileBase::WheelB, MobileBase::WheelC,
                                        MobileBase::WheelD};
  for (int i = 0; i < 4; ++i) out[wheels[i]] = {s(3 + i), m.wheel[i].v, m.wheel[i].d};
  out[MobileBase::Steer] = m.steer[0];
  out[MobileBase::SteerLeft] = m.steer[1];
  out[MobileBase::SteerRight] = m.steer[2];
}

}  // namespace kinviz
