#include "kinematics/quadrotor/quadrotor_flight.hpp"

#include <cmath>
#include <sstream>

#include "kinematics/dynamics/simulation.hpp"
#include "kinematics/multibody/scene_error.hpp"
#include "kinematics/spatial/euler.hpp"

namespace kinviz {

namespace {

// The thrusts flown at (t, s): those the scene's law asks for, finite, capped (capThrusts).
RotorThrusts flownThrusts(const Model& model, const QuadrotorSpec& q, QuadrotorLawState& law,
                          double t, const QuadrotorState& s) {
  const RotorThrusts f = law.demanded(t, s);
  for (int i = 0; i < 4; ++i) {
    const double v = law.inputs()(i);
    if (std::isfinite(v)) continue;
    static const char* const kInputs[] = {"thrust", "torque x", "torque y", "torque z"};
    std::ostringstream os;
    os << "quadrotor '" << q.frame_name << "' "
       << (q.law.rotors ? "rotor thrust f" + std::to_string(i + 1) : std::string(kInputs[i]))
       << " is not a finite number at t = " << t << " s (got " << v << ")";
    throw EvaluationError(model.source, q.law.line[std::size_t(i)], q.law.column[std::size_t(i)],
                          os.str());
  }
  return capThrusts(q.body, f);
}

}  // namespace

QuadrotorState quadrotorState(const Model& model, Data& data, int i, double t) {
  const QuadrotorSpec& q = model.quadrotors[std::size_t(i)];
  QuadrotorCache& cache = data.quadrotors[std::size_t(i)];
  const double h = model.simulation_step, t0 = model.start_time;
  const double steps = std::floor((t - t0) / h);
  if (!(std::abs(steps) <= double(kMaxSimulationSteps))) {
    std::ostringstream os;
    os << "quadrotor '" << q.frame_name << "' cannot be evaluated at t = " << t
       << " s: it is integrated in steps of " << h << " s from the start time " << t0
       << " s, at most " << double(kMaxSimulationSteps) << " steps (see docs/limits.md)";
    throw EvaluationError(model.source, q.line, q.column, os.str());
  }
  const long target = static_cast<long>(steps);
  const long dir = target >= 0 ? 1 : -1;
  const long goal = target >= 0 ? target : target + 1;
  QuadrotorState s = q.initial;
  long k = 0;
  if (cache.step >= 0 && dir > 0 && cache.step <= goal) {
    k = cache.step;
    s = cache.state;
  }
  const EulerSequence sequence = EulerSequence::fromName(q.sequence);
  QuadrotorLawState law(q.body, sequence, q.law);
  const QuadrotorInput input = [&](double time, const QuadrotorState& x) {
    return flownThrusts(model, q, law, time, x);
  };
  while (k != goal) {
    stepQuadrotor(q.body, input, t0 + double(k) * h, double(dir) * h, s);
    k += dir;
  }
  if (dir > 0) {
    cache.step = k;
    cache.state = s;
  }
  const double rest = t - (t0 + double(k) * h);
  if (rest != 0.0) stepQuadrotor(q.body, input, t0 + double(k) * h, rest, s);
  return s;
}

void flyQuadrotors(const Model& model, Data& data, double t) {
  for (std::size_t i = 0; i < model.quadrotors.size(); ++i) {
    const QuadrotorSpec& q = model.quadrotors[i];
    const QuadrotorState s = quadrotorState(model, data, int(i), t);
    // A flight that diverged (a controller that overshoots, a step too long for it) is an input
    // error at the quadrotor, not a rotation with non-finite entries further on.
    if (!s.position.allFinite() || !s.velocity.allFinite() || !s.attitude.coeffs().allFinite() ||
        !s.omega.allFinite()) {
      std::ostringstream os;
      os << "quadrotor '" << q.frame_name << "' flies off to infinity by t = " << t
         << " s (its state is not finite); expected thrust and torque laws and a simulation "
            "step that keep the flight bounded";
      throw EvaluationError(model.source, q.line, q.column, os.str());
    }
    const EulerSequence seq = EulerSequence::fromName(q.sequence);
    QuadrotorLawState law(q.body, seq, q.law);
    const RotorThrusts f = flownThrusts(model, q, law, t, s);
    data.quadrotors[i].thrust = f;
    const QuadrotorAccelerations a = quadrotorAccelerations(q.body, s, f);
    for (int k = 0; k < 3; ++k)
      data.q[std::size_t(q.coordinates[std::size_t(k)])] = {s.position(k), s.velocity(k),
                                                            a.acceleration(k)};
    const Eigen::Matrix3d R = s.attitude.toRotationMatrix();
    const Eigen::Vector3d angles = rotationToEuler(seq, R).angles;
    const Eigen::Vector3d rates =
        angularVelocityToEulerRates(seq, angles, s.omega, ExpressedIn::Body).rates;
    const Eigen::Vector3d accelerations =
        angularAccelerationToEulerAccelerations(seq, angles, rates, a.omega_dot, ExpressedIn::Body)
            .rates;
    for (int k = 0; k < 3; ++k)
      data.q[std::size_t(q.coordinates[std::size_t(3 + k)])] = {angles(k), rates(k),
                                                                accelerations(k)};
  }
}

}  // namespace kinviz
