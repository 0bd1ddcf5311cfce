#include "kinematics/quadrotor_flight.hpp"

#include <cmath>
#include <sstream>

#include "kinematics/euler.hpp"
#include "kinematics/scene.hpp"
#include "kinematics/simulation.hpp"

namespace kinviz {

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
  while (k != goal) {
    stepQuadrotor(q.body, q.control, t0 + double(k) * h, double(dir) * h, s);
    k += dir;
  }
  if (dir > 0) {
    cache.step = k;
    cache.state = s;
  }
  const double rest = t - (t0 + double(k) * h);
  if (rest != 0.0) stepQuadrotor(q.body, q.control, t0 + double(k) * h, rest, s);
  return s;
}

void flyQuadrotors(const Model& model, Data& data, double t) {
  for (std::size_t i = 0; i < model.quadrotors.size(); ++i) {
    const QuadrotorSpec& q = model.quadrotors[i];
    const QuadrotorState s = quadrotorState(model, data, int(i), t);
    const RotorThrusts f = q.control.thrusts(q.body, t, s);
    data.quadrotors[i].thrust = f;
    const QuadrotorAccelerations a = quadrotorAccelerations(q.body, s, f);
    for (int k = 0; k < 3; ++k)
      data.q[std::size_t(q.coordinates[std::size_t(k)])] = {s.position(k), s.velocity(k),
                                                            a.acceleration(k)};
    const Eigen::Matrix3d R = s.attitude.toRotationMatrix();
    const EulerSequence seq = EulerSequence::fromName(q.sequence);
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
